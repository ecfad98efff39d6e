//! Back ends: a validated naga module out to each target language. One module per language;
//! each takes the module, its `ModuleInfo` and the entry point to write, never source text.
//! They are private: [`write`] (in `write.rs`) is the only way to them, and it runs the
//! support check (`support.rs`) first.

mod essl100;
#[cfg(feature = "glsl")]
mod glsl;
#[cfg(feature = "hlsl")]
mod hlsl;
#[cfg(any(feature = "msl", feature = "hlsl"))]
mod inverse;
#[cfg(feature = "msl")]
mod msl;
// Without the MSL writer, the interface map still lists Metal slots: they are halfway's rule,
// not naga's.
#[cfg(not(feature = "msl"))]
mod msl {
    pub mod slots;
}
mod names;
mod overrides;
mod spec_constants;
mod spv;
mod support;
#[cfg(feature = "wgsl")]
mod wgsl;
mod write;

pub(crate) use msl::slots::slots as msl_slots;
pub use write::{write, write_with};

/// A target language and its version.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    /// SPIR-V words (the Vulkan runners' input, checked by `spirv-val` in the tests).
    SpirV,
    /// WGSL text, read back by naga before it leaves `write`.
    Wgsl,
    /// Metal Shading Language of the given version (Metal slots from the interface map).
    Msl(MslVersion),
    /// GLSL of the given dialect (desktop or ES).
    Glsl(GlslVersion),
    /// HLSL of the given shader model (registers from the bindings).
    Hlsl(ShaderModel),
    /// GLSL ES 1.00 (WebGL1): halfway's own writer, since naga's starts at ES 3.00; loose
    /// uniforms named as the interface map names them, refusals located in the source.
    Essl100(EsslPrecision),
}

impl Target {
    /// Targets with their default versions, in the order `halfway emit` writes them.
    pub const ALL: [Target; 6] = [
        Target::SpirV,
        Target::Wgsl,
        Target::Msl(MslVersion::DEFAULT),
        Target::Glsl(GlslVersion::DEFAULT),
        Target::Hlsl(ShaderModel::DEFAULT),
        Target::Essl100(EsslPrecision::DEFAULT),
    ];

    /// The file extension outputs of this target get.
    pub fn extension(self) -> &'static str {
        match self {
            Target::SpirV => "spv",
            Target::Wgsl => "wgsl",
            Target::Msl(_) => "metal",
            Target::Glsl(_) => "glsl",
            Target::Hlsl(_) => "hlsl",
            Target::Essl100(_) => "essl100",
        }
    }

    /// The short name used by `--to`.
    pub fn name(self) -> &'static str {
        match self {
            Target::SpirV => "spv",
            Target::Wgsl => "wgsl",
            Target::Msl(_) => "msl",
            Target::Glsl(_) => "glsl",
            Target::Hlsl(_) => "hlsl",
            Target::Essl100(_) => "essl100",
        }
    }

    /// The target an output file's name names, with default versions: its extension, or for
    /// GLSL ES 1.00 the `.essl100` before a stage's (`x.essl100.frag`), as the stage must
    /// stay the last extension for tools that read it.
    pub fn from_file_name(name: &str) -> Option<Target> {
        let path = std::path::Path::new(name);
        let ext = path.extension()?.to_str()?;
        let inner = path
            .file_stem()
            .map(std::path::Path::new)
            .and_then(|stem| stem.extension())
            .and_then(|e| e.to_str());
        match (inner, ext) {
            (Some("essl100"), "vert" | "frag" | "glsl") => {
                Some(Target::Essl100(EsslPrecision::DEFAULT))
            }
            _ => Target::from_extension(ext),
        }
    }

    /// The target an output file's extension names, with default versions.
    pub fn from_extension(ext: &str) -> Option<Target> {
        Some(match ext {
            "essl100" => Target::Essl100(EsslPrecision::DEFAULT),
            "spv" => Target::SpirV,
            "wgsl" => Target::Wgsl,
            "metal" | "msl" => Target::Msl(MslVersion::DEFAULT),
            "glsl" | "vert" | "frag" | "comp" => Target::Glsl(GlslVersion::DEFAULT),
            "hlsl" => Target::Hlsl(ShaderModel::DEFAULT),
            _ => return None,
        })
    }
}

/// A SPIR-V version, MAJOR.MINOR (1.0 to 1.6, what naga writes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SpirvVersion(pub u8, pub u8);

impl SpirvVersion {
    /// SPIR-V 1.3: subgroup operations became core (Vulkan 1.1).
    pub const SUBGROUPS: SpirvVersion = SpirvVersion(1, 3);

    /// Reads `1.3` as the CLI spells it; `None` for a version naga cannot write.
    pub fn parse(text: &str) -> Option<Self> {
        let (major, minor) = text.split_once('.')?;
        let version = SpirvVersion(major.parse().ok()?, minor.parse().ok()?);
        (SpirvVersion(1, 0)..=SpirvVersion(1, 6))
            .contains(&version)
            .then_some(version)
    }
}

/// How [`write_with`] writes, beyond the target.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct WriteOptions {
    /// The SPIR-V version to write; `None`: the lowest that holds the module (1.0 unless its
    /// capabilities need more). A module that needs more than the version asked for is a
    /// located error.
    pub spirv_version: Option<SpirvVersion>,
}

/// Metal Shading Language version. Default 2.1: what every Metal 2 GPU (macOS 10.14,
/// iOS 12 and later) compiles; naga's own default, 1.0, lacks features naga uses when it can.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct MslVersion(pub u8, pub u8);

impl MslVersion {
    /// MSL 2.1: every Metal 2 GPU runs it.
    pub const DEFAULT: MslVersion = MslVersion(2, 1);
}

/// GLSL output dialect: the ones naga writes and glslang accepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlslVersion {
    /// GLSL ES 3.00 (WebGL2, OpenGL ES 3.0): the nearest modern relative of WebGL1's ESSL 1.00.
    Es300,
    /// GLSL ES 3.10.
    Es310,
    /// Desktop GLSL 3.30 core.
    Desktop330,
    /// Desktop GLSL 4.50 core.
    Desktop450,
}

impl GlslVersion {
    /// GLSL ES 3.00: WebGL2's dialect, the nearest relative of the WebGL1 sources halfway reads.
    pub const DEFAULT: GlslVersion = GlslVersion::Es300;

    /// Reads a version as the CLI spells it (`300es`, `450`, ...); `None` for one naga cannot write.
    pub fn parse(text: &str) -> Option<Self> {
        Some(match text {
            "300es" | "300-es" | "es300" | "300 es" => GlslVersion::Es300,
            "310es" | "310-es" | "es310" | "310 es" => GlslVersion::Es310,
            "330" => GlslVersion::Desktop330,
            "450" => GlslVersion::Desktop450,
            _ => return None,
        })
    }
}

/// The float precision a GLSL ES 1.00 output declares. halfway's modules compute in f32
/// (naga's IR has no precision qualifier), so the default is `highp` in both stages, which
/// is what the SPIR-V, WGSL and MSL outputs compute; a WebGL1 page that wants the source's
/// `precision mediump float;` back asks for it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum EsslPrecision {
    /// `precision highp float;` in both stages.
    #[default]
    Highp,
    /// The default float precision the source's `precision` statement gave (the interface
    /// map's `default_float_precision`), else highp.
    AsWritten,
}

impl EsslPrecision {
    /// highp: what the other targets compute.
    pub const DEFAULT: EsslPrecision = EsslPrecision::Highp;
}

/// HLSL shader model, MAJOR.MINOR (5.0, 5.1, 6.0 to 6.9: what naga writes). Default 5.1
/// (naga's): D3D11 and D3D12 both compile it. halfway's own pair rather than naga's enum, so
/// that it exists in builds without the HLSL writer (feature `hlsl`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ShaderModel(pub u8, pub u8);

impl ShaderModel {
    /// Shader model 5.1: the oldest model with register spaces, which the set-to-space rule needs.
    pub const DEFAULT: ShaderModel = ShaderModel(5, 1);

    /// Reads a shader model as the CLI spells it (`5.1`, `6.0`, `sm_6_0`, ...); `None` for one
    /// naga cannot write.
    pub fn parse(text: &str) -> Option<Self> {
        let digits = text.trim_start_matches("sm").replace(['.', '_'], "");
        let [major, minor] = *digits.as_bytes() else {
            return None;
        };
        let model = ShaderModel(major.wrapping_sub(b'0'), minor.wrapping_sub(b'0'));
        matches!(model, ShaderModel(5, 0 | 1) | ShaderModel(6, 0..=9)).then_some(model)
    }
}

/// A translated shader.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Output {
    /// SPIR-V words.
    SpirV(Vec<u32>),
    /// The text targets' output (WGSL, MSL, GLSL, HLSL).
    Text(String),
}

impl Output {
    /// The bytes a file of this output holds (SPIR-V little-endian).
    pub fn to_bytes(&self) -> Vec<u8> {
        match self {
            Output::SpirV(words) => crate::spirv_words::words_to_bytes(words),
            Output::Text(text) => text.clone().into_bytes(),
        }
    }

    /// The text of a text target; `None` for SPIR-V, so callers need not match.
    pub fn as_text(&self) -> Option<&str> {
        match self {
            Output::Text(text) => Some(text),
            Output::SpirV(_) => None,
        }
    }
}
