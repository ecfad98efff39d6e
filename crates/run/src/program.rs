//! A program (vertex + fragment stage) through halfway's translator, ready for a runner:
//! the parsed modules with their interface maps, and SPIR-V for Vulkan.

use crate::scene::Program;
use halfway::Stage;
use halfway::{FrontOptions, Output, Parsed, Target, Via};

use super::uniforms::ClipDepth;
use super::Error;

/// One translated stage.
#[derive(Debug)]
pub struct CompiledStage {
    /// The validated module and its interface map.
    pub parsed: Parsed,
    /// The SPIR-V the Vulkan runner draws.
    pub spirv: Vec<u32>,
    /// The entry point's name in the SPIR-V (and the WGSL).
    pub entry: String,
}

impl CompiledStage {
    /// Writes SPIR-V for `parsed`'s entry point of `stage`.
    pub fn new(parsed: Parsed, stage: Stage) -> Result<CompiledStage, Error> {
        let entry = match parsed.entry() {
            Some(e) => e.to_owned(),
            None => parsed.entry_point(Some(stage))?.name.clone(),
        };
        let spirv = match halfway::write(&parsed, Target::SpirV)? {
            Output::SpirV(words) => words,
            Output::Text(_) => {
                return Err(Error::Interface("the SPIR-V back end wrote text".into()))
            }
        };
        Ok(CompiledStage {
            parsed,
            spirv,
            entry,
        })
    }

    /// The translator's WGSL for this stage (what the wgpu runner draws with).
    pub fn wgsl(&self) -> Result<String, Error> {
        match halfway::write(&self.parsed, Target::Wgsl)? {
            Output::Text(text) => Ok(text),
            Output::SpirV(_) => Err(Error::Interface("the WGSL back end wrote SPIR-V".into())),
        }
    }

    /// This stage's interface map: the locations and the uniform layout the host feeds.
    pub fn interface(&self) -> &halfway::InterfaceMap {
        self.parsed.interface()
    }
}

/// A vertex/fragment pair as the runners draw it.
#[derive(Debug)]
pub struct CompiledProgram {
    /// `blinn_phong`, `blinn_phong_gouraud`, `hlsl`, or the caller's name.
    pub name: String,
    /// The vertex stage.
    pub vertex: CompiledStage,
    /// The fragment stage.
    pub fragment: CompiledStage,
    /// What the vertex shader expects of the `projection` uniform.
    pub clip: ClipDepth,
}

/// The command-line name of a canonical program.
pub fn program_name(program: Program) -> &'static str {
    match program {
        Program::BlinnPhong => "blinn_phong",
        Program::BlinnPhongGouraud => "blinn_phong_gouraud",
        Program::Hlsl => "hlsl",
    }
}

/// The canonical program with this command-line name.
pub fn program_by_name(name: &str) -> Option<Program> {
    [
        Program::BlinnPhong,
        Program::BlinnPhongGouraud,
        Program::Hlsl,
    ]
    .into_iter()
    .find(|p| program_name(*p) == name)
}

fn canonical(name: &str) -> Result<halfway::Source, Error> {
    halfway::shaders::find(name)
        .map(|c| c.source())
        .ok_or_else(|| Error::Interface(format!("canonical shader {name} is not embedded")))
}

impl CompiledProgram {
    /// A canonical program through `via`. HLSL always goes through glslang (naga reads no
    /// HLSL), so `via` does not apply to it.
    pub fn canonical(program: Program, via: Via) -> Result<CompiledProgram, Error> {
        CompiledProgram::canonical_with(program, via, &[])
    }

    /// A canonical program with a variant's `defines` (`halfway::variant`), which choose the
    /// forms written into the canonical shaders (other defines go to the preprocessor).
    pub fn canonical_with(
        program: Program,
        via: Via,
        defines: &[(String, String)],
    ) -> Result<CompiledProgram, Error> {
        let (vert, frag, clip) = canonical_pair(program, via, defines)?;
        CompiledProgram::new(program_name(program), vert, frag, clip)
    }

    /// Any parsed pair.
    pub fn new(
        name: &str,
        vertex: Parsed,
        fragment: Parsed,
        clip: ClipDepth,
    ) -> Result<CompiledProgram, Error> {
        Ok(CompiledProgram {
            name: name.to_owned(),
            vertex: CompiledStage::new(vertex, Stage::Vertex)?,
            fragment: CompiledStage::new(fragment, Stage::Fragment)?,
            clip,
        })
    }

    /// Both stages' interface maps, vertex first.
    pub fn interfaces(&self) -> [&halfway::InterfaceMap; 2] {
        [self.vertex.interface(), self.fragment.interface()]
    }
}

/// A canonical program's two stages, parsed and validated, with the clip-space depth range
/// its vertex shader expects: what [`CompiledProgram::canonical`] compiles, and what a pass
/// on the module (specialisation) starts from.
pub fn canonical_pair(
    program: Program,
    via: Via,
    defines: &[(String, String)],
) -> Result<(Parsed, Parsed, ClipDepth), Error> {
    match program {
        Program::BlinnPhong | Program::BlinnPhongGouraud => {
            let (_, v, f) = halfway::shaders::PROGRAMS
                .iter()
                .find(|(n, _, _)| *n == program_name(program))
                .ok_or_else(|| {
                    Error::Interface(format!("no canonical program {}", program_name(program)))
                })?;
            // The variant's forms written into the text; the other defines go on.
            let (vert, frag, defines) =
                halfway::shaders::pair_with_defines(&canonical(v)?, &canonical(f)?, defines)?;
            let options = FrontOptions::new().via(via).defines(&defines);
            let (vert, frag) = halfway::parse_pair(&vert, &frag, &options)?;
            Ok((vert, frag, ClipDepth::MinusOneToOne))
        }
        Program::Hlsl => {
            let source = canonical("blinn_phong.hlsl")?;
            let stage = |stage: Stage, entry: &str| {
                halfway::parse(
                    &source,
                    &FrontOptions::new()
                        .stage(stage)
                        .entry(entry)
                        .via(Via::Glslang)
                        .defines(defines),
                )
            };
            let vert = stage(Stage::Vertex, "VSMain")?;
            let frag = stage(Stage::Fragment, "PSMain")?;
            // D3D's clip space: the host hands it a projection with z in [0, w].
            Ok((vert, frag, ClipDepth::ZeroToOne))
        }
    }
}
