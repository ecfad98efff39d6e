//! The one door to the back ends: [`write`] chooses the entry points, refuses what the target
//! cannot hold ([`super::support`]), and only then calls a writer. The writers are private to
//! `back`, so no caller can skip the check, and every module they see is a [`Parsed`], which
//! only validation makes.

use std::borrow::Cow;

#[cfg(feature = "glsl")]
use super::glsl;
#[cfg(feature = "hlsl")]
use super::hlsl;
#[cfg(any(feature = "msl", feature = "hlsl"))]
use super::inverse;
#[cfg(feature = "msl")]
use super::msl;
#[cfg(feature = "wgsl")]
use super::wgsl;
use super::{
    essl100, names, overrides, spec_constants, spv, support, Output, Target, WriteOptions,
};
use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::features;
use crate::guard;
use crate::parsed::Parsed;
use crate::source::Language;

/// Writes a parsed module to `target`. Guarded ([`crate::guard`]): a panic in naga's writer
/// becomes an error about the input.
pub fn write(parsed: &Parsed, target: Target) -> Result<Output, Diagnostics> {
    write_with(parsed, target, &WriteOptions::default())
}

/// [`write()`] with [`WriteOptions`] (the SPIR-V version).
pub fn write_with(
    parsed: &Parsed,
    target: Target,
    options: &WriteOptions,
) -> Result<Output, Diagnostics> {
    guard::isolate(parsed.file(), "the translator", || {
        write_unguarded(parsed, target, options)
    })?
}

fn write_unguarded(
    parsed: &Parsed,
    target: Target,
    options: &WriteOptions,
) -> Result<Output, Diagnostics> {
    let file = parsed.file();
    if let Some(refusal) = features::target_refusal(file, target) {
        return Err(refusal.into());
    }
    let single = || parsed.entry_point(parsed.stage());
    // SPIR-V, MSL and HLSL hold several entry points in one file; write them all when the
    // input had several and none was chosen.
    let chosen = || -> Result<Option<&naga::EntryPoint>, Diagnostic> {
        if parsed.entry().is_none()
            && parsed.stage().is_none()
            && parsed.module().entry_points.len() > 1
        {
            Ok(None)
        } else {
            single().map(Some)
        }
    };
    if parsed.module().entry_points.is_empty() && target != Target::Wgsl {
        return Err(no_entry_point(parsed, target).into());
    }
    let map_span = |span| parsed.original_span(span);
    // WGSL holds overrides as they are; the other writers take the declared defaults.
    let (module, info) = match target {
        Target::Wgsl => (Cow::Borrowed(parsed.module()), Cow::Borrowed(parsed.info())),
        _ => overrides::with_defaults(file, parsed.module(), parsed.info(), chosen()?, &map_span)?,
    };
    support::check(file, &module, &info, target, &map_span)?;
    let spirv_version = options.spirv_version;
    if let (Target::SpirV, Some(version)) = (target, spirv_version) {
        support::check_spirv_version(file, &module, &info, version, &map_span)?;
    }
    // Metal and HLSL have no `inverse`: the module gets helpers of its own.
    let polyfilled: Option<(naga::Module, naga::valid::ModuleInfo)> = match target {
        #[cfg(any(feature = "msl", feature = "hlsl"))]
        Target::Msl(_) | Target::Hlsl(_) => inverse::polyfilled(&module, &info)
            .map(|m| {
                let info = crate::valid::validate(file, &m, &|_| None)?;
                Ok::<_, Diagnostic>((m, info))
            })
            .transpose()?,
        _ => None,
    };
    let (module, info) = match &polyfilled {
        Some((m, i)) => (m, i),
        None => (&*module, &*info),
    };
    let shortened;
    let module = match target {
        Target::Glsl(_) | Target::Hlsl(_) | Target::Essl100(_) => {
            shortened = names::within_limit(module);
            &*shortened
        }
        _ => module,
    };
    // HLSL's registers were mapped to bindings on the way in; the HLSL and GLSL writers take
    // that mapping off again.
    #[cfg(any(feature = "glsl", feature = "hlsl"))]
    let from_hlsl = parsed.language() == Language::Hlsl;
    let output = match target {
        Target::SpirV => {
            let entry = chosen()?;
            let overrides = parsed.module().overrides.is_empty();
            let kept = (!overrides)
                .then(|| {
                    let (module, info) = (parsed.module(), parsed.info());
                    spec_constants::written(file, module, info, entry, spirv_version)
                })
                .flatten();
            match kept {
                Some(words) => Output::SpirV(words),
                None => Output::SpirV(spv::write(file, module, info, entry, spirv_version)?),
            }
        }
        #[cfg(feature = "wgsl")]
        Target::Wgsl => Output::Text(wgsl::write(file, module, info)?),
        #[cfg(feature = "msl")]
        Target::Msl(version) => {
            let slots = &parsed.interface().msl;
            Output::Text(msl::write(file, module, info, version, chosen()?, slots)?)
        }
        #[cfg(feature = "glsl")]
        Target::Glsl(version) => Output::Text(glsl::write(
            file,
            module,
            info,
            version,
            single()?,
            from_hlsl,
        )?),
        #[cfg(feature = "hlsl")]
        Target::Hlsl(model) => Output::Text(hlsl::write(
            file,
            module,
            info,
            model,
            chosen()?,
            from_hlsl,
        )?),
        Target::Essl100(precision) => {
            // The entry point of the module written (overrides applied, names shortened),
            // not the parsed one: its function's expressions are the ones `info` describes.
            let parsed_entry = single()?;
            let entry = module
                .entry_points
                .iter()
                .find(|ep| ep.name == parsed_entry.name && ep.stage == parsed_entry.stage)
                .unwrap_or(parsed_entry);
            let request = essl100::Request {
                file,
                entry,
                interface: parsed.interface(),
                legacy: parsed.language() == Language::LegacyGlsl,
                info,
                precision,
            };
            Output::Text(essl100::write(&request, module, &|span| {
                parsed.original_span(span)
            })?)
        }
        // Refused at the top, before any work; the arm only completes the match.
        #[cfg(not(all(feature = "wgsl", feature = "msl", feature = "glsl", feature = "hlsl")))]
        _ => {
            return Err(Diagnostics(
                features::target_refusal(file, target).into_iter().collect(),
            ))
        }
    };
    Ok(output)
}

/// A module without an entry point (a WGSL library file, say) is valid WGSL but no shader
/// for the other targets. The error points at the file's first declaration: the fact is
/// about the whole file, and that is where a reader starts looking.
fn no_entry_point(parsed: &Parsed, target: Target) -> Diagnostic {
    let module = parsed.module();
    let first = module
        .overrides
        .iter()
        .map(|(h, _)| module.overrides.get_span(h))
        .chain(
            module
                .constants
                .iter()
                .map(|(h, _)| module.constants.get_span(h)),
        )
        .chain(
            module
                .global_variables
                .iter()
                .map(|(h, _)| module.global_variables.get_span(h)),
        )
        .chain(
            module
                .functions
                .iter()
                .map(|(h, _)| module.functions.get_span(h)),
        )
        .filter_map(|span| parsed.original_span(span.to_range()?))
        .min_by_key(|span| span.start);
    let diag = Diagnostic::error(
        parsed.file(),
        format!(
            "the file declares no entry point, and {} output needs one",
            match target {
                Target::SpirV => "SPIR-V",
                Target::Msl(_) => "MSL",
                Target::Glsl(_) => "GLSL",
                Target::Hlsl(_) => "HLSL",
                Target::Wgsl => "WGSL",
                Target::Essl100(_) => "GLSL ES 1.00",
            }
        ),
    )
    .with_note("mark the shader's function `@vertex`, `@fragment` or `@compute` (WGSL output can hold a module without one)");
    match first {
        Some(span) => diag.with_span(span),
        None => diag,
    }
}
