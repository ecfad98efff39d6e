//! The interface map: what a host needs to feed a translated shader.
//!
//! A legacy shader names its inputs (`attribute vec3 inputPosition;`, `uniform vec3 lightPos;`,
//! `uniform sampler2D tex;`) and leaves locations, bindings and buffer layout to the GL
//! driver. Vulkan and WebGPU need them explicit, so the legacy lowering chooses them and
//! reports its choices here; `halfway translate --reflect` prints this as JSON and the runners
//! build vertex layouts and uniform buffers from it instead of repeating constants by hand.
//! For inputs that already carry explicit bindings (GLSL 450, HLSL, WGSL, SPIR-V) the same map
//! is read back from the naga module by `reflect`.

use serde::{Deserialize, Serialize};

/// GLSL precision qualifiers. The lowering removes them from the code (Vulkan GLSL 450 and
/// naga ignore them) and keeps them here as information.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum QualifierPrecision {
    /// `lowp`: at least 8 bits of fraction in ESSL 1.00 (about 1/256).
    Lowp,
    /// `mediump`: at least 10 bits of fraction in ESSL 1.00, like f16.
    Mediump,
    /// `highp`: f32 in practice; optional in an ESSL 1.00 fragment shader.
    Highp,
}

/// A vertex input (`attribute` in legacy GLSL).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Attribute {
    /// The name in the source: what a host that feeds by name (GL, the runners) goes by.
    pub name: String,
    /// The `layout(location = N)` the lowering chose (or the input declared): the vertex
    /// buffer layout's shader location.
    pub location: u32,
    /// GLSL type name: `float`, `vec3`, `mat4`, ...
    #[serde(rename = "type")]
    pub ty: String,
    /// The precision qualifier the source gave, kept as information (the code drops it).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub precision: Option<QualifierPrecision>,
}

/// A value passed from the vertex to the fragment stage (`varying` in legacy GLSL).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Varying {
    /// The name in the source, the same in both stages of a legacy pair.
    pub name: String,
    /// The location the two stages agree on: the lowering numbers a pair's varyings once, so
    /// that the vertex output and the fragment input match without a link step.
    pub location: u32,
    /// GLSL type name: `float`, `vec3`, ...
    #[serde(rename = "type")]
    pub ty: String,
    /// The precision qualifier the source gave, kept as information (the code drops it).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub precision: Option<QualifierPrecision>,
}

/// A fragment output (`gl_FragColor`, `gl_FragData[n]`, or a named `out`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct FragmentOutput {
    /// The name in the source: `gl_FragColor`, `gl_FragData[1]`, ...
    pub name: String,
    /// The colour attachment it writes (`gl_FragData[n]` goes to location n).
    pub location: u32,
    /// GLSL type name: `vec4` for the legacy built-ins.
    #[serde(rename = "type")]
    pub ty: String,
}

/// One member of the uniform block, std140 layout.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct UniformMember {
    /// The name in the source (for struct members of a struct uniform: `light.position`).
    pub name: String,
    /// Byte offset in the block.
    pub offset: u32,
    /// Byte size of the member, std140 (an array counts its padded stride times its length).
    pub size: u32,
    /// GLSL type name of the member (of one element, for an array): `vec3`, `mat4`, `int`,
    /// ...; what a host's value must have the shape of.
    #[serde(rename = "type")]
    pub ty: String,
    /// Array length, for `uniform vec4 a[4];`.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub array_len: Option<u32>,
    /// Array stride in bytes (std140 rounds element sizes up to 16).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub array_stride: Option<u32>,
    /// The precision qualifier the source gave, kept as information (the code drops it).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub precision: Option<QualifierPrecision>,
    /// The value of a GLSL 1.20 initializer (`uniform float x = 1.0;`), components in order
    /// (matrices column by column), as a JSON array of numbers. A uniform buffer has no
    /// defaults: the host uploads it.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub default: Option<serde_json::Value>,
    /// What the host must know about a member the lowering added (`halfway_viewportHeight`).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub note: Option<String>,
}

/// A uniform buffer: in legacy GLSL, the block the lowering gathers the loose uniforms into.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct UniformBlock {
    /// Block name in the generated code.
    pub name: String,
    /// Descriptor set (WGSL `@group`) the host binds the buffer in.
    pub set: u32,
    /// Binding within the set.
    pub binding: u32,
    /// Total size in bytes, rounded up to 16 as std140 requires.
    pub size: u32,
    /// The members by source name, each with its offset: all a host needs to fill the buffer.
    pub members: Vec<UniformMember>,
}

/// What a legacy combined sampler (`uniform sampler2D tex;`) became: a texture and a sampler
/// at two bindings, since naga reads no combined image-samplers.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SamplerBinding {
    /// The name in the source.
    pub name: String,
    /// `sampler2D`, `samplerCube`, ...
    #[serde(rename = "type")]
    pub ty: String,
    /// Descriptor set of both halves.
    pub set: u32,
    /// Binding of the sampled image (the texture half).
    pub texture_binding: u32,
    /// Binding of the sampler half.
    pub sampler_binding: u32,
    /// The names the generated code gives the texture and the sampler.
    pub texture_name: String,
    /// See [`SamplerBinding::texture_name`].
    pub sampler_name: String,
}

/// Everything a host needs to bind one shader (or one vertex/fragment pair).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct InterfaceMap {
    /// Vertex inputs (empty for other stages).
    pub attributes: Vec<Attribute>,
    /// Values between the stages: a vertex stage's outputs, a fragment stage's inputs.
    pub varyings: Vec<Varying>,
    /// Fragment outputs (empty for other stages).
    pub outputs: Vec<FragmentOutput>,
    /// Uniform buffers with their std140 layout, keyed by (set, binding).
    pub uniform_blocks: Vec<UniformBlock>,
    /// Combined samplers split into texture and sampler bindings.
    pub samplers: Vec<SamplerBinding>,
    /// The default float precision a `precision` statement set, per stage, if any.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub default_float_precision: Option<QualifierPrecision>,
    /// Metal's argument slots for the resources above (the rule in `back/msl/slots.rs`).
    #[serde(skip_serializing_if = "MslSlots::is_empty", default)]
    pub msl: MslSlots,
}

/// Which of Metal's three argument tables a resource takes a slot in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MslTable {
    /// `[[buffer(n)]]`: uniform and storage buffers.
    Buffer,
    /// `[[texture(n)]]`: sampled, depth and storage textures.
    Texture,
    /// `[[sampler(n)]]`.
    Sampler,
}

/// One resource's Metal slot: Metal has no descriptor sets, so every `(set, binding)` pair
/// becomes an index in one of three tables.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct MslSlot {
    /// The resource's name in the module (`halfway_Uniforms`, `halfway_tex_texture`, ...).
    pub name: String,
    /// The resource's descriptor set in the SPIR-V/WGSL outputs.
    pub set: u32,
    /// The resource's binding in that set.
    pub binding: u32,
    /// Which of Metal's tables the slot is in.
    pub table: MslTable,
    /// The index in that table (`[[buffer(slot)]]`, ...).
    pub slot: u32,
}

/// Metal's slots for a module's resources, the same for each of its entry points.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct MslSlots {
    /// One slot per bound resource.
    pub resources: Vec<MslSlot>,
    /// The buffer slot of the array of buffer sizes naga's MSL reads for runtime-sized arrays.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub sizes_buffer: Option<u32>,
    /// The buffer slot of the immediate data (push constants).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub immediates_buffer: Option<u32>,
}

impl MslSlots {
    /// No slot at all: the map of a non-MSL translation leaves the `msl` key out of its JSON.
    pub fn is_empty(&self) -> bool {
        self.resources.is_empty() && self.sizes_buffer.is_none() && self.immediates_buffer.is_none()
    }
}

impl InterfaceMap {
    /// The uniform member with this source name, in any block, with its block.
    pub fn uniform(&self, name: &str) -> Option<(&UniformBlock, &UniformMember)> {
        self.uniform_blocks
            .iter()
            .find_map(|b| b.members.iter().find(|m| m.name == name).map(|m| (b, m)))
    }

    /// The vertex input with this source name.
    pub fn attribute(&self, name: &str) -> Option<&Attribute> {
        self.attributes.iter().find(|a| a.name == name)
    }
}

/// Where HLSL registers land in Vulkan bindings (descriptor set = the register's `space`).
///
/// D3D has a separate register file per class (`b` constant buffers, `t` textures and
/// structured buffers, `s` samplers, `u` unordered access views); Vulkan has one binding
/// number space per set. glslang maps `register(t1)` and `register(s1)` both to binding 1,
/// which naga then rejects as a conflict. So each class is shifted to its own range:
/// `bN` → N, `sN` → 16 + N (D3D has 16 sampler slots), `tN` → 32 + N (128 slots),
/// `uN` → 160 + N. The host binds its resources at these numbers; the GLSL back end takes
/// the offsets off again for GL, which has a unit space per class (`back::glsl`).
pub(crate) mod hlsl_bindings {
    /// First binding of constant buffers (`b` registers).
    pub const CBUFFER: u32 = 0;
    /// First binding of samplers (`s` registers).
    #[cfg_attr(not(feature = "glslang"), allow(dead_code))] // glslang maps them, nothing else
    pub const SAMPLER: u32 = 16;
    /// First binding of textures (`t` registers).
    pub const TEXTURE: u32 = 32;
    /// First binding of UAVs (`u` registers).
    pub const UAV: u32 = 160;

    /// The first binding of the register class `var` came from, in a module compiled from
    /// HLSL: what comes off its binding to give its register number back (0 for samplers,
    /// which naga's HLSL reaches through a heap, and for what is not a resource).
    pub fn class_base(module: &naga::Module, var: &naga::GlobalVariable) -> u32 {
        use naga::{AddressSpace, ImageClass, StorageAccess, TypeInner};
        let base = match (var.space, &module.types[var.ty].inner) {
            (AddressSpace::Uniform, _) => CBUFFER,
            (AddressSpace::Storage { access }, _) if access.contains(StorageAccess::STORE) => UAV,
            (AddressSpace::Storage { .. }, _) => TEXTURE,
            (
                _,
                TypeInner::Image {
                    class: ImageClass::Storage { .. },
                    ..
                },
            ) => UAV,
            (_, TypeInner::Image { .. }) => TEXTURE,
            _ => 0,
        };
        match var.binding {
            Some(binding) if binding.binding >= base => base,
            _ => 0,
        }
    }
}
