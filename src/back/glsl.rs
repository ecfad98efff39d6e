//! GLSL out (ES 3.00/3.10, desktop 3.30/4.50).
//!
//! naga's GLSL writer can convert its clip space to GL's, but that flag also flips y (wgpu's
//! GL back end renders upside down and flips at present). halfway leaves it off, so the image
//! is the right way up in plain GL; depth stays in naga's [0, 1] range, which GL draws
//! correctly (it only leaves GL's [-1, 0) depth range unused; `glClipControl` with
//! `GL_ZERO_TO_ONE` recovers it where available).

use naga::back::glsl;

use crate::back::GlslVersion;
use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

pub fn write(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    version: GlslVersion,
    entry: &naga::EntryPoint,
) -> Result<String, Diagnostic> {
    let version = match version {
        GlslVersion::Es300 => glsl::Version::new_gles(300),
        GlslVersion::Es310 => glsl::Version::new_gles(310),
        GlslVersion::Desktop330 => glsl::Version::Desktop(330),
        GlslVersion::Desktop450 => glsl::Version::Desktop(450),
    };
    let options = glsl::Options {
        version,
        writer_flags: glsl::WriterFlags::empty(),
        ..glsl::Options::default()
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage: entry.stage,
        entry_point: entry.name.clone(),
        multiview: None,
    };
    let mut text = String::new();
    glsl::Writer::new(
        &mut text,
        module,
        info,
        &options,
        &pipeline,
        naga::proc::BoundsCheckPolicies::default(),
    )
    .and_then(|mut w| w.write())
    .map_err(|e| Diagnostic::error(file, format!("GLSL back end: {}", full_message(&e))))?;
    Ok(text)
}
