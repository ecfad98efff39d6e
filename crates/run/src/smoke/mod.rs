//! Vulkan smoke tests in a few lines: a vertex/fragment pair through the
//! translator, drawn on lavapipe with the validation layer on, and assertions on the result.
//!
//! ```no_run
//! use halfway_run::smoke::Program;
//! use halfway_run::scene::Scene;
//!
//! # fn main() -> Result<(), halfway_run::Error> {
//! let scene = Scene { width: 64, height: 64, ..Scene::default() };
//! Program::from_files("shaders/blinn_phong.vert", "shaders/blinn_phong.frag")?
//!     .scene(scene)
//!     .render()?
//!     .assert_no_validation_messages()
//!     .assert_finite()
//!     .assert_paths_agree()
//!     .assert_matches_png("tests/golden/blinn_phong.png", 1);
//! # Ok(())
//! # }
//! ```
//!
//! It sits on top of `translate` and `run`: the program is parsed with [`halfway::parse_pair`]
//! (so a legacy pair is lowered together) and drawn by the ash runner ([`crate::vulkan`]);
//! uniforms and vertex streams come from the interface map and the scene, as in the runners.
//! A user's uniforms take their values from a uniforms file ([`Program::uniforms`], the TOML
//! that `crosscheck --uniforms` reads): a name the program lacks or a value of the wrong shape
//! is an error located in that file, and a uniform with no value anywhere is one located
//! where the shader declares it. The assertions panic with the reason, as `assert!` does, and
//! return `&Self` so that they chain.

mod devices;
mod golden;
mod rendered;

use std::path::{Path, PathBuf};

use crate::locate::first_word;
use crate::scene::{self, Scene};
use crate::uniforms::{self, ClipDepth, Value};
use crate::values::UniformsFile;
use crate::vulkan;
use crate::{CompiledProgram, Error};
use halfway::Source;
use halfway::{FrontOptions, Via};

pub use golden::{max_lsb, BLESS_VAR};
pub use rendered::Rendered;

use devices::gpu;

/// Where a program's sources come from: the user's files, or a canonical program (which has
/// an f64 model to compare with).
#[derive(Clone, Debug)]
enum Origin {
    Files { vert: Source, frag: Source },
    Canonical(scene::Program),
}

/// A vertex/fragment pair to draw.
#[derive(Clone, Debug)]
pub struct Program {
    origin: Origin,
    scene: Scene,
    uniforms: Option<UniformsFile>,
    /// Whole uniform blocks the host laid out itself: (set, binding, bytes).
    blocks: Vec<(u32, u32, Vec<u8>)>,
}

impl Program {
    /// A pair of files (any input language halfway reads; a legacy pair is lowered together).
    /// The files are read now; an unreadable one is a located error.
    pub fn from_files(vert: impl AsRef<Path>, frag: impl AsRef<Path>) -> Result<Program, Error> {
        let read = |path: &Path| {
            let name = path.to_string_lossy().into_owned();
            std::fs::read(path)
                .map(|bytes| Source::new(name.clone(), bytes))
                .map_err(|e| halfway::Diagnostic::error(name, format!("cannot read the file: {e}")))
        };
        Ok(Program {
            origin: Origin::Files {
                vert: read(vert.as_ref())?,
                frag: read(frag.as_ref())?,
            },
            scene: Scene::default(),
            uniforms: None,
            blocks: Vec::new(),
        })
    }

    /// A canonical program, which [`Rendered::assert_matches_reference`] can hold to the f64
    /// model.
    pub fn canonical(program: scene::Program) -> Program {
        Program {
            origin: Origin::Canonical(program),
            scene: Scene {
                program,
                ..Scene::default()
            },
            uniforms: None,
            blocks: Vec::new(),
        }
    }

    /// The scene to draw (size, camera, light, material, geometry); default the canonical one.
    /// For a canonical program, the scene's `program` is set to it.
    pub fn scene(mut self, scene: Scene) -> Program {
        self.scene = match self.origin {
            Origin::Canonical(program) => Scene { program, ..scene },
            Origin::Files { .. } => scene,
        };
        self
    }

    /// Uniform values by name from a TOML uniforms file (format: [`crate::values`]);
    /// they win over the scene's. The file is read now (an unreadable or malformed one is a
    /// located error); its names and value shapes are checked against the program's
    /// interface map when it is drawn.
    pub fn uniforms(mut self, file: impl AsRef<Path>) -> Result<Program, Error> {
        let path = file.as_ref();
        let name = path.to_string_lossy().into_owned();
        let text = std::fs::read_to_string(path).map_err(|e| {
            halfway::Diagnostic::error(&name, format!("cannot read the uniforms file: {e}"))
        })?;
        self.uniforms = Some(UniformsFile::from_toml(&name, &text)?);
        Ok(self)
    }

    /// The uniform block at `set`, `binding` as the host lays it out: its bytes, e.g.
    /// `bytemuck::bytes_of(&uniforms)` of the `#[repr(C)]` struct `halfway::build` generates.
    /// Each member is read from the bytes at the interface map's offset and drawn like a
    /// value by name (on every runner, over the scene's and a uniforms file's values), so a
    /// struct that puts a value where the map does not shows in the picture. The block's
    /// size and place are checked when the program is drawn.
    pub fn uniform_block(mut self, set: u32, binding: u32, bytes: impl Into<Vec<u8>>) -> Program {
        self.blocks.push((set, binding, bytes.into()));
        self
    }

    /// Checks the uniforms file against the compiled program's uniform blocks and puts its
    /// values in the scene the runners read; for a user's pair, a uniform that neither the
    /// file, the scene nor an initializer gives a value is an error at its declaration.
    fn feed_uniforms(&mut self, compiled: &CompiledProgram) -> Result<(), Error> {
        let blocks = uniforms::program_blocks(&compiled.interfaces())?;
        if let Some(file) = &self.uniforms {
            file.check(&blocks)?;
            self.scene.uniforms = file
                .values
                .iter()
                .filter_map(|(name, value)| match value {
                    Value::Floats(f) => Some((name.clone(), f.clone())),
                    _ => None,
                })
                .collect();
        }
        for (set, binding, bytes) in &self.blocks {
            let block = blocks
                .iter()
                .find(|b| (b.set, b.binding) == (*set, *binding))
                .ok_or_else(|| {
                    let known: Vec<String> = blocks
                        .iter()
                        .map(|b| format!("`{}` (set {}, binding {})", b.name, b.set, b.binding))
                        .collect();
                    Error::Interface(format!(
                        "the program has no uniform block at set {set}, binding {binding}; its blocks: {}",
                        known.join(", ")
                    ))
                })?;
            if bytes.len() != block.size as usize {
                return Err(Error::Interface(format!(
                    "uniform block `{}` is {} bytes in the interface map; {} bytes were given",
                    block.name,
                    block.size,
                    bytes.len()
                )));
            }
            for member in &block.members {
                let value = uniforms::read_member(bytes, member)?;
                self.scene.uniforms.insert(member.name.clone(), value);
            }
        }
        let Origin::Files { vert, frag } = &self.origin else {
            return Ok(());
        };
        let missing = uniforms::unset(&blocks, &|name| {
            uniforms::value(&self.scene, name, compiled.clip)
        });
        if missing.is_empty() {
            return Ok(());
        }
        Err(Error::Shader(halfway::Diagnostics(
            missing
                .iter()
                .map(|m| {
                    declared(
                        [vert, frag],
                        &m.name,
                        format!(
                            "uniform `{}` ({}) has no value: give it in a uniforms file (`--uniforms FILE`); the scene knows only the canonical programs' uniforms",
                            m.name, m.ty
                        ),
                    )
                })
                .collect(),
        )))
    }

    /// Translates the pair through `via`.
    fn compile(&self, via: Via) -> Result<CompiledProgram, Error> {
        match &self.origin {
            Origin::Canonical(program) => CompiledProgram::canonical(*program, via),
            Origin::Files { vert, frag } => {
                let (v, f) = halfway::parse_pair(vert, frag, &FrontOptions::new().via(via))?;
                CompiledProgram::new(&vert.name, v, f, ClipDepth::MinusOneToOne)
            }
        }
    }

    /// Draws the scene on lavapipe (ash, the translator's SPIR-V, naga's GLSL front end) with
    /// the validation layer on.
    pub fn render(mut self) -> Result<Rendered, Error> {
        let compiled = self.compile(Via::Naga)?;
        self.feed_uniforms(&compiled)?;
        let frame = vulkan::render(&mut *gpu()?, &compiled, &self.scene, false)?;
        Ok(Rendered {
            program: self,
            compiled,
            frame,
        })
    }
}

/// An error about uniform `name`, at its declaration in whichever of `sources` declares it
/// (the first word of `light.position` or `lamps[1].color`); unlocated for SPIR-V input.
fn declared(sources: [&Source; 2], name: &str, message: String) -> halfway::Diagnostic {
    let base = name.split(['[', '.']).next().unwrap_or(name);
    sources
        .iter()
        .find_map(|s| {
            let text = s.text().ok()?;
            let mut d = halfway::Diagnostic::error(&s.name, message.clone())
                .with_span(first_word(text, base)?);
            d.line_col = d.line_col(text);
            Some(d)
        })
        .unwrap_or_else(|| halfway::Diagnostic::error(&sources[0].name, message))
}

/// Where [`Rendered::assert_matches_png`] writes the difference heatmap for `golden`.
pub fn diff_path(golden: &Path) -> PathBuf {
    golden::diff_path(golden)
}
