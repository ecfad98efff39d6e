//! glslang's SPIR-V read back as a naga module: the `--via glslang` GLSL path and the HLSL
//! front end, as `translate` calls them.

use super::{buffers, compile, hlsl, Input, Isolation};
use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::front::spirv::{self, lines::Lines};
use crate::source::{Source, Stage};
use crate::spirv_words::words_to_bytes;

/// Vulkan GLSL (440–460, or the legacy lowering's 450) through glslang to a naga module, with
/// the source lines of its spans.
pub(crate) fn read_glsl(
    file: &str,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
    isolation: &Isolation,
) -> Result<(naga::Module, Lines), Diagnostics> {
    let (mut module, lines) = read(file, text, stage, Input::Glsl, defines, isolation)?;
    hlsl::unname_empty_globals(&mut module);
    Ok((module, lines))
}

/// HLSL through glslang to a naga module, with the source lines of its spans. HLSL has no
/// `main` by rule, so `entry` is required.
pub(crate) fn read_hlsl(
    source: &Source,
    stage: Stage,
    entry: Option<&str>,
    defines: &[(String, String)],
    isolation: &Isolation,
) -> Result<(naga::Module, Lines), Diagnostics> {
    let entry = entry.ok_or_else(|| {
        Diagnostic::error(&source.name, "HLSL needs an entry point")
            .with_note("pass --entry NAME, e.g. --entry PSMain")
    })?;
    let input = Input::Hlsl { entry };
    let (mut module, lines) = read(
        &source.name,
        source.text()?,
        stage,
        input,
        defines,
        isolation,
    )?;
    // glslang puts `u` buffers in the `t` range and every append/consume counter on 0/0.
    buffers::assign_buffer_bindings(&mut module);
    // glslang names HLSL functions and entry-point IO after HLSL's overload mangling.
    hlsl::readable_names(&mut module);
    Ok((module, lines))
}

/// glslang → SPIR-V → naga. The SPIR-V is read in naga's clip space (no y flip): halfway's
/// GLSL already is in it (both GLSL paths must agree), and so is D3D's, for HLSL. glslang
/// writes `OpLine`s, which become the module's lines in `text`.
fn read(
    file: &str,
    text: &str,
    stage: Stage,
    input: Input<'_>,
    defines: &[(String, String)],
    isolation: &Isolation,
) -> Result<(naga::Module, Lines), Diagnostics> {
    let words = compile(file, text, stage, input, defines, isolation)?;
    let (module, lines) =
        spirv::parse_with_lines(file, &words_to_bytes(&words), spirv::ClipSpace::Naga)?;
    Ok((module, lines.in_text(text)))
}
