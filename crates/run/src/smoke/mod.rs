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
//! attributes, uniforms and textures come from the one feed ([`crate::feed`]), as in every
//! runner. A user's names take their values, roles and streams from a feed file
//! ([`Program::feed`], the TOML that `crosscheck --feed` reads): a name the program lacks or
//! a value of the wrong shape is an error located in that file; a uniform with no value
//! anywhere keeps GL's initial 0, with a note ([`Rendered::notes`]), or with
//! [`Program::strict`] is an error located where the shader declares it. The assertions
//! panic with the reason, as `assert!` does, and return `&Self` so that they chain.

mod devices;
mod golden;
mod rendered;

use std::path::{Path, PathBuf};

use crate::feed::{FeedFile, Geometry, SceneFeed};
use crate::scene::mesh::scene_mesh;
use crate::scene::{self, Scene};
use crate::uniforms::{self, ClipDepth};
use crate::vulkan;
use crate::{CompiledProgram, Error};
use halfway::Source;
use halfway::{FrontOptions, Via};

pub use golden::BLESS_VAR;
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
    /// Whether the user gave a feed file (its contents are `scene.feed`).
    fed: bool,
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
            fed: false,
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
            fed: false,
            blocks: Vec::new(),
        }
    }

    /// The scene to draw (size, camera, light, material, geometry); default the canonical one.
    /// For a canonical program, the scene's `program` is set to it.
    pub fn scene(mut self, scene: Scene) -> Program {
        let feed = std::mem::take(&mut self.scene.feed);
        self.scene = match self.origin {
            Origin::Canonical(program) => Scene {
                program,
                feed,
                ..scene
            },
            Origin::Files { .. } => Scene { feed, ..scene },
        };
        self
    }

    /// Uniform values and roles, attribute streams, from a TOML feed file (format:
    /// [`crate::feed`]); its values win over the scene's. The file is read now (an
    /// unreadable or malformed one is a located error); its names, value shapes and roles
    /// are checked against the program's interface map when it is drawn.
    pub fn feed(mut self, file: impl AsRef<Path>) -> Result<Program, Error> {
        let path = file.as_ref();
        let name = path.to_string_lossy().into_owned();
        let text = std::fs::read_to_string(path).map_err(|e| {
            halfway::Diagnostic::error(&name, format!("cannot read the feed file: {e}"))
        })?;
        let strict = self.scene.feed.strict;
        self.scene.feed = FeedFile {
            strict,
            ..FeedFile::from_toml(&name, &text)?
        };
        self.fed = true;
        Ok(self)
    }

    /// Every uniform must get a value from the feed file, the scene or a role: one left at
    /// GL's initial 0 is an error at its declaration, not a note (`--strict`).
    pub fn strict(mut self, strict: bool) -> Program {
        self.scene.feed.strict = strict;
        self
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

    /// Checks the feed file against the compiled program's interface and puts a host's
    /// uniform block bytes in the scene the runners read; returns the feed's notes (what it
    /// guessed or left at 0, the file's warnings), located in the shaders or the file. A
    /// draw's errors (an attribute no stream feeds, with `strict` a uniform with no value)
    /// come here, before any runner, located where the shader declares the name.
    fn feed_program(
        &mut self,
        compiled: &CompiledProgram,
    ) -> Result<Vec<halfway::Diagnostic>, Error> {
        let blocks = uniforms::program_blocks(&compiled.interfaces())?;
        let attributes = &compiled.vertex.interface().attributes;
        let mut notes = self.scene.feed.check(&blocks, attributes)?;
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
        let geometry = Geometry::new(scene_mesh(&self.scene));
        let mut feed = SceneFeed::new(&self.scene, compiled.clip).with_geometry(&geometry);
        if let Origin::Files { vert, frag } = &self.origin {
            feed = feed.with_sources(&[vert, frag]);
        }
        feed.vertex_streams(attributes)?;
        feed.uniform_buffers(&blocks)?;
        notes.extend(feed.notes());
        Ok(notes)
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
        let notes = self.feed_program(&compiled)?;
        let frame = vulkan::render(&mut *gpu()?, &compiled, &self.scene, false)?;
        Ok(Rendered {
            program: self,
            compiled,
            frame,
            notes,
        })
    }
}

/// Where [`Rendered::assert_matches_png`] writes the difference heatmap for `golden`.
pub fn diff_path(golden: &Path) -> PathBuf {
    golden::diff_path(golden)
}
