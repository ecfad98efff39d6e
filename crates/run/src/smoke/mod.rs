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

mod golden;

use std::path::{Path, PathBuf};
use std::sync::{MutexGuard, OnceLock};

use crate::compare::{self, Stored};
use crate::image::Image;
use crate::locate::first_word;
use crate::scene::{self, Scene};
use crate::uniforms::{self, ClipDepth, Value};
use crate::values::UniformsFile;
use crate::vulkan::{self, Frame, Gpu};
use crate::wgpu::{self as wgpu_runner, WgpuGpu};
use crate::{accuracy, CompiledProgram, Error};
use halfway::source::Source;
use halfway::translate::{self, FrontOptions, Via};

pub use golden::BLESS_VAR;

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
                let (v, f) = translate::parse_pair(vert, frag, &FrontOptions::new().via(via))?;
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

/// The process's shared lavapipe device, validation on.
fn gpu() -> Result<MutexGuard<'static, Gpu>, Error> {
    Gpu::shared()
}

fn wgpu_gpu() -> Result<&'static WgpuGpu, Error> {
    static GPU: OnceLock<WgpuGpu> = OnceLock::new();
    if GPU.get().is_none() {
        let _ = GPU.set(WgpuGpu::new(None)?);
    }
    GPU.get()
        .ok_or_else(|| Error::Wgpu("no wgpu adapter".into()))
}

/// A drawn program, to assert on.
#[derive(Debug)]
pub struct Rendered {
    program: Program,
    compiled: CompiledProgram,
    frame: Frame,
}

impl Rendered {
    /// The RGBA8 UNORM image (what a PNG shows).
    pub fn image(&self) -> &Image<u8> {
        &self.frame.unorm
    }

    /// The RGBA32F image: the fragment shader's output, unclamped.
    pub fn float_image(&self) -> &Image<f32> {
        &self.frame.float
    }

    /// The validation layer's messages during the render.
    pub fn validation_messages(&self) -> &[String] {
        &self.frame.messages
    }

    /// Panics if the validation layer said anything ([`Rendered::check_no_validation_messages`]).
    pub fn assert_no_validation_messages(&self) -> &Self {
        self.or_panic(self.check_no_validation_messages())
    }

    /// Panics if the float target holds a NaN or an infinity ([`Rendered::check_finite`]).
    pub fn assert_finite(&self) -> &Self {
        self.or_panic(self.check_finite())
    }

    /// Panics unless the image matches the golden PNG within `lsb` codes
    /// ([`Rendered::check_matches_png`]).
    pub fn assert_matches_png(&self, golden: impl AsRef<Path>, lsb: u32) -> &Self {
        self.or_panic(self.check_matches_png(golden, lsb))
    }

    /// Panics unless the other compile and draw paths agree within 1 LSB
    /// ([`Rendered::check_paths_agree`]).
    pub fn assert_paths_agree(&self) -> &Self {
        self.or_panic(self.check_paths_agree())
    }

    /// Panics unless a canonical program is within `lsb` codes of the f64 reference
    /// ([`Rendered::check_matches_reference`]).
    pub fn assert_matches_reference(&self, lsb: u32) -> &Self {
        self.or_panic(self.check_matches_reference(lsb))
    }

    /// Panics unless Mesa's GL draws the original sources within `lsb` codes of lavapipe's
    /// drawings of halfway's translation ([`Rendered::check_matches_gl`]).
    pub fn assert_matches_gl(&self, lsb: u32) -> &Self {
        self.or_panic(self.check_matches_gl(lsb))
    }

    fn or_panic(&self, result: Result<(), String>) -> &Self {
        if let Err(why) = result {
            panic!("{}: {why}", self.name());
        }
        self
    }

    /// Whether the validation layer was silent; the error lists what it said.
    pub fn check_no_validation_messages(&self) -> Result<(), String> {
        if self.frame.messages.is_empty() {
            return Ok(());
        }
        Err(format!(
            "the validation layer reported {} message(s):\n{}",
            self.frame.messages.len(),
            self.frame.messages.join("\n")
        ))
    }

    /// Whether the float target is free of NaN and infinity; the error names the first pixel.
    pub fn check_finite(&self) -> Result<(), String> {
        let float = &self.frame.float;
        match float
            .pixels
            .iter()
            .position(|p| p.iter().any(|v| !v.is_finite()))
        {
            None => Ok(()),
            Some(i) => {
                let w = float.width as usize;
                Err(format!(
                    "non-finite output {:?} at pixel ({}, {})",
                    float.pixels[i],
                    i % w,
                    i / w
                ))
            }
        }
    }

    /// Whether the image is within `lsb` codes of the golden PNG at `golden`, on every
    /// channel of every pixel; on failure a heatmap of the difference is written next to it
    /// ([`diff_path`]). With `HALFWAY_BLESS=1` the image is written as the new golden.
    pub fn check_matches_png(&self, golden: impl AsRef<Path>, lsb: u32) -> Result<(), String> {
        golden::check(&self.frame.unorm, golden.as_ref(), lsb)
    }

    /// Whether the other compile and draw paths give the same picture within 1 LSB: wgpu
    /// drawing the translator's WGSL against ash drawing its SPIR-V, and (feature `glslang`,
    /// GLSL inputs) glslang's GLSL front end against naga's.
    pub fn check_paths_agree(&self) -> Result<(), String> {
        let (wgpu_image, _) = wgpu_gpu()
            .and_then(|gpu| wgpu_runner::render(gpu, &self.compiled, &self.program.scene))
            .map_err(|e| format!("the wgpu render failed: {e}"))?;
        let d = max_lsb(&self.frame.unorm, &wgpu_image);
        if d > 1 {
            return Err(format!("wgpu and ash images differ by {d} LSB"));
        }
        if cfg!(feature = "glslang") && self.reads_glsl() {
            let glslang = self
                .program
                .compile(Via::Glslang)
                .and_then(|c| vulkan::render(&mut *gpu()?, &c, &self.program.scene, false))
                .map_err(|e| format!("the glslang path failed: {e}"))?;
            if !glslang.messages.is_empty() {
                return Err(format!(
                    "validation messages on the glslang path: {:?}",
                    glslang.messages
                ));
            }
            let d = max_lsb(&self.frame.unorm, &glslang.unorm);
            if d > 1 {
                return Err(format!("naga and glslang images differ by {d} LSB"));
            }
        }
        Ok(())
    }

    /// For a canonical program: whether the render is within `lsb` codes of the f64
    /// reference on identical inputs (the interpolated values the GPU's fragment stage
    /// received), with no validation message and nothing non-finite.
    pub fn check_matches_reference(&self, lsb: u32) -> Result<(), String> {
        let Origin::Canonical(model) = self.program.origin else {
            return Err("the f64 reference needs a canonical program (Program::canonical): a user's shaders have no f64 model; check the paths or a golden PNG instead".into());
        };
        if !self.program.scene.uniforms.is_empty() {
            return Err("the f64 reference shades the scene's own values: a uniforms file's values are outside its model".into());
        }
        let via = if model == scene::Program::Hlsl {
            Via::Glslang
        } else {
            Via::Naga
        };
        let measured = gpu()
            .and_then(|mut gpu| {
                accuracy::measure(&mut gpu, &self.compiled, model, via, &self.program.scene)
            })
            .map_err(|e| e.to_string())?;
        let a = &measured.accuracy;
        if !a.messages.is_empty() {
            return Err(format!("validation messages: {:?}", a.messages));
        }
        let m = &a.identical;
        if (m.nan_count, m.inf_count) != (0, 0) {
            return Err(format!(
                "non-finite output: {} NaN, {} Inf",
                m.nan_count, m.inf_count
            ));
        }
        if m.max_lsb > lsb {
            return Err(format!(
                "{} LSB from the f64 reference (allowed {lsb}); {:.4}% of {} pixels within 1 LSB",
                m.max_lsb,
                m.share_within_1_lsb * 100.0,
                m.pixels_compared
            ));
        }
        Ok(())
    }

    /// For a user's legacy GLSL pair, the check of shaders that have no f64 model: GL
    /// (Mesa's GL ES on llvmpipe) compiles the original sources and draws the scene, lavapipe
    /// draws halfway's translation through each front end, and the images must agree within
    /// `lsb` codes ([`crate::crosscheck`], what `halfway crosscheck` runs), with the same
    /// scene and uniforms file.
    pub fn check_matches_gl(&self, lsb: u32) -> Result<(), String> {
        let Origin::Files { vert, frag } = &self.program.origin else {
            return Err("the GL check draws a user's own legacy files (Program::from_files); a canonical program has the f64 reference (check_matches_reference)".into());
        };
        let request = crate::crosscheck::Request {
            vertex: Some(vert.clone()),
            fragment: frag.clone(),
            scene: self.program.scene.clone(),
            uniforms: self.program.uniforms.clone().unwrap_or_default(),
            points: false,
            tolerance_lsb: lsb,
            device: None,
            validation: true,
        };
        let report = gpu()
            .and_then(|mut gpu| crate::crosscheck::crosscheck_on(&mut gpu, &request))
            .map_err(|e| e.to_string())?;
        if report.passed {
            Ok(())
        } else {
            Err(report.summary())
        }
    }

    /// The program's name in messages: its files, or the canonical program's name.
    pub fn name(&self) -> String {
        match &self.program.origin {
            Origin::Files { vert, frag } => format!("{} + {}", vert.name, frag.name),
            Origin::Canonical(p) => crate::program::program_name(*p).to_owned(),
        }
    }

    /// Whether naga's GLSL front end read the program (the path glslang can stand in for).
    fn reads_glsl(&self) -> bool {
        match &self.program.origin {
            Origin::Canonical(p) => *p != scene::Program::Hlsl,
            Origin::Files { vert, frag } => [vert, frag].iter().all(|s| {
                matches!(
                    s.language(),
                    Ok(halfway::Language::LegacyGlsl | halfway::Language::Glsl)
                )
            }),
        }
    }
}

/// The largest difference, in 8-bit codes, between two images of one size on any channel.
///
/// # Panics
/// If the sizes differ.
pub fn max_lsb(a: &Image<u8>, b: &Image<u8>) -> u32 {
    let as_reference = Image {
        width: b.width,
        height: b.height,
        pixels: b
            .pixels
            .iter()
            .map(|p| p.map(|c| c as f64 / 255.0))
            .collect(),
    };
    compare::compare(Stored::Unorm8(a), &as_reference, None).max_lsb
}

/// Where [`Rendered::assert_matches_png`] writes the difference heatmap for `golden`.
pub fn diff_path(golden: &Path) -> PathBuf {
    golden::diff_path(golden)
}
