//! What naga's GLSL writer cannot write, or writes as a file glslangValidator rejects, and
//! what the older GLSL versions lack.

use std::ops::Range;

use naga::{Expression, ImageDimension, MathFunction, Module, Statement, TypeInner};

use super::{expression_span, f64_use, image_type, sample_mask, Subject};
use crate::back::GlslVersion;
use crate::diagnostic::Diagnostic;
use crate::walk;

/// The first of these that `subject` holds for GLSL `version`, refused.
pub(super) fn check(subject: &Subject<'_>, version: GlslVersion) -> Result<(), Diagnostic> {
    let module = subject.module;
    if let Some((global, var)) = module
        .global_variables
        .iter()
        .find(|(_, var)| matches!(module.types[var.ty].inner, TypeInner::BindingArray { .. }))
    {
        let name = var.name.as_deref().unwrap_or("(unnamed)");
        return Err(subject.refuse(
            subject.declaration_or_use(global),
            format!("GLSL output cannot hold the array of resources `{name}`"),
            "naga's GLSL writer combines each texture with its sampler into one `sampler2D` and cannot for arrays of them (it would panic); SPIR-V, WGSL, MSL and HLSL output can hold it",
        ));
    }
    if matches!(version, GlslVersion::Es300 | GlslVersion::Desktop330) {
        if let Some(ep) = module
            .entry_points
            .iter()
            .find(|ep| ep.stage == naga::ShaderStage::Compute)
        {
            // An entry point has no span of its own. naga's GLSL reader makes it a wrapper
            // that calls the shader's `main`, a function that has one; otherwise, its first
            // statement that has one.
            let span = (module.functions.iter())
                .find(|(_, f)| f.name.as_deref() == Some(ep.name.as_str()))
                .and_then(|(h, _)| module.functions.get_span(h).to_range())
                .or_else(|| (ep.function.body.span_iter()).find_map(|(_, span)| span.to_range()));
            return Err(subject.refuse(
                span,
                format!(
                    "GLSL {} has no compute shaders (entry point `{}`)",
                    match version {
                        GlslVersion::Es300 => "ES 3.00",
                        _ => "3.30",
                    },
                    ep.name
                ),
                "GLSL ES 3.10 and desktop GLSL 4.30 added them: pass --glsl-version 310es (or 450)",
            ));
        }
    }
    if version == GlslVersion::Es300 {
        if let Some((span, name)) = es310_function(module) {
            return Err(subject.refuse(
                span,
                format!("GLSL ES 3.00 has no `{name}`"),
                "ES 3.10 added it: pass --glsl-version 310es (or 330/450)",
            ));
        }
    }
    subject.refuse_found(
        one_d_depth_comparison(module),
        "GLSL output cannot hold a depth comparison on a 1D texture yet",
        "naga's GLSL writer passes the coordinate and reference as a `vec2` where GLSL's `sampler1DShadow` functions take a `vec3` (glslangValidator finds no matching overload); SPIR-V, MSL and HLSL output can hold it",
    )?;
    subject.refuse_found(
        ends_in_discard(module),
        "GLSL output cannot hold a function that returns a value but ends in `discard`",
        "GLSL requires such a function to return a value, and naga writes no `return` after the `discard` (glslangValidator rejects the file); WGSL, MSL, HLSL and SPIR-V output can hold it",
    )?;
    subject.refuse_found(
        sample_mask(module),
        "GLSL output cannot carry a `sample_mask` built-in yet",
        "naga writes it as a scalar `uint`, and GLSL's gl_SampleMask and gl_SampleMaskIn are `int` arrays (glslangValidator rejects the file); GLSL ES has them only from 3.20; WGSL, MSL and HLSL output can hold it",
    )?;
    if version != GlslVersion::Desktop450 {
        subject.refuse_found(
            f64_use(module, subject.info),
            "this GLSL version has no 64-bit floating point (`double`)",
            "GLSL ES has none, and desktop GLSL has it from 4.00: pass --glsl-version 450",
        )?;
    }
    Ok(())
}

/// The first depth comparison (`ImageSample` with a reference) on a 1D texture.
fn one_d_depth_comparison(module: &Module) -> Option<Option<Range<usize>>> {
    walk::functions(module).find_map(|f| {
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
    })
}

/// The `discard` that ends a function with a result (glslang drops the unreachable `return`
/// after an unconditional `discard`).
fn ends_in_discard(module: &Module) -> Option<Option<Range<usize>>> {
    walk::functions(module)
        .filter(|f| f.result.is_some())
        .find_map(|f| match walk::final_statement(&f.body)? {
            (Statement::Kill, span) => Some(span.to_range()),
            _ => None,
        })
}

/// The first call of a function GLSL ES 3.00 lacks, and its GLSL name.
fn es310_function(module: &Module) -> Option<(Option<Range<usize>>, &'static str)> {
    walk::functions(module).find_map(|f| {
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
