//! One render as `halfway render` asks for it: a backend, a program, a scene; the image, and
//! on request its error against the reference. The CLI only parses arguments and prints.

use crate::scene::SceneVariant;
use serde::Serialize;

use super::accuracy::{self, Accuracy};
use super::gl::canonical::{self as gl_canonical, GlReport};
use super::program::{program_name, CompiledProgram};
use super::vulkan::{self, Gpu, GpuOptions};
use super::wgpu::{self as wgpu_runner, WgpuGpu};
use super::{Error, RenderStats};
use crate::compare::{self, Metrics, Stored};
use crate::image::Image;
use crate::reference::{self, AnalyticRender};
use crate::scene::Scene;
use halfway::variant::{Gamma, Variant};
use halfway::Via;

/// Where the picture is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Backend {
    /// ash on Vulkan, the translator's SPIR-V.
    Vulkan,
    /// wgpu on Vulkan, the translator's WGSL.
    Wgpu,
    /// The reference's analytic render (f64 ray cast), quantized to 8 bits.
    Cpu,
    /// Mesa's GL (ES) through EGL: the original legacy source and every GLSL output as GL
    /// compiles them, next to lavapipe's render of the SPIR-V.
    Gl,
}

/// What to render and what to measure.
#[derive(Clone, Debug)]
pub struct Request {
    /// What to draw: size, camera, light, material, and which canonical program.
    pub scene: Scene,
    /// Where to draw it.
    pub backend: Backend,
    /// The front end that reads the GLSL (HLSL always goes through glslang).
    pub via: Via,
    /// The Vulkan device: an index or a substring of its name; `None` is lavapipe, so that
    /// results do not depend on the machine's GPU.
    pub device: Option<String>,
    /// Measure the error against the reference.
    pub compare: bool,
    /// Turn on the Vulkan validation layer (its messages fail the render).
    pub validation: bool,
    /// The variant of the scene's program (`halfway::variant`).
    pub variant: Variant,
    /// Draw with the pair specialised to the scene ([`super::specialized`]).
    pub specialize: bool,
}

/// What came out.
#[derive(Clone, Debug, Serialize)]
pub struct RenderReport {
    /// The program's command-line name, with the variant where it is not the canonical one.
    pub program: String,
    /// Where it was drawn.
    pub backend: Backend,
    /// What drew it, by the driver's name for it (`llvmpipe ...`, GL's renderer string), or
    /// the f64 reference for the CPU backend.
    pub device: String,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The RGBA8 picture (what `-o` writes); not in the JSON.
    #[serde(skip)]
    pub image: Image<u8>,
    /// Vulkan with `compare`: identical-inputs and analytic comparisons.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub accuracy: Option<Accuracy>,
    /// wgpu with `compare`: against the analytic truth (interior of covered pixels).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub analytic: Option<Metrics>,
    /// Timings of the draw, where the backend measures them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stats: Option<RenderStats>,
    /// With `compare`: the per-pixel error as a colour map (what `--heatmap` writes); not in
    /// the JSON.
    #[serde(skip)]
    pub heatmap: Option<Image<u8>>,
    /// GL: each GL draw against the reference and against lavapipe.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gl: Option<GlReport>,
}

/// The analytic render as an 8-bit image, rounded as a UNORM store rounds.
pub fn quantize(image: &Image<f64>) -> Image<u8> {
    Image {
        width: image.width,
        height: image.height,
        pixels: image
            .pixels
            .iter()
            .map(|p| p.map(compare::unorm8))
            .collect(),
    }
}

fn analytic_mask(truth: &AnalyticRender) -> Vec<bool> {
    AnalyticRender::and(&truth.covered, &truth.interior_mask(1))
}

/// Renders as asked.
pub fn render(request: &Request) -> Result<RenderReport, Error> {
    let variant = &request.variant;
    let scene = &variant.apply(&request.scene)?;
    scene.check("scene")?;
    let srgb = variant.forms.gamma == Gamma::Srgb;
    let canonical = *variant == Variant::canonical();
    if !canonical && request.backend == Backend::Cpu {
        return Err(Error::Request(format!(
            "the cpu backend renders the canonical model only; variant `{variant}` needs --backend vulkan"
        )));
    }
    if variant.precision != halfway::variant::PrecisionAxis::Highp
        && request.backend == Backend::Wgpu
    {
        return Err(Error::Request(format!(
            "variant `{variant}` changes the precision of the SPIR-V (f16 arithmetic or RelaxedPrecision), which the wgpu runner does not draw: it needs --backend vulkan"
        )));
    }
    if srgb && request.backend == Backend::Wgpu {
        return Err(Error::Request(
            "the wgpu runner draws into UNORM only; `srgb` needs --backend vulkan".into(),
        ));
    }
    let name = if canonical {
        program_name(scene.program).to_owned()
    } else {
        format!("{} ({variant})", program_name(scene.program))
    };
    let base = |device: String, image: Image<u8>| RenderReport {
        program: name.clone(),
        backend: request.backend,
        device,
        width: scene.width,
        height: scene.height,
        image,
        accuracy: None,
        analytic: None,
        stats: None,
        heatmap: None,
        gl: None,
    };
    match request.backend {
        Backend::Cpu => {
            let truth = reference::render_analytic(scene);
            Ok(base("cpu (f64 reference)".into(), quantize(&truth.image)))
        }
        Backend::Vulkan => {
            let mut gpu = Gpu::new(&GpuOptions {
                device: request.device.clone(),
                validation: request.validation,
            })?;
            let program = program_for(request, variant, scene)?;
            if request.compare {
                let measured = accuracy::measure_with(
                    &mut gpu,
                    &program,
                    scene.program,
                    &variant.forms,
                    request.via,
                    scene,
                )?;
                let stored = measured.frame.srgb.clone();
                let heatmap = compare::heatmap(
                    match &stored {
                        Some(image) => Stored::Srgb8(image),
                        None => Stored::Unorm8(&measured.frame.unorm),
                    },
                    &measured.reference,
                    Some(&measured.covered),
                    4,
                );
                let mut report = base(gpu.name.clone(), stored.unwrap_or(measured.frame.unorm));
                report.stats = Some(measured.accuracy.render);
                report.accuracy = Some(measured.accuracy);
                report.heatmap = Some(heatmap);
                Ok(report)
            } else {
                // A scene with an sRGB target draws the specialised pair into an SRGB
                // attachment (the pair left its gamma `pow` out).
                let srgb =
                    srgb || (request.specialize && scene.encoding == crate::scene::Encoding::Srgb);
                let frame = vulkan::render(&mut gpu, &program, scene, srgb)?;
                if !frame.messages.is_empty() {
                    return Err(Error::Interface(format!(
                        "validation: {}",
                        frame.messages.join("\n")
                    )));
                }
                let mut report = base(gpu.name.clone(), frame.srgb.unwrap_or(frame.unorm));
                report.stats = Some(frame.stats);
                Ok(report)
            }
        }
        Backend::Gl => {
            // GL's draws are compared with lavapipe's render and its identical-inputs
            // reference, so both are always made; the image is GL's first draw.
            let mut gpu = Gpu::new(&GpuOptions {
                device: request.device.clone(),
                validation: request.validation,
            })?;
            let program = CompiledProgram::canonical(scene.program, request.via)?;
            let measured =
                accuracy::measure(&mut gpu, &program, scene.program, request.via, scene)?;
            let gl = gl_canonical::measure(&program, scene.program, &measured, scene)?;
            let first = gl
                .rows
                .first()
                .ok_or_else(|| Error::Interface("GL drew nothing".into()))?;
            let heatmap = compare::heatmap(
                Stored::Unorm8(&first.image),
                &measured.frame.unorm.to_unit(),
                None,
                4,
            );
            let mut report = base(gl.renderer.clone(), first.image.clone());
            report.stats = Some(first.stats);
            report.accuracy = request.compare.then_some(measured.accuracy);
            report.heatmap = Some(heatmap);
            report.gl = Some(gl);
            Ok(report)
        }
        Backend::Wgpu => {
            let gpu = WgpuGpu::new(request.device.as_deref())?;
            let program = program_for(request, variant, scene)?;
            let (image, stats) = wgpu_runner::render(&gpu, &program, scene)?;
            let mut report = base(gpu.name.clone(), image);
            report.stats = Some(stats);
            if request.compare {
                let truth = reference::render_analytic_forms(scene, &variant.forms);
                let mask = analytic_mask(&truth);
                report.analytic = Some(compare::compare_unorm8(
                    &report.image,
                    &truth.image,
                    Some(&mask),
                ));
                report.heatmap = Some(compare::heatmap(
                    Stored::Unorm8(&report.image),
                    &truth.image,
                    Some(&mask),
                    4,
                ));
            }
            Ok(report)
        }
    }
}

/// The variant's program on the scene the variant made, specialised to that scene where the
/// variant or `--specialize` asks.
fn program_for(
    request: &Request,
    variant: &Variant,
    scene: &Scene,
) -> Result<CompiledProgram, Error> {
    let variant = Variant {
        specialized: variant.specialized || request.specialize,
        ..*variant
    };
    crate::variant_program::program(&variant, scene, request.via)
}

fn metrics_line(label: &str, m: &Metrics) -> String {
    format!(
        "{label}: {} pixels, {:.4}% within 1 LSB, {:.4}% exact, max {} LSB, max |error| {:.3e}, PSNR {:.1} dB, NaN/Inf {}\n",
        m.pixels_compared,
        100.0 * m.share_within_1_lsb,
        100.0 * m.share_exact,
        m.max_lsb,
        m.max_abs,
        m.psnr_db,
        m.nan_inf()
    )
}

impl RenderReport {
    /// The human-readable comparison summary `--compare` prints.
    pub fn summary(&self) -> String {
        let mut s = format!(
            "{} on {} ({}), {}x{}\n",
            self.program,
            self.device,
            backend_name(self.backend),
            self.width,
            self.height
        );
        if let Some(a) = &self.accuracy {
            s += &metrics_line("identical inputs, UNORM8 vs f64", &a.identical);
            s += &metrics_line("identical inputs, RGBA32F vs f64", &a.identical_f32);
            s += &metrics_line("analytic (whole pipeline), UNORM8 vs f64", &a.analytic);
            if a.coverage_mismatch > 0 {
                s += &format!(
                    "capture rasterization differs on {} pixels (left out)\n",
                    a.coverage_mismatch
                );
            }
            if !a.messages.is_empty() {
                s += &format!("validation messages: {}\n", a.messages.len());
            }
        }
        if let Some(m) = &self.analytic {
            s += &metrics_line("analytic (whole pipeline), UNORM8 vs f64", m);
        }
        if let Some(gl) = &self.gl {
            s += &format!("GL: {} ({})\n", gl.renderer, gl.version);
            for row in &gl.rows {
                s += &metrics_line(
                    &format!("GL {} vs f64 (identical inputs)", row.source),
                    &row.vs_reference,
                );
                s += &metrics_line(&format!("GL {} vs lavapipe", row.source), &row.vs_lavapipe);
                s += &format!(
                    "GL {} draw: first {:.3} ms, again {:.3} ms (wall through glFinish), timer query {}, wall {:.3} ms\n",
                    row.source,
                    row.stats.submit_ms,
                    row.again_ms,
                    row.stats.gpu_ms.map_or("none".into(), |g| format!("{g:.3} ms")),
                    row.stats.wall_ms
                );
            }
            if let Some(a) = &self.accuracy {
                s += &format!("lavapipe draw: {}\n", timing(&a.render));
            }
        }
        if self.backend == Backend::Cpu {
            s += "the cpu backend is the reference itself: nothing to compare\n";
        }
        if let Some(st) = &self.stats {
            s += &timing(st);
            s += "\n";
        }
        s
    }
}

/// A render's timings on one line.
fn timing(st: &RenderStats) -> String {
    match st.gpu_ms {
        Some(g) => format!(
            "GPU {g:.3} ms (timestamps), submit-to-fence {:.3} ms, wall {:.3} ms",
            st.submit_ms, st.wall_ms
        ),
        None => format!(
            "submit-to-idle {:.3} ms, wall {:.3} ms",
            st.submit_ms, st.wall_ms
        ),
    }
}

fn backend_name(b: Backend) -> &'static str {
    match b {
        Backend::Gl => "gl",
        Backend::Vulkan => "vulkan",
        Backend::Wgpu => "wgpu",
        Backend::Cpu => "cpu",
    }
}
