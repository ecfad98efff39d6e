//! HLSL out.

use naga::back::hlsl;

use crate::back::ShaderModel;
use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

/// Writes HLSL for `entry` (`None`: every entry point).
pub fn write(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    model: ShaderModel,
    entry: Option<&naga::EntryPoint>,
) -> Result<String, Diagnostic> {
    let options = hlsl::Options {
        shader_model: model.0,
        ..hlsl::Options::default()
    };
    let pipeline = hlsl::PipelineOptions {
        entry_point: entry.map(|ep| (ep.stage, ep.name.clone())),
    };
    let mut text = String::new();
    hlsl::Writer::new(&mut text, &options, &pipeline)
        .write(module, info, None)
        .map_err(|e| Diagnostic::error(file, format!("HLSL back end: {}", full_message(&e))))?;
    Ok(text)
}
