//! SPIR-V out. naga's clip space is y-up (WebGPU, Metal, D3D); Vulkan's is y-down, so the
//! writer flips `Position.y` (`ADJUST_COORDINATE_SPACE`) and a Vulkan render draws the image
//! a GL, WebGPU or D3D render would.
//!
//! The SPIR-V version is the lowest that holds what the module uses: 1.0 (what every Vulkan
//! driver reads) unless the module needs more. naga declares the capability a construct needs
//! whatever version it is told to write, and subgroup operations (`GroupNonUniform*`, core in
//! SPIR-V 1.3) declared in a 1.0 module are invalid (`spirv-val` rejects it), so the module is
//! written again at the version its capabilities need. A version the user asks for
//! (`--spirv-version`) is written as asked; `support` has refused what it cannot hold.

use naga::back::spv::{self, WriterFlags};

use super::SpirvVersion;
use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

/// Writes SPIR-V of `version` (`None`: 1.0, or what the module's capabilities need) for
/// `entry` (`None`: every entry point in the module). The flags are naga's defaults minus
/// `DEBUG`, which naga adds in debug builds only: output must not depend on how halfway was
/// compiled.
pub fn write(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    entry: Option<&naga::EntryPoint>,
    version: Option<SpirvVersion>,
) -> Result<Vec<u32>, Diagnostic> {
    let asked = version.map(|v| (v.0, v.1));
    let words = write_version(file, module, info, entry, asked.unwrap_or((1, 0)))?;
    let words = match needed_version(&words).filter(|_| asked.is_none()) {
        Some(version) => write_version(file, module, info, entry, version)?,
        None => words,
    };
    Ok(with_runtime_descriptor_arrays(module, words))
}

/// `words` declaring `RuntimeDescriptorArray` (and its extension) where the module has a
/// runtime-sized array of resources. naga writes the array and leaves the capability out, and
/// Vulkan takes an `OpVariable` of an `OpTypeRuntimeArray` only with it (spirv-val:
/// VUID-StandaloneSpirv-OpTypeRuntimeArray-04680).
fn with_runtime_descriptor_arrays(module: &naga::Module, mut words: Vec<u32>) -> Vec<u32> {
    const OP_EXTENSION: u32 = 10;
    const OP_CAPABILITY: u32 = 17;
    const RUNTIME_DESCRIPTOR_ARRAY: u32 = 5302;
    const EXTENSION: &str = "SPV_EXT_descriptor_indexing";
    let runtime = module.global_variables.iter().any(|(_, var)| {
        matches!(
            module.types[var.ty].inner,
            naga::TypeInner::BindingArray {
                size: naga::ArraySize::Dynamic,
                ..
            }
        )
    });
    let Ok(instructions) = crate::spirv_words::module_instructions(&words) else {
        return words;
    };
    let capabilities: Vec<_> = (instructions.iter())
        .filter(|i| i.opcode == OP_CAPABILITY)
        .collect();
    let declared = capabilities
        .iter()
        .any(|i| i.word(1) == Some(RUNTIME_DESCRIPTOR_ARRAY));
    let Some(last) = capabilities.last().filter(|_| runtime && !declared) else {
        return words;
    };
    let mut name: Vec<u8> = EXTENSION.bytes().collect();
    name.resize(EXTENSION.len() / 4 * 4 + 4, 0);
    let has_extension = instructions.iter().any(|i| {
        i.opcode == OP_EXTENSION && crate::spirv_words::words_to_bytes(&i.words[1..]) == name
    });
    let mut added = vec![(2 << 16) | OP_CAPABILITY, RUNTIME_DESCRIPTOR_ARRAY];
    if !has_extension && words.get(1).is_some_and(|v| *v < 0x0001_0500) {
        let name = crate::spirv_words::bytes_to_words(&name);
        added.push(((1 + name.len() as u32) << 16) | OP_EXTENSION);
        added.extend(name);
    }
    let at = last.at + last.words.len();
    words.splice(at..at, added);
    words
}

/// The SPIR-V version a module written at 1.0 needs instead, when it declares a capability
/// 1.0 lacks (`None`: 1.0 holds it).
fn needed_version(words: &[u32]) -> Option<(u8, u8)> {
    const OP_CAPABILITY: u32 = 17;
    // GroupNonUniform (61) to GroupNonUniformQuad (68): SPIR-V 1.3's subgroup operations.
    let subgroup = 61..=68;
    let instructions = crate::spirv_words::module_instructions(words).ok()?;
    instructions
        .iter()
        .filter(|i| i.opcode == OP_CAPABILITY)
        .filter_map(|i| i.word(1))
        .any(|capability| subgroup.contains(&capability))
        .then_some((1, 3))
}

fn write_version(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    entry: Option<&naga::EntryPoint>,
    lang_version: (u8, u8),
) -> Result<Vec<u32>, Diagnostic> {
    let options = spv::Options {
        lang_version,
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
