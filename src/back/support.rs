//! What each target cannot take, refused with a located error before its writer runs.
//!
//! naga's writers assume what they are given fits the target; where it does not, they write a
//! file the target's own tools reject (exit 0 with an invalid file), or they panic. Each check
//! here names one such case, found by fuzzing halfway and confirmed with the target's
//! independent checker (spirv-val, naga's WGSL parser, glslangValidator):
//!
//! - WGSL: more than [`WGSL_BRACE_NESTING`] nested blocks in a function (the WGSL
//!   specification's limit, which naga's WGSL parser enforces), array types nested deeper
//!   than [`WGSL_TYPE_NESTING`] and expressions deeper than [`WGSL_EXPRESSION_NESTING`]
//!   (naga's parser stops there); an `override` initialised by an operation (the writer
//!   panics); 1D-array and 1D depth textures (`texture_1d_array`, `texture_storage_1d_array`,
//!   `texture_depth_1d`), which HLSL (`Texture1DArray`, `RWTexture1DArray`, a `Texture1D`
//!   read with `SampleCmp`) and SPIR-V have and WGSL does not, though naga writes the names.
//!   What slips past this list is caught after writing: [`super::wgsl`] parses and validates
//!   its own text again, so a gap not named here is still never a file.
//! - SPIR-V: `SampleMask` built-ins (naga declares a scalar `u32`; Vulkan requires an array of
//!   32-bit integers), and a loop whose body holds two `switch` statements that `continue`
//!   (naga writes an invalid case construct).
//! - GLSL ES 3.00: the integer bit functions and 4x8 packing, which ES 3.10 added.
//! - GLSL ES, GLSL 3.30 and MSL: 64-bit floats (none of them has `double`).
//! - GLSL: arrays of textures or samplers (the writer panics), the sample mask (naga writes a scalar where GLSL has an `int` array), and a
//!   function with a result that ends in `discard` (naga writes no `return` after it).
//! - GLSL: a depth comparison on a 1D texture (naga passes a `vec2` where GLSL takes a `vec3`).
//! - HLSL: a store to a `RWTexture1DArray` (naga writes an `int3` index from two values).
//!
//! Spans in the module point into the text naga parsed; `map_span` takes them to the user's
//! file (the legacy lowering's source map).

use std::ops::Range;

use naga::{
    Block, Expression, Handle, ImageClass, ImageDimension, MathFunction, Module, Statement,
    TypeInner,
};

use crate::back::{GlslVersion, Target};
use crate::diagnostic::Diagnostic;
use crate::front::SpanMap;

/// WGSL's "maximum nesting depth of brace-enclosed statements in a function".
pub const WGSL_BRACE_NESTING: usize = 127;

/// Deepest array-in-array type naga's WGSL parser reads back (it stops at a recursion depth
/// of 200, of which the declaration around the type uses a few).
pub const WGSL_TYPE_NESTING: usize = 190;

/// Deepest expression the WGSL writer may write: it parenthesises every binary operation,
/// and naga's WGSL parser stops at a recursion depth of 200, of which each parenthesised
/// level takes more than one.
pub const WGSL_EXPRESSION_NESTING: usize = 64;

/// Refuses what `target` cannot hold in `module`.
pub fn check(
    file: &str,
    module: &Module,
    info: &naga::valid::ModuleInfo,
    target: Target,
    map_span: SpanMap<'_>,
) -> Result<(), Diagnostic> {
    let at = |span: Option<Range<usize>>, message: String, note: &str| {
        let diag = Diagnostic::error(file, message).with_note(note);
        match span.and_then(map_span) {
            Some(span) => diag.with_span(span),
            None => diag,
        }
    };
    match target {
        Target::Wgsl => {
            if let Some((global, name, missing)) = one_d_texture(module) {
                return Err(at(
                    declaration_or_use(module, global, map_span),
                    format!("WGSL has no {missing}: `{name}` cannot be written as WGSL"),
                    "use a 2D texture of height 1 (or a 2D array) in the source, or another target",
                ));
            }
            if let Some(span) = functions(module).find_map(|f| too_deep(&f.body, 1)) {
                return Err(at(
                    span,
                    format!("WGSL allows at most {WGSL_BRACE_NESTING} nested blocks in a function, and this statement is deeper"),
                    "the limit is the WGSL specification's (section 2.4, Limits); SPIR-V, MSL, GLSL and HLSL output can hold it",
                ));
            }
            if let Some(span) = override_expression(module) {
                return Err(at(
                    span,
                    "naga's WGSL writer cannot write this `override`'s initializer: only a literal or another constant".to_owned(),
                    "naga stops on an operator in an override's initializer (it would panic); give the override a literal default, or make it a `const`",
                ));
            }
            if let Some(span) = deep_expression(module, info) {
                return Err(at(
                    span,
                    format!("WGSL cannot read back expressions nested more than {WGSL_EXPRESSION_NESTING} deep, and this one is deeper"),
                    "naga's WGSL writer puts every operation of a chain in parentheses, and its parser stops at that depth; split the expression with local variables",
                ));
            }
            if let Some(span) = deep_type(module) {
                return Err(at(
                    span,
                    format!("WGSL cannot read back array types nested more than {WGSL_TYPE_NESTING} deep, and this one is deeper"),
                    "naga's WGSL parser stops at that depth; SPIR-V, MSL, GLSL and HLSL output can hold it",
                ));
            }
        }
        Target::SpirV => {
            if let Some(span) = sample_mask(module) {
                return Err(at(
                    span,
                    "SPIR-V output cannot carry a `sample_mask` built-in yet".to_owned(),
                    "naga declares it as a scalar, and Vulkan requires SampleMask to be an array of 32-bit integers (spirv-val rejects the module); WGSL, MSL, GLSL and HLSL output can hold it",
                ));
            }
            if let Some(span) = functions(module).find_map(|f| switches_that_continue(&f.body)) {
                return Err(at(
                    span,
                    "SPIR-V output cannot hold a loop with two `switch` statements that `continue` the loop".to_owned(),
                    "naga writes an invalid case construct for the second one (spirv-val rejects the module); move the `continue` out of one of the switches",
                ));
            }
        }
        Target::Glsl(version) => {
            if let Some((global, var)) = module.global_variables.iter().find(|(_, var)| {
                matches!(module.types[var.ty].inner, TypeInner::BindingArray { .. })
            }) {
                let name = var.name.as_deref().unwrap_or("(unnamed)");
                return Err(at(
                    declaration_or_use(module, global, map_span),
                    format!("GLSL output cannot hold the array of resources `{name}`"),
                    "naga's GLSL writer combines each texture with its sampler into one `sampler2D` and cannot for arrays of them (it would panic); SPIR-V, WGSL, MSL and HLSL output can hold it",
                ));
            }
            if version == GlslVersion::Es300 {
                if let Some((span, name)) = es310_function(module) {
                    return Err(at(
                        span,
                        format!("GLSL ES 3.00 has no `{name}`"),
                        "ES 3.10 added it: pass --glsl-version 310es (or 330/450)",
                    ));
                }
            }
            if let Some(span) = functions(module).find_map(|f| {
                f.expressions.iter().find_map(|(h, e)| match *e {
                    Expression::ImageSample {
                        image,
                        depth_ref: Some(_),
                        ..
                    } if matches!(
                        image_type(module, f, image),
                        Some(TypeInner::Image {
                            dim: ImageDimension::D1,
                            ..
                        })
                    ) =>
                    {
                        Some(expression_span(f, h))
                    }
                    _ => None,
                })
            }) {
                return Err(at(
                    span,
                    "GLSL output cannot hold a depth comparison on a 1D texture yet".to_owned(),
                    "naga's GLSL writer passes the coordinate and reference as a `vec2` where GLSL's `sampler1DShadow` functions take a `vec3` (glslangValidator finds no matching overload); SPIR-V, MSL and HLSL output can hold it",
                ));
            }
            if let Some(span) = ends_in_discard(module) {
                return Err(at(
                    span,
                    "GLSL output cannot hold a function that returns a value but ends in `discard`".to_owned(),
                    "GLSL requires such a function to return a value, and naga writes no `return` after the `discard` (glslangValidator rejects the file); WGSL, MSL, HLSL and SPIR-V output can hold it",
                ));
            }
            if let Some(span) = sample_mask(module) {
                return Err(at(
                    span,
                    "GLSL output cannot carry a `sample_mask` built-in yet".to_owned(),
                    "naga writes it as a scalar `uint`, and GLSL's gl_SampleMask and gl_SampleMaskIn are `int` arrays (glslangValidator rejects the file); GLSL ES has them only from 3.20; WGSL, MSL and HLSL output can hold it",
                ));
            }
            if version != GlslVersion::Desktop450 {
                if let Some(span) = f64_use(module, info) {
                    return Err(at(
                        span,
                        "this GLSL version has no 64-bit floating point (`double`)".to_owned(),
                        "GLSL ES has none, and desktop GLSL has it from 4.00: pass --glsl-version 450",
                    ));
                }
            }
        }
        Target::Msl(_) => {
            if let Some(span) = f64_use(module, info) {
                return Err(at(
                    span,
                    "Metal has no 64-bit floating point (`double`)".to_owned(),
                    "use 32-bit floats; SPIR-V, GLSL 4.50 and HLSL output can hold doubles",
                ));
            }
        }
        Target::Hlsl(_) => {
            if let Some(span) = functions(module).find_map(|f| {
                statement_where(&f.body, &|statement| match *statement {
                    Statement::ImageStore { image, .. } => matches!(
                        image_type(module, f, image),
                        Some(TypeInner::Image {
                            dim: ImageDimension::D1,
                            arrayed: true,
                            class: ImageClass::Storage { .. },
                        })
                    ),
                    _ => false,
                })
            }) {
                return Err(at(
                    span,
                    "HLSL output cannot hold a store to a 1D-array storage texture (`RWTexture1DArray`) yet".to_owned(),
                    "naga's HLSL writer indexes it with a 3-component `int3` built from two values, which no HLSL compiler reads (glslang: \"not enough data provided for construction\"); loads are fine; SPIR-V, MSL and GLSL output can hold it",
                ));
            }
        }
    }
    Ok(())
}

/// The first global whose texture type WGSL lacks: its handle, its name and what it is.
fn one_d_texture(module: &Module) -> Option<(Handle<naga::GlobalVariable>, &str, &'static str)> {
    module.global_variables.iter().find_map(|(h, var)| {
        let inner = match module.types[var.ty].inner {
            TypeInner::BindingArray { base, .. } => &module.types[base].inner,
            ref other => other,
        };
        let TypeInner::Image {
            dim: ImageDimension::D1,
            arrayed,
            class,
        } = *inner
        else {
            return None;
        };
        let missing = match (arrayed, class) {
            (_, ImageClass::Depth { .. }) => "1D depth texture (`texture_depth_1d`)",
            (true, ImageClass::Storage { .. }) => {
                "1D-array storage texture (`texture_storage_1d_array`)"
            }
            (true, _) => "1D-array texture (`texture_1d_array`)",
            (false, _) => return None,
        };
        Some((h, var.name.as_deref().unwrap_or("(unnamed)"), missing))
    })
}

/// Where to point at `global`: its declaration, or, in a module read from SPIR-V (whose
/// declarations have no source line), the first use that has one.
fn declaration_or_use(
    module: &Module,
    global: Handle<naga::GlobalVariable>,
    map_span: SpanMap<'_>,
) -> Option<Range<usize>> {
    module
        .global_variables
        .get_span(global)
        .to_range()
        .into_iter()
        .chain(functions(module).flat_map(|f| uses(f, global)))
        .find(|span| map_span(span.clone()).is_some())
}

/// The spans of `f`'s expressions that name `global` or read one that does (naga's SPIR-V
/// reader gives the global's own expression no span; the image sample that reads it has one).
fn uses(f: &naga::Function, global: Handle<naga::GlobalVariable>) -> Vec<Range<usize>> {
    let named: Vec<_> = f
        .expressions
        .iter()
        .filter(|(_, e)| matches!(e, Expression::GlobalVariable(g) if *g == global))
        .map(|(h, _)| h)
        .collect();
    f.expressions
        .iter()
        .filter(|(h, e)| {
            named.contains(h)
                || crate::walk::expression_operands(e)
                    .iter()
                    .any(|o| named.contains(o))
        })
        .filter_map(|(h, _)| f.expressions.get_span(h).to_range())
        .collect()
}

/// The span of the first statement in `block` (nested blocks included) that `wanted` picks.
fn statement_where(
    block: &Block,
    wanted: &dyn Fn(&Statement) -> bool,
) -> Option<Option<Range<usize>>> {
    block.span_iter().find_map(|(statement, span)| {
        if wanted(statement) {
            return Some(span.to_range());
        }
        match statement {
            Statement::Block(inner) => statement_where(inner, wanted),
            Statement::If { accept, reject, .. } => {
                statement_where(accept, wanted).or_else(|| statement_where(reject, wanted))
            }
            Statement::Loop {
                body, continuing, ..
            } => statement_where(body, wanted).or_else(|| statement_where(continuing, wanted)),
            Statement::Switch { cases, .. } => cases
                .iter()
                .find_map(|case| statement_where(&case.body, wanted)),
            _ => None,
        }
    })
}

/// The texture type of `image`, an expression of `f` naming a texture global.
fn image_type<'m>(
    module: &'m Module,
    f: &naga::Function,
    image: Handle<Expression>,
) -> Option<&'m TypeInner> {
    let Expression::GlobalVariable(global) = f.expressions[image] else {
        return None;
    };
    Some(&module.types[module.global_variables[global].ty].inner)
}

fn functions(module: &Module) -> impl Iterator<Item = &naga::Function> {
    module
        .functions
        .iter()
        .map(|(_, f)| f)
        .chain(module.entry_points.iter().map(|ep| &ep.function))
}

/// The span of the first statement that the WGSL writer puts more than
/// [`WGSL_BRACE_NESTING`] braces deep, `block` being at `level`.
fn too_deep(block: &Block, level: usize) -> Option<Option<Range<usize>>> {
    for (statement, span) in block.span_iter() {
        if level > WGSL_BRACE_NESTING {
            return Some(span.to_range());
        }
        let found = match statement {
            Statement::Block(inner) => too_deep(inner, level + 1),
            Statement::If { accept, reject, .. } => {
                too_deep(accept, level + 1).or_else(|| too_deep(reject, level + 1))
            }
            // `loop {` and, inside it, `continuing {`.
            Statement::Loop {
                body, continuing, ..
            } => too_deep(body, level + 1).or_else(|| too_deep(continuing, level + 2)),
            // `switch x {` and `case n: {`.
            Statement::Switch { cases, .. } => cases
                .iter()
                .find_map(|case| too_deep(&case.body, level + 2)),
            _ => None,
        };
        if let Some(found) = found {
            // A nested statement without a span of its own: point at this one.
            return Some(found.or_else(|| span.to_range()));
        }
    }
    None
}

/// An expression's span; for one the front end gave none (a call naga's GLSL reader turned
/// into a built-in), the span of the statement that evaluates it.
fn expression_span(f: &naga::Function, h: Handle<Expression>) -> Option<Range<usize>> {
    f.expressions.get_span(h).to_range().or_else(|| {
        let emits_h =
            |s: &Statement| matches!(s, Statement::Emit(range) if range.clone().any(|e| e == h));
        statement_where(&f.body, &emits_h).flatten()
    })
}

/// The first `override` whose initializer naga's WGSL writer cannot write: anything but
/// literals, constants, other overrides and their compositions.
fn override_expression(module: &Module) -> Option<Option<Range<usize>>> {
    fn writable(module: &Module, e: Handle<Expression>) -> bool {
        match &module.global_expressions[e] {
            Expression::Literal(_)
            | Expression::Constant(_)
            | Expression::Override(_)
            | Expression::ZeroValue(_) => true,
            Expression::Compose { components, .. } => {
                components.iter().all(|&c| writable(module, c))
            }
            Expression::Splat { value, .. } => writable(module, *value),
            _ => false,
        }
    }
    module
        .overrides
        .iter()
        .find(|(_, o)| o.init.is_some_and(|init| !writable(module, init)))
        .map(|(h, _)| module.overrides.get_span(h).to_range())
}

/// The first expression nested deeper than [`WGSL_EXPRESSION_NESTING`] as the WGSL writer
/// writes it: operands used more than once get a `let` of their own and start again at 0.
fn deep_expression(
    module: &Module,
    info: &naga::valid::ModuleInfo,
) -> Option<Option<Range<usize>>> {
    let handles = module.functions.iter().map(|(h, f)| (Some(h), f));
    let entries = module.entry_points.iter().map(|ep| (None, &ep.function));
    for (index, (handle, f)) in handles.chain(entries).enumerate() {
        let fun_info = match handle {
            Some(h) => &info[h],
            None => info.get_entry_point(index - module.functions.len()),
        };
        let mut depth = vec![0usize; f.expressions.len()];
        for (h, e) in f.expressions.iter() {
            let inline = |o: &Handle<Expression>| {
                let i = o.index();
                if i < h.index() && fun_info[*o].ref_count <= 1 {
                    depth[i]
                } else {
                    0
                }
            };
            let d = 1 + crate::walk::expression_operands(e)
                .iter()
                .map(inline)
                .max()
                .unwrap_or(0);
            if d > WGSL_EXPRESSION_NESTING {
                return Some(expression_span(f, h));
            }
            depth[h.index()] = d;
        }
    }
    None
}

/// A type nested deeper than [`WGSL_TYPE_NESTING`] as WGSL writes it (`array<array<...>>`;
/// structs are written by name and do not nest), and its span.
fn deep_type(module: &Module) -> Option<Option<Range<usize>>> {
    let mut depth: Vec<usize> = Vec::with_capacity(module.types.len());
    for (handle, ty) in module.types.iter() {
        let d = match ty.inner {
            TypeInner::Array { base, .. }
            | TypeInner::BindingArray { base, .. }
            | TypeInner::Pointer { base, .. } => 1 + depth[base.index()],
            TypeInner::Vector { .. }
            | TypeInner::Matrix { .. }
            | TypeInner::Atomic(_)
            | TypeInner::ValuePointer { .. } => 2,
            _ => 1,
        };
        if d > WGSL_TYPE_NESTING {
            return Some(module.types.get_span(handle).to_range());
        }
        depth.push(d);
    }
    None
}

/// Where a `SampleMask` built-in is declared: an entry point's argument (or a member of its
/// struct), or its result.
fn sample_mask(module: &Module) -> Option<Option<Range<usize>>> {
    use naga::{Binding, BuiltIn};
    let is_mask = |b: &Option<Binding>| matches!(b, Some(Binding::BuiltIn(BuiltIn::SampleMask)));
    let in_struct = |ty: Handle<naga::Type>| match &module.types[ty].inner {
        TypeInner::Struct { members, .. } => members.iter().any(|m| is_mask(&m.binding)),
        _ => false,
    };
    for ep in &module.entry_points {
        let f = &ep.function;
        for (i, arg) in f.arguments.iter().enumerate() {
            if is_mask(&arg.binding) || in_struct(arg.ty) {
                let span = f
                    .expressions
                    .iter()
                    .find(|(_, e)| matches!(e, Expression::FunctionArgument(n) if *n as usize == i))
                    .map(|(h, _)| f.expressions.get_span(h));
                return Some(span.and_then(|s| s.to_range()));
            }
        }
        if let Some(result) = &f.result {
            if is_mask(&result.binding) || in_struct(result.ty) {
                return Some(module.types.get_span(result.ty).to_range());
            }
        }
    }
    None
}

/// The second `continue` from inside a `switch` in one loop (nested loops counted apart).
fn switches_that_continue(block: &Block) -> Option<Option<Range<usize>>> {
    for statement in block.iter() {
        let found = match statement {
            Statement::Loop {
                body, continuing, ..
            } => {
                let mut continues = Vec::new();
                continues_in_switches(body, false, &mut continues);
                if continues.len() >= 2 {
                    return Some(continues[1].clone());
                }
                switches_that_continue(body).or_else(|| switches_that_continue(continuing))
            }
            Statement::Block(inner) => switches_that_continue(inner),
            Statement::If { accept, reject, .. } => {
                switches_that_continue(accept).or_else(|| switches_that_continue(reject))
            }
            Statement::Switch { cases, .. } => {
                cases.iter().find_map(|c| switches_that_continue(&c.body))
            }
            _ => None,
        };
        if found.is_some() {
            return found;
        }
    }
    None
}

/// Collects, for the loop whose body `block` is part of, the span of the first `continue`
/// inside each `switch` (`in_switch`: whether `block` is already inside one of them).
fn continues_in_switches(block: &Block, in_switch: bool, out: &mut Vec<Option<Range<usize>>>) {
    for (statement, span) in block.span_iter() {
        match statement {
            Statement::Continue if in_switch => {
                out.push(span.to_range());
                return;
            }
            Statement::Switch { cases, .. } => {
                let before = out.len();
                for case in cases {
                    if out.len() == before || in_switch {
                        continues_in_switches(&case.body, true, out);
                    }
                }
                if in_switch && out.len() > before {
                    return;
                }
            }
            Statement::Block(inner) => continues_in_switches(inner, in_switch, out),
            Statement::If { accept, reject, .. } => {
                continues_in_switches(accept, in_switch, out);
                continues_in_switches(reject, in_switch, out);
            }
            _ => {}
        }
    }
}

/// The `discard` that ends a function with a result (glslang drops the unreachable `return`
/// after an unconditional `discard`).
fn ends_in_discard(module: &Module) -> Option<Option<Range<usize>>> {
    fn last_kill(block: &Block) -> Option<Option<Range<usize>>> {
        let (statement, span) = block
            .span_iter()
            .filter(|(s, _)| !matches!(s, Statement::Emit(_)))
            .last()?;
        match statement {
            Statement::Kill => Some(span.to_range()),
            Statement::Block(inner) => last_kill(inner),
            _ => None,
        }
    }
    functions(module)
        .filter(|f| f.result.is_some())
        .find_map(|f| last_kill(&f.body))
}

/// The first call of a function GLSL ES 3.00 lacks, and its GLSL name.
fn es310_function(module: &Module) -> Option<(Option<Range<usize>>, &'static str)> {
    functions(module).find_map(|f| {
        f.expressions.iter().find_map(|(h, e)| {
            let Expression::Math { fun, .. } = e else {
                return None;
            };
            let name = match fun {
                MathFunction::CountOneBits => "bitCount",
                MathFunction::ReverseBits => "bitfieldReverse",
                MathFunction::ExtractBits => "bitfieldExtract",
                MathFunction::InsertBits => "bitfieldInsert",
                MathFunction::FirstTrailingBit => "findLSB",
                MathFunction::FirstLeadingBit => "findMSB",
                MathFunction::Pack4x8snorm => "packSnorm4x8",
                MathFunction::Pack4x8unorm => "packUnorm4x8",
                MathFunction::Unpack4x8snorm => "unpackSnorm4x8",
                MathFunction::Unpack4x8unorm => "unpackUnorm4x8",
                _ => return None,
            };
            Some((expression_span(f, h), name))
        })
    })
}

/// Where the module first computes with a 64-bit float: an expression of such a type, else the
/// type's declaration.
fn f64_use(module: &Module, info: &naga::valid::ModuleInfo) -> Option<Option<Range<usize>>> {
    let is_f64 = |inner: &TypeInner| {
        inner
            .scalar()
            .is_some_and(|s| s.kind == naga::ScalarKind::Float && s.width == 8)
    };
    let handles = module.functions.iter().map(|(h, f)| (Some(h), f));
    let entries = module.entry_points.iter().map(|ep| (None, &ep.function));
    for (index, (handle, f)) in handles.chain(entries).enumerate() {
        let fun_info = match handle {
            Some(h) => &info[h],
            None => info.get_entry_point(index - module.functions.len()),
        };
        // An operation rather than a constant it reads: a constant read from SPIR-V has the
        // span of its module-level declaration, which has no source line.
        let constant = |e: &Expression| {
            matches!(
                e,
                Expression::Constant(_) | Expression::Literal(_) | Expression::ZeroValue(_)
            )
        };
        let mut uses: Vec<_> = f
            .expressions
            .iter()
            .filter(|(h, _)| is_f64(fun_info[*h].ty.inner_with(&module.types)))
            .collect();
        uses.sort_by_key(|(_, e)| constant(e));
        if let Some(span) = uses
            .iter()
            .find_map(|(h, _)| f.expressions.get_span(*h).to_range())
        {
            return Some(Some(span));
        }
    }
    module
        .types
        .iter()
        .find(|(_, ty)| is_f64(&ty.inner))
        .map(|(h, _)| module.types.get_span(h).to_range())
}
