//! The `f16` variant: a module transform that makes a fragment stage compute in 16-bit
//! floats, on the validated module (between `valid` and `back`, like the specialisation).
//!
//! The interface stays 32-bit, so that nothing outside the shader changes (the vertex stage's
//! varyings, the std140 block, the colour attachment) and the device needs no
//! `storageInputOutput16` (lavapipe has none): every scalar, vector and matrix type of the
//! arithmetic (locals, function arguments and results, private globals, constants, literals)
//! becomes its `f16` twin; a value read from a place that stays 32-bit (a uniform member,
//! the entry point's varyings) is converted to `f16` where it is read, and a value stored
//! into such a place, returned from the entry point or composed into its output structure is
//! converted back to `f32`. The result is validated again; what the transform cannot type
//! (texture coordinates, storage buffers, overrides) fails that validation and is refused,
//! located at the module, with nothing written.

use std::collections::HashMap;

use naga::front::Typifier;
use naga::proc::ResolveContext;
use naga::{
    Arena, Block, Expression, Function, Handle, Literal, Module, Scalar, ScalarKind, Span,
    Statement, Type, TypeInner,
};

use crate::diagnostic::{self, Diagnostic};
use crate::translate::Parsed;
use crate::walk;
use crate::{guard, valid};

/// `parsed` with its arithmetic in `f16`, validated again.
pub fn transform(parsed: &Parsed) -> Result<Parsed, Diagnostic> {
    let file = &parsed.file;
    let module = guard::isolate(file, "the f16 transform", || to_f16(&parsed.module))?
        .map_err(|message| Diagnostic::error(file, format!("the f16 transform: {message}")))?;
    let info = valid::validate(file, &module, &diagnostic::same_span).map_err(|d| {
        Diagnostic::error(
            file,
            format!(
                "the f16 transform cannot type this shader in 16 bits: {}",
                d.message
            ),
        )
        .with_note("it covers arithmetic on scalars, vectors and matrices read from uniforms and varyings (the canonical shaders); textures, storage buffers and overrides stay out of its reach")
    })?;
    Ok(parsed.with_module(module, info))
}

/// Whether `module` declares a 16-bit float type (what a device needs `shaderFloat16` for).
pub fn uses_f16(module: &Module) -> bool {
    module
        .types
        .iter()
        .any(|(_, t)| float_width(&t.inner) == Some(2))
}

/// The float width of a scalar, vector or matrix type; `None` for anything else.
fn float_width(inner: &TypeInner) -> Option<u8> {
    match *inner {
        TypeInner::Scalar(s)
        | TypeInner::Vector { scalar: s, .. }
        | TypeInner::Matrix { scalar: s, .. }
            if s.kind == ScalarKind::Float =>
        {
            Some(s.width)
        }
        _ => None,
    }
}

/// The float width of what a pointer points at.
fn pointee_width(inner: &TypeInner, module: &Module) -> Option<u8> {
    match *inner {
        TypeInner::Pointer { base, .. } => float_width(&module.types[base].inner),
        TypeInner::ValuePointer { scalar, .. } if scalar.kind == ScalarKind::Float => {
            Some(scalar.width)
        }
        _ => None,
    }
}

fn to_f16(source: &Module) -> Result<Module, String> {
    let mut module = source.clone();
    if let Some((_, o)) = module
        .overrides
        .iter()
        .find(|(_, o)| float_width(&module.types[o.ty].inner).is_some())
    {
        return Err(format!(
            "override `{}` is a float: fix it first (--specialize, or the scene's [constants])",
            o.name.as_deref().unwrap_or("?")
        ));
    }
    // Every f32 scalar, vector and matrix type gets its f16 twin.
    let f32_types: Vec<(Handle<Type>, TypeInner)> = module
        .types
        .iter()
        .filter(|(_, t)| float_width(&t.inner) == Some(4))
        .map(|(h, t)| (h, t.inner.clone()))
        .collect();
    let mut twin = HashMap::new();
    for (h, inner) in f32_types {
        let half = match inner {
            TypeInner::Scalar(_) => TypeInner::Scalar(Scalar::F16),
            TypeInner::Vector { size, .. } => TypeInner::Vector {
                size,
                scalar: Scalar::F16,
            },
            TypeInner::Matrix { columns, rows, .. } => TypeInner::Matrix {
                columns,
                rows,
                scalar: Scalar::F16,
            },
            _ => continue,
        };
        let t = module.types.insert(
            Type {
                name: None,
                inner: half,
            },
            Span::UNDEFINED,
        );
        twin.insert(h, t);
    }
    let retype = |ty: &mut Handle<Type>| {
        if let Some(t) = twin.get(ty) {
            *ty = *t;
        }
    };
    for (_, c) in module.constants.iter_mut() {
        retype(&mut c.ty);
    }
    for (_, e) in module.global_expressions.iter_mut() {
        retype_expression(e, &twin);
    }
    for (_, g) in module.global_variables.iter_mut() {
        if g.space == naga::AddressSpace::Private {
            retype(&mut g.ty);
        }
    }
    // Signatures before bodies: a call's result type is its callee's.
    for (_, f) in module.functions.iter_mut() {
        f.arguments.iter_mut().for_each(|a| retype(&mut a.ty));
        if let Some(r) = f.result.as_mut() {
            retype(&mut r.ty);
        }
        f.local_variables
            .iter_mut()
            .for_each(|(_, l)| retype(&mut l.ty));
    }
    for ep in module.entry_points.iter_mut() {
        // The entry point's arguments and result are the interface: they stay f32.
        ep.function
            .local_variables
            .iter_mut()
            .for_each(|(_, l)| retype(&mut l.ty));
    }
    let handles: Vec<Handle<Function>> = module.functions.iter().map(|(h, _)| h).collect();
    for h in handles {
        let mut f = std::mem::take(&mut module.functions[h]);
        let done = rebuild(&mut f, &module, &twin);
        module.functions[h] = f;
        done?;
    }
    for i in 0..module.entry_points.len() {
        let mut f = std::mem::take(&mut module.entry_points[i].function);
        let done = rebuild(&mut f, &module, &twin);
        module.entry_points[i].function = f;
        done?;
    }
    Ok(module)
}

/// The f16 form of one expression's own types: literals, `Compose`/`ZeroValue` types,
/// conversions to float.
fn retype_expression(e: &mut Expression, twin: &HashMap<Handle<Type>, Handle<Type>>) {
    match e {
        Expression::Literal(Literal::F32(x)) => {
            *e = Expression::Literal(Literal::F16(half::f16::from_f32(*x)))
        }
        Expression::Compose { ty, .. } | Expression::ZeroValue(ty) => {
            if let Some(t) = twin.get(ty) {
                *ty = *t;
            }
        }
        Expression::As {
            kind: ScalarKind::Float,
            convert: Some(width),
            ..
        } if *width == 4 => *width = 2,
        _ => {}
    }
}

/// One function's expressions and statements, re-typed, with the conversions at the
/// 32-bit places.
struct Rebuild<'a> {
    module: &'a Module,
    /// Types the new expressions against the re-typed module (callees' signatures
    /// included) and this function's re-typed locals and arguments.
    ctx: ResolveContext<'a>,
    /// The float width of the function's result (32 for the entry point's interface).
    result_width: Option<u8>,
    arena: Arena<Expression>,
    typifier: Typifier,
    /// Per old expression: the handle its users take (its conversion, if it has one).
    value: Vec<Handle<Expression>>,
    /// Per old expression: the first and last new handle made for it (Emit ranges).
    first: Vec<Handle<Expression>>,
    last: Vec<Handle<Expression>>,
    /// Every new handle, by index.
    pushed: Vec<Handle<Expression>>,
}

impl Rebuild<'_> {
    fn push(&mut self, e: Expression, span: Span) -> Result<Handle<Expression>, String> {
        let h = self.arena.append(e, span);
        self.pushed.push(h);
        self.typifier
            .grow(h, &self.arena, &self.ctx)
            .map_err(|e| format!("cannot type an expression: {e}"))?;
        Ok(h)
    }

    fn width(&self, h: Handle<Expression>) -> Option<u8> {
        float_width(self.typifier.get(h, &self.module.types))
    }

    /// `h` converted to `width` when it is a float value of the other width.
    fn convert(
        &mut self,
        h: Handle<Expression>,
        width: Option<u8>,
        span: Span,
    ) -> Result<Option<Handle<Expression>>, String> {
        match (self.width(h), width) {
            (Some(have), Some(want)) if have != want => Ok(Some(self.push(
                Expression::As {
                    expr: h,
                    kind: ScalarKind::Float,
                    convert: Some(want),
                },
                span,
            )?)),
            _ => Ok(None),
        }
    }

    /// The width a `Compose` of `ty` wants of component `i`.
    fn component_width(&self, ty: Handle<Type>, i: usize) -> Option<u8> {
        let types = &self.module.types;
        match &types[ty].inner {
            TypeInner::Struct { members, .. } => float_width(&types[members.get(i)?.ty].inner),
            TypeInner::Array { base, .. } => float_width(&types[*base].inner),
            inner => float_width(inner),
        }
    }

    fn block(&mut self, old: &Block) -> Result<Block, String> {
        let mut block = Block::new();
        for (stmt, span) in old.span_iter() {
            let span = *span;
            if let Statement::Emit(range) = stmt {
                if let Some((a, b)) = range.first_and_last() {
                    block.push(
                        Statement::Emit(naga::Range::new_from_bounds(
                            self.first[a.index()],
                            self.last[b.index()],
                        )),
                        span,
                    );
                }
                continue;
            }
            let mut stmt = stmt.clone();
            walk::statement_operands_mut(&mut stmt, &mut |h| *h = self.value[h.index()]);
            for child in walk::child_blocks_mut(&mut stmt) {
                *child = self.block(child)?;
            }
            // A value into a 32-bit place, out of the entry point, or into a call.
            let mut converted = Vec::new();
            match &mut stmt {
                Statement::Store { pointer, value } => {
                    let want =
                        pointee_width(self.typifier.get(*pointer, &self.module.types), self.module);
                    if let Some(c) = self.convert(*value, want, span)? {
                        *value = c;
                        converted.push(c);
                    }
                }
                Statement::Return { value: Some(value) } => {
                    if let Some(c) = self.convert(*value, self.result_width, span)? {
                        *value = c;
                        converted.push(c);
                    }
                }
                Statement::Call {
                    function,
                    arguments,
                    ..
                } => {
                    let callee = &self.module.functions[*function];
                    let wants: Vec<Option<u8>> = callee
                        .arguments
                        .iter()
                        .map(|a| float_width(&self.module.types[a.ty].inner))
                        .collect();
                    for (a, want) in arguments.iter_mut().zip(wants) {
                        if let Some(c) = self.convert(*a, want, span)? {
                            *a = c;
                            converted.push(c);
                        }
                    }
                }
                _ => {}
            }
            for c in converted {
                block.push(Statement::Emit(naga::Range::new_from_bounds(c, c)), span);
            }
            block.push(stmt, span);
        }
        Ok(block)
    }
}

fn rebuild(
    f: &mut Function,
    module: &Module,
    twin: &HashMap<Handle<Type>, Handle<Type>>,
) -> Result<(), String> {
    let old = std::mem::take(&mut f.expressions);
    let body = std::mem::take(&mut f.body);
    let result_width = f
        .result
        .as_ref()
        .and_then(|r| float_width(&module.types[r.ty].inner));
    let mut r = Rebuild {
        module,
        ctx: ResolveContext::with_locals(module, &f.local_variables, &f.arguments),
        result_width,
        arena: Arena::new(),
        typifier: Typifier::new(),
        value: Vec::with_capacity(old.len()),
        first: Vec::with_capacity(old.len()),
        last: Vec::with_capacity(old.len()),
        pushed: Vec::with_capacity(old.len()),
    };
    // Conversions of values that are never emitted (the entry point's arguments): emitted
    // first thing in the body.
    let mut at_entry = Vec::new();
    for (h, e) in old.iter() {
        let span = old.get_span(h);
        let mut e = e.clone();
        walk::expression_operands_mut(&mut e, &mut |op| *op = r.value[op.index()]);
        retype_expression(&mut e, twin);
        let start = r.pushed.len();
        if let Expression::Compose { ty, components } = &mut e {
            for (i, c) in components.iter_mut().enumerate() {
                let want = r.component_width(*ty, i);
                if let Some(converted) = r.convert(*c, want, span)? {
                    *c = converted;
                }
            }
        }
        let pre_emitted = e.needs_pre_emit();
        let is_argument = matches!(e, Expression::FunctionArgument(_));
        let nh = r.push(e, span)?;
        let mut value = nh;
        // A 32-bit value (a uniform read, a varying) enters the arithmetic as f16.
        if let Some(c) = r.convert(nh, Some(2), span)? {
            if pre_emitted && !is_argument {
                return Err(format!(
                    "a 32-bit value that is never emitted ({:?}) has no place for its conversion",
                    r.arena[nh]
                ));
            }
            if is_argument {
                at_entry.push(c);
            }
            value = c;
        }
        r.first.push(r.pushed[start]);
        r.last.push(r.pushed[r.pushed.len() - 1]);
        r.value.push(value);
    }
    let mut new_body = Block::new();
    for c in at_entry {
        new_body.push(
            Statement::Emit(naga::Range::new_from_bounds(c, c)),
            Span::UNDEFINED,
        );
    }
    new_body.append(&mut r.block(&body)?);
    let Rebuild { arena, value, .. } = r;
    f.expressions = arena;
    f.body = new_body;
    for (_, l) in f.local_variables.iter_mut() {
        if let Some(init) = l.init.as_mut() {
            *init = value[init.index()];
        }
    }
    f.named_expressions = std::mem::take(&mut f.named_expressions)
        .into_iter()
        .map(|(h, name)| (value[h.index()], name))
        .collect();
    Ok(())
}
