//! HLSL out.

use naga::back::hlsl;

use crate::back::ShaderModel;
use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

/// Where a push-constant (immediates) block goes: D3D has no push constants, they become a
/// constant buffer. halfway's convention: `register(b0, space255)`, a space of its own, clear
/// of the descriptor sets' registers.
pub const IMMEDIATES: hlsl::BindTarget = hlsl::BindTarget {
    space: 255,
    register: 0,
    binding_array_size: None,
    dynamic_storage_buffer_offsets_index: None,
    restrict_indexing: false,
};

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
        immediates_target: Some(IMMEDIATES),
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
