//! What each target cannot take, refused with a located error before its writer runs.
//!
//! naga's writers assume what they are given fits the target; where it does not, they write a
//! file the target's own tools reject (exit 0 with an invalid file), or they panic. Each check
//! here names one such case, found by fuzzing halfway and confirmed with the target's
//! independent checker (spirv-val, naga's WGSL parser, glslangValidator), one file per target:
//!
//! - `wgsl`: more than [`wgsl::WGSL_BRACE_NESTING`] nested blocks in a function (the
//!   WGSL specification's limit, which naga's WGSL parser enforces), array types nested
//!   deeper than [`wgsl::WGSL_TYPE_NESTING`] and expressions deeper than
//!   [`wgsl::WGSL_EXPRESSION_NESTING`]
//!   (naga's parser stops there); an `override` initialised by an operation (the writer
//!   panics); 1D-array and 1D depth textures (`texture_1d_array`, `texture_storage_1d_array`,
//!   `texture_depth_1d`), which HLSL (`Texture1DArray`, `RWTexture1DArray`, a `Texture1D`
//!   read with `SampleCmp`) and SPIR-V have and WGSL does not, though naga writes the names.
//!   What slips past this list is caught after writing: [`super::wgsl`] parses and validates
//!   its own text again, so a gap not named here is still never a file.
//! - `spirv`: `SampleMask` built-ins (naga declares a scalar `u32`; Vulkan requires an array
//!   of 32-bit integers), and a loop whose body holds two `switch` statements that `continue`
//!   (naga writes an invalid case construct).
//! - `glsl`: arrays of textures or samplers (the writer panics), the sample mask (naga writes
//!   a scalar where GLSL has an `int` array), a function with a result that ends in `discard`
//!   (naga writes no `return` after it), a depth comparison on a 1D texture (naga passes a
//!   `vec2` where GLSL takes a `vec3`); for GLSL ES 3.00 the integer bit functions and 4x8
//!   packing, which ES 3.10 added; for GLSL ES and GLSL 3.30 64-bit floats.
//! - MSL: 64-bit floats (Metal has no `double`).
//! - HLSL: a store to a `RWTexture1DArray` (naga writes an `int3` index from two values).
//!
//! This file holds what several targets share: where to point at a global, an expression, a
//! sample mask, a 64-bit float. Every walk over the module's statements and expressions goes
//! through `crate::walk`. Spans in the module point into the text naga parsed; `map_span`
//! takes them to the user's file (the legacy lowering's source map).

mod glsl;
mod spirv;
mod wgsl;

use std::ops::Range;

use naga::valid::ModuleInfo;
use naga::{
    Expression, GlobalVariable, Handle, ImageClass, ImageDimension, Module, Statement, TypeInner,
};

use crate::back::Target;
use crate::diagnostic::{Diagnostic, SpanMap};
use crate::walk;

/// Refuses what `target` cannot hold in `module`.
pub fn check(
    file: &str,
    module: &Module,
    info: &ModuleInfo,
    target: Target,
    map_span: SpanMap<'_>,
) -> Result<(), Diagnostic> {
    let subject = Subject {
        file,
        module,
        info,
        map_span,
    };
    match target {
        Target::Wgsl => wgsl::check(&subject),
        Target::SpirV => spirv::check(&subject),
        Target::Glsl(version) => glsl::check(&subject, version),
        // GLSL ES 1.00 is halfway's own writer: it refuses what it cannot write as it meets
        // it (`back/essl100/refusals.rs`), where its shape recognition decides.
        Target::Essl100(_) => Ok(()),
        Target::Msl(_) => {
            subject.refuse_found(
                f64_use(module, info),
                "Metal has no 64-bit floating point (`double`)",
                "use 32-bit floats; SPIR-V, GLSL 4.50 and HLSL output can hold doubles",
            )?;
            subject.refuse_found(
                inverse_4x4(module, info),
                "MSL output cannot hold `inverse` of a 4x4 matrix",
                "Metal has no `inverse`; halfway writes helpers for 2x2 and 3x3 matrices only; SPIR-V, WGSL and GLSL output can hold it",
            )
        }
        Target::Hlsl(_) => {
            subject.refuse_found(
                one_d_array_store(module),
                "HLSL output cannot hold a store to a 1D-array storage texture (`RWTexture1DArray`) yet",
                "naga's HLSL writer indexes it with a 3-component `int3` built from two values, which no HLSL compiler reads (glslang: \"not enough data provided for construction\"); loads are fine; SPIR-V, MSL and GLSL output can hold it",
            )?;
            subject.refuse_found(
                inverse_4x4(module, info),
                "HLSL output cannot hold `inverse` of a 4x4 matrix",
                "HLSL has no matrix inverse; halfway writes helpers for 2x2 and 3x3 matrices only; SPIR-V, WGSL and GLSL output can hold it",
            )?;
            runtime_binding_array(&subject)
        }
    }
}

/// Refuses, for SPIR-V output of `version`, what that version cannot hold: subgroup
/// operations before SPIR-V 1.3 (naga declares `GroupNonUniform*` whatever version it writes).
pub fn check_spirv_version(
    file: &str,
    module: &Module,
    info: &ModuleInfo,
    version: crate::back::SpirvVersion,
    map_span: SpanMap<'_>,
) -> Result<(), Diagnostic> {
    if version >= crate::back::SpirvVersion::SUBGROUPS {
        return Ok(());
    }
    let subject = Subject {
        file,
        module,
        info,
        map_span,
    };
    subject.refuse_found(
        spirv::subgroup_operation(module),
        format!(
            "SPIR-V {}.{} has no subgroup operations",
            version.0, version.1
        ),
        "SPIR-V 1.3 made them core: pass --spirv-version 1.3 or later, or leave the version out (halfway then writes the lowest version that holds the module)",
    )
}

/// The module a target's checks read, and where its spans are in the user's file.
struct Subject<'a> {
    file: &'a str,
    module: &'a Module,
    info: &'a ModuleInfo,
    map_span: SpanMap<'a>,
}

impl Subject<'_> {
    /// The refusal: `message` at `span` (when the user's file has it), and `note`, which says
    /// why and what to do instead.
    fn refuse(
        &self,
        span: Option<Range<usize>>,
        message: impl Into<String>,
        note: &str,
    ) -> Diagnostic {
        let diag = Diagnostic::error(self.file, message).with_note(note);
        match span.and_then(self.map_span) {
            Some(span) => diag.with_span(span),
            None => diag,
        }
    }

    /// The refusal where `found` (the span of what the target cannot hold, itself `None`
    /// where the module has no span for it) is `Some`, as [`Subject::refuse`] makes it.
    fn refuse_found(
        &self,
        found: Option<Option<Range<usize>>>,
        message: impl Into<String>,
        note: &str,
    ) -> Result<(), Diagnostic> {
        match found {
            Some(span) => Err(self.refuse(span, message, note)),
            None => Ok(()),
        }
    }

    /// Where to point at `global`: its declaration, or, in a module read from SPIR-V (whose
    /// declarations have no source line), the first use that has one.
    fn declaration_or_use(&self, global: Handle<GlobalVariable>) -> Option<Range<usize>> {
        let module = self.module;
        module
            .global_variables
            .get_span(global)
            .to_range()
            .into_iter()
            .chain(walk::functions(module).flat_map(|f| uses(f, global)))
            .find(|span| (self.map_span)(span.clone()).is_some())
    }
}

/// The spans of `f`'s expressions that name `global` or read one that does (naga's SPIR-V
/// reader gives the global's own expression no span; the image sample that reads it has one).
fn uses(f: &naga::Function, global: Handle<GlobalVariable>) -> Vec<Range<usize>> {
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
                || walk::expression_operands(e)
                    .iter()
                    .any(|o| named.contains(o))
        })
        .filter_map(|(h, _)| f.expressions.get_span(h).to_range())
        .collect()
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

/// An expression's span; for one the front end gave none (a call naga's GLSL reader turned
/// into a built-in), the span of the statement that evaluates it.
fn expression_span(f: &naga::Function, h: Handle<Expression>) -> Option<Range<usize>> {
    f.expressions.get_span(h).to_range().or_else(|| {
        walk::find_statement(&f.body, |statement, span, _| {
            matches!(statement, Statement::Emit(range) if range.clone().any(|e| e == h))
                .then(|| span.to_range())
        })
        .flatten()
    })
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

/// Where the module first computes with a 64-bit float: an expression of such a type, else the
/// type's declaration.
fn f64_use(module: &Module, info: &ModuleInfo) -> Option<Option<Range<usize>>> {
    let is_f64 = |inner: &TypeInner| {
        inner
            .scalar()
            .is_some_and(|s| s.kind == naga::ScalarKind::Float && s.width == 8)
    };
    for (f, fun_info) in walk::functions_with_info(module, info) {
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

/// Where the module first takes `inverse` of a 4x4 matrix.
fn inverse_4x4(module: &Module, info: &ModuleInfo) -> Option<Option<Range<usize>>> {
    walk::functions_with_info(module, info).find_map(|(f, fun_info)| {
        f.expressions.iter().find_map(|(h, e)| match *e {
            Expression::Math {
                fun: naga::MathFunction::Inverse,
                arg,
                ..
            } if matches!(
                fun_info[arg].ty.inner_with(&module.types),
                TypeInner::Matrix {
                    columns: naga::VectorSize::Quad,
                    ..
                }
            ) =>
            {
                Some(expression_span(f, h))
            }
            _ => None,
        })
    })
}

/// A runtime-sized array of resources (`binding_array<T>` without a size, SPIR-V's
/// `OpTypeRuntimeArray` of images or samplers): naga's HLSL writer has no size to write for it.
fn runtime_binding_array(subject: &Subject<'_>) -> Result<(), Diagnostic> {
    let module = subject.module;
    let Some((global, var)) = module.global_variables.iter().find(|(_, var)| {
        matches!(
            module.types[var.ty].inner,
            TypeInner::BindingArray {
                size: naga::ArraySize::Dynamic,
                ..
            }
        )
    }) else {
        return Ok(());
    };
    let name = var.name.as_deref().unwrap_or("(unnamed)");
    Err(subject.refuse(
        subject.declaration_or_use(global),
        format!("HLSL output cannot hold the runtime-sized array of resources `{name}`"),
        "naga's HLSL writer declares every resource array with a fixed size; give the array a size in the shader; SPIR-V, WGSL and MSL output can hold it",
    ))
}

/// The first store to a 1D-array storage texture (HLSL's `RWTexture1DArray`).
fn one_d_array_store(module: &Module) -> Option<Option<Range<usize>>> {
    walk::functions(module).find_map(|f| {
        walk::find_statement(&f.body, |statement, span, _| match *statement {
            Statement::ImageStore { image, .. }
                if matches!(
                    image_type(module, f, image),
                    Some(TypeInner::Image {
                        dim: ImageDimension::D1,
                        arrayed: true,
                        class: ImageClass::Storage { .. },
                    })
                ) =>
            {
                Some(span.to_range())
            }
            _ => None,
        })
    })
}
