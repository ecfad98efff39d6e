//! GLSL out (ES 3.00/3.10, desktop 3.30/4.50).
//!
//! naga's GLSL writer can convert its clip space to GL's, but that flag also flips y (wgpu's
//! GL back end renders upside down and flips at present). halfway leaves it off, so the image
//! is the right way up in plain GL; depth stays in naga's [0, 1] range, which GL draws
//! correctly (it only leaves GL's [-1, 0) depth range unused; `glClipControl` with
//! `GL_ZERO_TO_ONE` recovers it where available).
//!
//! naga names each uniform and storage block after its type, a counter and the stage
//! (`halfway_Uniforms_block_0Vertex`), so the two stages of one program declare two different
//! blocks, and GL links them as two. halfway renames each block after its set and binding
//! (`halfway_Uniforms_block_0_0`): the stages of a pair that share a buffer declare the same
//! block, as the interface map says, and a GL host binds it once by name.
//!
//! Where the dialect has `layout(binding = N)` (GLSL 4.20+, ES 3.10), each resource of set 0
//! gets its interface-map binding as its GL binding (uniform-buffer binding point, texture
//! unit): the two stages of a program then agree, as a linked GL program needs, and GL keeps
//! buffer binding points and texture units apart, so Vulkan's one number space maps onto both.
//! Other sets have no GL equivalent and stay unbound, to be bound by name.
//!
//! A module compiled from HLSL has its register classes at fixed binding offsets (`tN` at
//! 32 + N, `uN` at 160 + N: `interface::hlsl_bindings`), past GL's unit limits
//! (glslang takes at most 80 texture units and 8 image units). GL has a unit space per class
//! as D3D has a register file per class, so there the offset comes off again: `register(t1)`
//! is texture unit 1 and `register(u0)` image unit 0, as a port from D3D expects. Blocks keep
//! their binding (`bN` is N already, and GL links a block's binding across stages).

use naga::back::glsl;

use crate::back::GlslVersion;
use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

/// Writes GLSL of `version`; the binding rule (set 0's binding as the GL binding point) is this module's, so every caller gets the same one.
pub fn write(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    version: GlslVersion,
    entry: &naga::EntryPoint,
    from_hlsl: bool,
) -> Result<String, Diagnostic> {
    let version = match version {
        GlslVersion::Es300 => glsl::Version::new_gles(300),
        GlslVersion::Es310 => glsl::Version::new_gles(310),
        GlslVersion::Desktop330 => glsl::Version::Desktop(330),
        GlslVersion::Desktop450 => glsl::Version::Desktop(450),
    };
    let binding_map = gl_bindings(module, from_hlsl);
    let options = glsl::Options {
        version,
        writer_flags: glsl::WriterFlags::empty(),
        binding_map,
        ..glsl::Options::default()
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage: entry.stage,
        entry_point: entry.name.clone(),
        multiview: None,
    };
    let mut text = String::new();
    let reflection = glsl::Writer::new(
        &mut text,
        module,
        info,
        &options,
        &pipeline,
        naga::proc::BoundsCheckPolicies::default(),
    )
    .and_then(|mut w| w.write())
    .map_err(|e| Diagnostic::error(file, format!("GLSL back end: {}", full_message(&e))))?;
    for (&handle, name) in &reflection.uniforms {
        let var = &module.global_variables[handle];
        if !matches!(
            var.space,
            naga::AddressSpace::Uniform | naga::AddressSpace::Storage { .. }
        ) {
            continue;
        }
        let (Some(binding), Some((prefix, _))) =
            (var.binding.as_ref(), name.rsplit_once("_block_"))
        else {
            continue;
        };
        // The declaration `uniform NAME { ...` is the block name's only use.
        let shared = format!("{prefix}_block_{}_{} ", binding.group, binding.binding);
        text = text.replacen(&format!("{name} "), &shared, 1);
        // naga names the block's one member after the stage too (`_group_0_binding_0_vs`),
        // and GL links a block only where both stages declare the same members: the stage
        // suffix goes.
        let member = format!("_group_{}_binding_{}", binding.group, binding.binding);
        let staged = format!("{member}_{}", stage_suffix(entry.stage));
        text = rename_identifier(&text, &staged, &member);
    }
    Ok(text)
}

/// The suffix naga's GLSL writer gives a block member for `stage`.
fn stage_suffix(stage: naga::ShaderStage) -> &'static str {
    match stage {
        naga::ShaderStage::Vertex => "vs",
        naga::ShaderStage::Fragment => "fs",
        _ => "cs",
    }
}

/// `text` with every whole identifier `from` replaced by `to` (not inside longer names).
fn rename_identifier(text: &str, from: &str, to: &str) -> String {
    let is_ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find(from) {
        let before = rest[..at].chars().next_back();
        let after = rest[at + from.len()..].chars().next();
        out.push_str(&rest[..at]);
        if before.is_some_and(is_ident) || after.is_some_and(is_ident) {
            out.push_str(from);
        } else {
            out.push_str(to);
        }
        rest = &rest[at + from.len()..];
    }
    out.push_str(rest);
    out
}

/// GL binding numbers by the rule in the module docs.
fn gl_bindings(module: &naga::Module, from_hlsl: bool) -> glsl::BindingMap {
    module
        .global_variables
        .iter()
        .filter_map(|(_, var)| {
            let binding = var.binding?;
            // Textures and images only: GL has one binding space for all storage buffers,
            // where `t1` and `u1` buffers would meet.
            let image = matches!(module.types[var.ty].inner, naga::TypeInner::Image { .. });
            let register_base = match from_hlsl && image {
                true => crate::interface::hlsl_bindings::class_base(module, var),
                false => 0,
            };
            let unit = u8::try_from(binding.binding - register_base).ok()?;
            (binding.group == 0).then_some((binding, unit))
        })
        .collect()
}
