//! Expressions. Every expression a statement emits is bound to a temporary where the module
//! evaluates it (`vec3 _e12_ = ...;`), so the order of loads and stores is the module's; what
//! is never emitted (constants, arguments, variables) and the constant-index expressions of
//! Appendix A (constants and loop indices, which an index must be written as) are written in
//! place. ES 1.00's operators and functions differ from naga's in a few places, each
//! written out here: integer `%` (none in ES 1.00), `trunc`, `fma`, `atan2`, `saturate`.

use std::collections::{HashMap, HashSet};

use naga::{BinaryOperator as Op, Expression, Handle, Literal, ScalarKind, TypeInner};

use super::names::{self, Owner};
use super::refusals::{Refusal, Why};
use super::Context;

/// One function's body as it is written.
pub(super) struct Body<'a, 'c> {
    pub ctx: &'c Context<'a>,
    pub f: &'c naga::Function,
    pub info: &'c naga::valid::FunctionInfo,
    pub owner: Owner,
    pub stage: naga::ShaderStage,
    pub baked: HashSet<Handle<Expression>>,
    /// The loops written as Appendix A's `for`: each index variable's name.
    pub loop_indices: HashMap<Handle<naga::LocalVariable>, String>,
    /// The statement being written: where an expression without a span of its own is.
    pub statement_span: naga::Span,
}

/// The temporary an emitted expression is bound to.
pub(super) fn temp(h: Handle<Expression>) -> String {
    format!("_e{}_", h.index())
}

fn bit_operation() -> Why {
    Why::new(
        "ES 1.00 has no bit operations (`&`, `|`, `^`, `~`, `<<`, `>>` on integers, bit casts)",
        "use arithmetic (a multiply for a shift), or write GLSL ES 3.00",
    )
}

fn float_literal(v: f32) -> Result<String, Why> {
    if !v.is_finite() {
        return Err(Why::new("ES 1.00 has no infinite or NaN literals", ""));
    }
    let text = format!("{v:?}");
    Ok(if text.contains(['.', 'e']) {
        text
    } else {
        format!("{text}.0")
    })
}

fn literal(l: Literal) -> Result<String, Why> {
    Ok(match l {
        Literal::F32(v) => float_literal(v)?,
        Literal::F16(v) => float_literal(v.to_f32())?,
        Literal::AbstractFloat(v) => float_literal(v as f32)?,
        Literal::I32(v) if v < 0 => format!("({v})"),
        Literal::I32(v) => v.to_string(),
        Literal::AbstractInt(v) if v < 0 => format!("({v})"),
        Literal::AbstractInt(v) => v.to_string(),
        Literal::Bool(b) => b.to_string(),
        Literal::U32(_) | Literal::U16(_) | Literal::U64(_) => {
            return Err(Why::new(
                "ES 1.00 has no unsigned integers (`uint`)",
                "use `int` (ES 1.00 guarantees 16 bits of it), or write GLSL ES 3.00",
            ))
        }
        _ => {
            return Err(Why::new(
                "ES 1.00 has 32-bit `float`, `int` and `bool` literals only",
                "",
            ))
        }
    })
}

/// A module-scope constant expression (a constant's or a private global's initialiser).
pub(super) fn global_expression(ctx: &Context<'_>, h: Handle<Expression>) -> Result<String, Why> {
    let module = ctx.module;
    Ok(match module.global_expressions[h] {
        Expression::Literal(l) => literal(l)?,
        Expression::Constant(c) => global_expression(ctx, module.constants[c].init)?,
        Expression::ZeroValue(ty) => names::zero_value(ctx, ty).ok_or_else(no_array_constructor)?,
        Expression::Compose { ty, ref components } => {
            if matches!(module.types[ty].inner, TypeInner::Array { .. }) {
                return Err(no_array_constructor());
            }
            let parts: Result<Vec<String>, Why> = components
                .iter()
                .map(|&c| global_expression(ctx, c))
                .collect();
            format!(
                "{}({})",
                names::inner_name(module, &ctx.names, &module.types[ty].inner)?,
                parts?.join(", ")
            )
        }
        Expression::Splat { size, value } => {
            let inner = match module.global_expressions[value] {
                Expression::Literal(l) => l.scalar(),
                _ => naga::Scalar::F32,
            };
            let vector = TypeInner::Vector {
                size,
                scalar: inner,
            };
            format!(
                "{}({})",
                names::inner_name(module, &ctx.names, &vector)?,
                global_expression(ctx, value)?
            )
        }
        _ => return Err(Why::new("a constant expression ES 1.00 cannot write", "")),
    })
}

fn no_array_constructor() -> Why {
    Why::new(
        "ES 1.00 has no array constructors or array copies",
        "assign the elements one by one, or write GLSL ES 3.00",
    )
}

impl Body<'_, '_> {
    fn types(&self) -> &naga::UniqueArena<naga::Type> {
        &self.ctx.module.types
    }

    /// The type of `h`'s value.
    pub fn inner(&self, h: Handle<Expression>) -> &TypeInner {
        self.info[h].ty.inner_with(self.types())
    }

    /// Where `h` is: its own span, else the statement's.
    pub fn span(&self, h: Handle<Expression>) -> naga::Span {
        let span = self.f.expressions.get_span(h);
        if span.is_defined() {
            span
        } else {
            self.statement_span
        }
    }

    pub(super) fn refuse(&self, h: Handle<Expression>, why: Why) -> Refusal {
        Refusal::at(self.span(h), why)
    }

    /// The type name of `h`'s value, for constructors.
    pub fn type_name(&self, h: Handle<Expression>) -> Result<String, Refusal> {
        names::inner_name(self.ctx.module, &self.ctx.names, self.inner(h))
            .map_err(|w| self.refuse(h, w))
    }

    /// Whether `h` is a constant-index expression (Appendix A): made of constants and loop
    /// indices only. These are written in place, never bound to a temporary, since an index
    /// must be written so to be one.
    pub fn is_index_expression(&self, h: Handle<Expression>) -> bool {
        match self.f.expressions[h] {
            Expression::Literal(_) | Expression::Constant(_) => true,
            Expression::Load { pointer } => matches!(
                self.f.expressions[pointer],
                Expression::LocalVariable(l) if self.loop_indices.contains_key(&l)
            ),
            Expression::Binary {
                op: Op::Add | Op::Subtract | Op::Multiply,
                left,
                right,
            } => self.is_index_expression(left) && self.is_index_expression(right),
            Expression::Unary {
                op: naga::UnaryOperator::Negate,
                expr,
            } => self.is_index_expression(expr),
            Expression::As {
                expr,
                convert: Some(_),
                ..
            } => self.is_index_expression(expr),
            _ => false,
        }
    }

    /// `h` as ES 1.00 text.
    pub fn expr(&self, h: Handle<Expression>) -> Result<String, Refusal> {
        if self.baked.contains(&h) {
            return Ok(temp(h));
        }
        let module = self.ctx.module;
        let e = |x| self.expr(x);
        Ok(match self.f.expressions[h] {
            Expression::Literal(l) => literal(l).map_err(|w| self.refuse(h, w))?,
            Expression::Constant(c) => {
                global_expression(self.ctx, module.constants[c].init).map_err(|w| self.refuse(h, w))?
            }
            Expression::ZeroValue(ty) => names::zero_value(self.ctx, ty)
                .ok_or_else(|| self.refuse(h, no_array_constructor()))?,
            Expression::Compose { ty, ref components } => {
                if matches!(module.types[ty].inner, TypeInner::Array { .. }) {
                    return Err(self.refuse(h, no_array_constructor()));
                }
                let parts: Result<Vec<String>, Refusal> = components.iter().map(|&c| e(c)).collect();
                format!("{}({})", self.type_name(h)?, parts?.join(", "))
            }
            Expression::Access { base, index } => {
                self.check_index(h, base, index)?;
                format!("{}[{}]", e(base)?, e(index)?)
            }
            Expression::AccessIndex { base, index } => self.access_index(base, index)?,
            Expression::Splat { value, .. } => format!("{}({})", self.type_name(h)?, e(value)?),
            Expression::Swizzle { size, vector, pattern } => {
                let letters: String = pattern[..size as usize]
                    .iter()
                    .map(|c| ['x', 'y', 'z', 'w'][*c as usize])
                    .collect();
                format!("{}.{letters}", e(vector)?)
            }
            Expression::FunctionArgument(i) => match self.owner {
                Owner::Entry(_) => self.ctx.io.arguments[i as usize].clone(),
                owner => self.ctx.names.argument(owner, i),
            },
            Expression::GlobalVariable(g) => self.global(h, g)?,
            Expression::LocalVariable(l) => match self.loop_indices.get(&l) {
                Some(name) => name.clone(),
                None => self.ctx.names.local(self.owner, l),
            },
            Expression::Load { pointer } => e(pointer)?,
            Expression::ImageSample { .. } => self.sample(h)?,
            Expression::Unary { op, expr } => match op {
                naga::UnaryOperator::Negate => format!("(-{})", e(expr)?),
                naga::UnaryOperator::LogicalNot if matches!(self.inner(expr), TypeInner::Scalar(_)) => {
                    format!("(!{})", e(expr)?)
                }
                naga::UnaryOperator::LogicalNot => format!("not({})", e(expr)?),
                naga::UnaryOperator::BitwiseNot => return Err(self.refuse(h, bit_operation())),
            },
            Expression::Binary { op, left, right } => self.binary(h, op, left, right)?,
            Expression::Select { condition, accept, reject } => {
                if !matches!(self.inner(condition), TypeInner::Scalar(_)) {
                    return Err(self.refuse(h, Why::new(
                        "ES 1.00's `?:` takes a scalar condition, and this select has a vector one",
                        "select component by component, or write GLSL ES 3.00",
                    )));
                }
                format!("({} ? {} : {})", e(condition)?, e(accept)?, e(reject)?)
            }
            Expression::Derivative { axis, expr, .. } => {
                if self.stage != naga::ShaderStage::Fragment {
                    return Err(self.refuse(h, Why::new("derivatives in a vertex shader", "")));
                }
                let name = match axis {
                    naga::DerivativeAxis::X => "dFdx",
                    naga::DerivativeAxis::Y => "dFdy",
                    naga::DerivativeAxis::Width => "fwidth",
                };
                format!("{name}({})", e(expr)?)
            }
            Expression::Relational { fun, argument } => match fun {
                naga::RelationalFunction::All => format!("all({})", e(argument)?),
                naga::RelationalFunction::Any => format!("any({})", e(argument)?),
                _ => return Err(self.refuse(h, Why::new(
                    "ES 1.00 has no `isnan` or `isinf`",
                    "compare the value with itself (`x != x`), or write GLSL ES 3.00",
                ))),
            },
            Expression::Math { fun, arg, arg1, arg2, .. } => self.math(h, fun, arg, arg1, arg2)?,
            Expression::As { expr, convert, kind } => {
                if convert.is_none() {
                    return Err(self.refuse(h, bit_operation()));
                }
                if kind == ScalarKind::Uint {
                    return Err(self.refuse(h, Why::new(
                        "ES 1.00 has no unsigned integers (`uint`)",
                        "use `int` (ES 1.00 guarantees 16 bits of it), or write GLSL ES 3.00",
                    )));
                }
                format!("{}({})", self.type_name(h)?, e(expr)?)
            }
            Expression::CallResult(_) => temp(h),
            _ => return Err(self.refuse(h, Why::new(
                "an operation ES 1.00 does not have (image queries and loads, atomics, array lengths, subgroup or ray operations)",
                "write GLSL ES 3.10 or SPIR-V",
            ))),
        })
    }

    fn global(
        &self,
        h: Handle<Expression>,
        g: Handle<naga::GlobalVariable>,
    ) -> Result<String, Refusal> {
        let var = &self.ctx.module.global_variables[g];
        if let Some(loose) = self.ctx.io.blocks.get(&g) {
            return match (&self.ctx.module.types[var.ty].inner, loose.as_slice()) {
                (TypeInner::Struct { .. }, _) => Err(self.refuse(
                    h,
                    Why::new(
                        "a uniform block read whole: ES 1.00 has loose uniforms, one per member",
                        "read its members one by one",
                    ),
                )),
                (_, [name]) => Ok(name.clone()),
                _ => Err(self.refuse(h, Why::new("a uniform the writer did not declare", ""))),
            };
        }
        if let Some(name) = self.ctx.io.samplers.get(&g) {
            return Ok(name.clone());
        }
        Ok(self.ctx.names.global(g))
    }

    fn access_index(&self, base: Handle<Expression>, index: u32) -> Result<String, Refusal> {
        let module = self.ctx.module;
        if let Expression::GlobalVariable(g) = self.f.expressions[base] {
            if let (Some(loose), TypeInner::Struct { .. }) = (
                self.ctx.io.blocks.get(&g),
                &module.types[module.global_variables[g].ty].inner,
            ) {
                return Ok(loose[index as usize].clone());
            }
        }
        let mut inner = self.inner(base);
        if let TypeInner::Pointer { base: pointee, .. } = *inner {
            inner = &module.types[pointee].inner;
        }
        if let TypeInner::ValuePointer { size: Some(_), .. } = *inner {
            return Ok(format!(
                "{}.{}",
                self.expr(base)?,
                ['x', 'y', 'z', 'w'][index as usize]
            ));
        }
        let (base_text, ty) = (self.expr(base)?, inner);
        Ok(match *ty {
            TypeInner::Struct { .. } => {
                let handle = module
                    .types
                    .iter()
                    .find(|(_, t)| t.inner == *ty)
                    .map(|(h, _)| h);
                match handle {
                    Some(s) => format!("{base_text}.{}", self.ctx.names.member(s, index as usize)),
                    None => {
                        return Err(self.refuse(base, Why::new("a member of an unnamed struct", "")))
                    }
                }
            }
            TypeInner::Vector { .. } => {
                format!("{base_text}.{}", ['x', 'y', 'z', 'w'][index as usize])
            }
            _ => format!("{base_text}[{index}]"),
        })
    }

    /// Appendix A: a uniform may be indexed by any integer in the vertex stage; everything
    /// else (and every index in the fragment stage) by constant-index expressions only.
    fn check_index(
        &self,
        h: Handle<Expression>,
        base: Handle<Expression>,
        index: Handle<Expression>,
    ) -> Result<(), Refusal> {
        if self.is_index_expression(index) {
            return Ok(());
        }
        let mut root = base;
        loop {
            match self.f.expressions[root] {
                Expression::Access { base, .. } | Expression::AccessIndex { base, .. } => {
                    root = base
                }
                Expression::Load { pointer } => root = pointer,
                _ => break,
            }
        }
        let uniform = matches!(
            self.f.expressions[root],
            Expression::GlobalVariable(g) if self.ctx.module.global_variables[g].space == naga::AddressSpace::Uniform
        );
        if uniform && self.stage == naga::ShaderStage::Vertex {
            return Ok(());
        }
        let what = match (uniform, self.stage) {
            (true, _) => "a uniform array in a fragment shader",
            _ => "a variable, varying or value",
        };
        Err(self.refuse(h, Why::new(
            format!("Appendix A of ES 1.00 allows only constant-index expressions (constants and loop indices) to index {what}, and this index depends on data"),
            "index with a `for` loop's index, or write GLSL ES 3.00",
        )))
    }

    fn binary(
        &self,
        h: Handle<Expression>,
        op: Op,
        left: Handle<Expression>,
        right: Handle<Expression>,
    ) -> Result<String, Refusal> {
        let (l, r) = (self.expr(left)?, self.expr(right)?);
        let vector = matches!(self.inner(left), TypeInner::Vector { .. });
        let kind = self.inner(left).scalar_kind();
        let symbol = match op {
            Op::Add => "+",
            Op::Subtract => "-",
            Op::Multiply => "*",
            Op::Divide => "/",
            Op::Modulo if kind == Some(ScalarKind::Float) => {
                // naga's `%` truncates (the result takes the dividend's sign); GLSL's mod()
                // floors, and ES 1.00 has no trunc.
                let q = format!("({l} / {r})");
                return Ok(format!("({l} - {r} * (sign({q}) * floor(abs({q}))))"));
            }
            // ES 1.00 has no `%`; its integer division truncates as naga's does.
            Op::Modulo => return Ok(format!("({l} - {r} * ({l} / {r}))")),
            Op::Equal
            | Op::NotEqual
            | Op::Less
            | Op::LessEqual
            | Op::Greater
            | Op::GreaterEqual
                if vector =>
            {
                let fun = match op {
                    Op::Equal => "equal",
                    Op::NotEqual => "notEqual",
                    Op::Less => "lessThan",
                    Op::LessEqual => "lessThanEqual",
                    Op::Greater => "greaterThan",
                    _ => "greaterThanEqual",
                };
                return Ok(format!("{fun}({l}, {r})"));
            }
            Op::Equal => "==",
            Op::NotEqual => "!=",
            Op::Less => "<",
            Op::LessEqual => "<=",
            Op::Greater => ">",
            Op::GreaterEqual => ">=",
            Op::LogicalAnd => "&&",
            Op::LogicalOr => "||",
            Op::And | Op::InclusiveOr | Op::ExclusiveOr
                if kind == Some(ScalarKind::Bool) && !vector =>
            {
                match op {
                    Op::And => "&&",
                    Op::InclusiveOr => "||",
                    _ => "^^",
                }
            }
            _ => return Err(self.refuse(h, bit_operation())),
        };
        Ok(format!("({l} {symbol} {r})"))
    }
}
