//! naga's SPIR-V front end, with the debug lines taken out first ([`lines`]).

pub mod lines;
#[cfg(feature = "spv-in")]
mod sizes;
#[cfg(feature = "spv-in")]
mod spec_composites;

use crate::diagnostic::Diagnostics;
#[cfg(feature = "spv-in")]
use crate::{diagnostic::Diagnostic, guard, valid::full_message};

/// How the SPIR-V's clip space relates to naga's (y up, like WebGPU, Metal and D3D).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClipSpace {
    /// Ordinary Vulkan SPIR-V (y down): naga flips `Position.y` on the way in.
    Vulkan,
    /// SPIR-V compiled from source already in naga's convention (the legacy lowering's output
    /// through glslang): read as is.
    #[cfg_attr(not(feature = "glslang"), allow(dead_code))] // glslang's SPIR-V only
    Naga,
}

/// Reads SPIR-V words with naga (guarded); `clip_space` says whether naga flips `Position.y`
/// on the way in (ordinary Vulkan SPIR-V) or reads the module as is.
pub fn parse(file: &str, bytes: &[u8], clip_space: ClipSpace) -> Result<naga::Module, Diagnostics> {
    parse_with_lines(file, bytes, clip_space).map(|(module, _)| module)
}

/// [`parse`], also giving the source lines the module's spans (SPIR-V offsets) came from.
#[cfg(feature = "spv-in")]
pub fn parse_with_lines(
    file: &str,
    bytes: &[u8],
    clip_space: ClipSpace,
) -> Result<(naga::Module, lines::Lines), Diagnostics> {
    if bytes.len() < 20 || bytes.len() % 4 != 0 {
        return Err(Diagnostic::error(
            file,
            format!(
                "not a SPIR-V module: {} bytes (a module is a whole number of 4-byte words, at least a 5-word header)",
                bytes.len()
            ),
        )
        .into());
    }
    let options = naga::front::spv::Options {
        adjust_coordinate_space: clip_space == ClipSpace::Vulkan,
        strict_capabilities: false,
        block_ctx_dump_prefix: None,
    };
    let words = crate::spirv_words::bytes_to_words(bytes);
    // On the words as the file holds them, so that the error's span is the instruction's bytes.
    sizes::check(file, &words)?;
    let (words, lines) = lines::strip(&words);
    let words = spec_composites::localised(words);
    let result = guard::isolate(file, "naga's SPIR-V front end", || {
        naga::front::spv::Frontend::new(words.iter().copied(), &options).parse()
    })?;
    let module = result.map_err(|error| {
        Diagnostic::error(file, format!("invalid SPIR-V: {}", full_message(&error)))
    })?;
    // A shader module needs an OpEntryPoint (only Linkage modules may lack one); naga reads
    // a bare header as an empty module, which would translate to an empty file.
    if module.entry_points.is_empty() {
        return Err(
            Diagnostic::error(file, "the SPIR-V module has no entry point (OpEntryPoint)").into(),
        );
    }
    Ok((module, lines))
}

/// The stand-in for a build without naga's SPIR-V reader (feature `spv-in`): refuses, naming
/// the feature.
#[cfg(not(feature = "spv-in"))]
pub fn parse_with_lines(
    file: &str,
    _bytes: &[u8],
    _clip_space: ClipSpace,
) -> Result<(naga::Module, lines::Lines), Diagnostics> {
    Err(crate::features::left_out(file, "SPIR-V reader", "spv-in").into())
}
