//! SPIR-V out. naga's clip space is y-up (WebGPU, Metal, D3D); Vulkan's is y-down, so the
//! writer flips `Position.y` (`ADJUST_COORDINATE_SPACE`) and a Vulkan render draws the image
//! a GL, WebGPU or D3D render would.

use naga::back::spv::{self, WriterFlags};

use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

/// Writes SPIR-V 1.0 for `entry` (`None`: every entry point in the module). The flags are
/// naga's defaults minus `DEBUG`, which naga adds in debug builds only: output must not
/// depend on how halfway was compiled.
pub fn write(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    entry: Option<&naga::EntryPoint>,
) -> Result<Vec<u32>, Diagnostic> {
    let options = spv::Options {
        lang_version: (1, 0),
        flags: WriterFlags::ADJUST_COORDINATE_SPACE
            | WriterFlags::LABEL_VARYINGS
            | WriterFlags::CLAMP_FRAG_DEPTH,
        // naga declares `StorageInputOutput16` for every module with an f16 type when this is
        // on; halfway's f16 modules keep their interface in f32 (`crate::precision`), and
        // lavapipe has no `storageInputOutput16`.
        use_storage_input_output_16: false,
        ..spv::Options::default()
    };
    let pipeline = entry.map(|ep| spv::PipelineOptions {
        shader_stage: ep.stage,
        entry_point: ep.name.clone(),
    });
    spv::write_vec(module, info, &options, pipeline.as_ref())
        .map_err(|e| Diagnostic::error(file, format!("SPIR-V back end: {}", full_message(&e))))
}
