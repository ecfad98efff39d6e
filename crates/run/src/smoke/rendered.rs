//! A drawn program and the assertions on it: no validation messages, finite output, a golden
//! PNG, the compile and draw paths agreeing, the f64 reference, GL from the source. Each
//! `check_*` says what failed; each `assert_*` panics with that, as `assert!` does.

use std::path::Path;

use super::devices::{gpu, wgpu_gpu};
use super::golden;
use super::{Origin, Program};
use crate::compare::max_lsb;
use crate::image::Image;
use crate::scene;
use crate::vulkan::{self, Frame};
use crate::wgpu as wgpu_runner;
use crate::{accuracy, CompiledProgram};
use halfway::Via;

/// The least PSNR against the analytic ray cast that [`Rendered::check_matches_reference`]
/// accepts: "the scene's picture", whatever mesh and shading rate draw it.
const ANALYTIC_PSNR_DB: f64 = 25.0;

/// A drawn program, to assert on.
#[derive(Debug)]
pub struct Rendered {
    pub(super) program: Program,
    pub(super) compiled: CompiledProgram,
    pub(super) frame: Frame,
    pub(super) notes: Vec<halfway::Diagnostic>,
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

    /// What the feed guessed (an attribute's stream, a uniform's role from its name) or left
    /// at GL's initial 0, and the feed file's warnings, located in the shaders or the file.
    pub fn notes(&self) -> &[halfway::Diagnostic] {
        &self.notes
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

    /// Panics unless the other compile and draw paths agree within 1 LSB on every channel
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
    /// ([`diff_path`](super::diff_path)). With `HALFWAY_BLESS=1` the image is written as the
    /// new golden and the check fails, saying so: blessing is a step of its own.
    pub fn check_matches_png(&self, golden: impl AsRef<Path>, lsb: u32) -> Result<(), String> {
        golden::check(&self.frame.unorm, golden.as_ref(), lsb)
    }

    /// Whether the other compile and draw paths give the same picture within 1 LSB on every
    /// channel, alpha included: wgpu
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
    /// received), with no validation message, no NaN or Inf in the RGBA32F target, a finite
    /// reference everywhere, at least one pixel compared (a scene that shows nothing proves
    /// nothing), no pixel the two rasterizations disagree on, and the scene's picture against
    /// the analytic ray cast (at least 25 dB: what a vertex stage or a varying gone wrong
    /// fails).
    pub fn check_matches_reference(&self, lsb: u32) -> Result<(), String> {
        let Origin::Canonical(model) = self.program.origin else {
            return Err("the f64 reference needs a canonical program (Program::canonical): a user's shaders have no f64 model; check the paths or a golden PNG instead".into());
        };
        if !self.program.scene.uniforms.is_empty() || self.program.fed {
            return Err("the f64 reference shades the scene's own values: a feed file's or a host block's values are outside its model".into());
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
        judge_reference(&measured.accuracy, lsb)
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
            feed: self.program.scene.feed.clone(),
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

/// What [`Rendered::check_matches_reference`] requires of a measurement. NaN and Inf are
/// counted on the RGBA32F target, since the 8-bit one cannot hold them.
fn judge_reference(a: &accuracy::Accuracy, lsb: u32) -> Result<(), String> {
    if !a.messages.is_empty() {
        return Err(format!("validation messages: {:?}", a.messages));
    }
    let m = &a.identical;
    if m.pixels_compared == 0 {
        return Err(
            "no pixel was compared with the f64 reference: the scene shows nothing of the program"
                .into(),
        );
    }
    if m.reference_nonfinite > 0 {
        return Err(format!(
            "the f64 reference is not finite at {} pixels: the scene is outside the model's domain",
            m.reference_nonfinite
        ));
    }
    let float = &a.identical_f32;
    if float.non_finite() != Some(0) {
        return Err(format!(
            "non-finite output in the RGBA32F target: NaN/Inf {}",
            float.nan_inf()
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
    if a.coverage_mismatch > 0 {
        return Err(format!(
            "{} pixels where the program's and the capture's rasterizations disagree",
            a.coverage_mismatch
        ));
    }
    // Identical inputs read the program's own varyings, so a vertex stage or a varying gone
    // wrong passes them: the whole picture against the analytic ray cast catches it. Any
    // correct program on any mesh the scene can ask for is the same picture (the canonical
    // scene: 55 dB per fragment, 44 dB on the coarse mesh, 29-34 dB Gouraud); a normal off by
    // 0.3 is 19 dB.
    let analytic = &a.analytic;
    if analytic.pixels_compared == 0 || analytic.psnr_db < ANALYTIC_PSNR_DB {
        return Err(format!(
            "not the scene's picture: {:.1} dB from the analytic ray cast over {} pixels (at least {ANALYTIC_PSNR_DB} dB)",
            analytic.psnr_db, analytic.pixels_compared
        ));
    }
    Ok(())
}
