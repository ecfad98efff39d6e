//! One render as `halfway render` asks for it: a backend, a program, a scene; the image, and
//! on request its error against the reference. The CLI only parses arguments and prints.

use serde::Serialize;

use super::accuracy::{self, Accuracy};
use super::program::{program_name, CompiledProgram};
use super::vulkan::{self, Gpu, GpuOptions};
use super::wgpu::{self as wgpu_runner, WgpuGpu};
use super::{Error, RenderStats};
use crate::compare::{self, Metrics, Stored};
use crate::image::Image;
use crate::reference::{self, AnalyticRender};
use crate::scene::Scene;
use crate::translate::Via;
use crate::variant::{Gamma, Variant};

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
}

/// What to render and what to measure.
#[derive(Clone, Debug)]
pub struct Request {
    pub scene: Scene,
    pub backend: Backend,
    pub via: Via,
    pub device: Option<String>,
    /// Measure the error against the reference.
    pub compare: bool,
    pub validation: bool,
    /// The variant of the scene's program (`crate::variant`).
    pub variant: Variant,
}

/// What came out.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    pub program: String,
    pub backend: Backend,
    pub device: String,
    pub width: u32,
    pub height: u32,
    #[serde(skip)]
    pub image: Image<u8>,
    /// Vulkan with `compare`: identical-inputs and analytic comparisons.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub accuracy: Option<Accuracy>,
    /// wgpu with `compare`: against the analytic truth (interior of covered pixels).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub analytic: Option<Metrics>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stats: Option<RenderStats>,
    #[serde(skip)]
    pub heatmap: Option<Image<u8>>,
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
pub fn render(request: &Request) -> Result<Report, Error> {
    let variant = &request.variant;
    let scene = &variant.apply(&request.scene)?;
    scene.check("scene")?;
    let defines = variant.defines_for(scene)?;
    let srgb = variant.forms.gamma == Gamma::Srgb;
    let canonical = *variant == Variant::canonical();
    if !canonical && request.backend == Backend::Cpu {
        return Err(Error::Request(format!(
            "the cpu backend renders the canonical model only; variant `{variant}` needs --backend vulkan"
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
    let base = |device: String, image: Image<u8>| Report {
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
            let program = CompiledProgram::canonical_with(scene.program, request.via, &defines)?;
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
        Backend::Wgpu => {
            let gpu = WgpuGpu::new(request.device.as_deref())?;
            let program = CompiledProgram::canonical_with(scene.program, request.via, &defines)?;
            let (image, stats) = wgpu_runner::render(&gpu, &program, scene)?;
            let mut report = base(gpu.name.clone(), image);
            report.stats = Some(stats);
            if request.compare {
                let truth = reference::render_analytic(scene);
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

fn metrics_line(label: &str, m: &Metrics) -> String {
    format!(
        "{label}: {} pixels, {:.4}% within 1 LSB, {:.4}% exact, max {} LSB, max |error| {:.3e}, PSNR {:.1} dB, NaN {}, Inf {}\n",
        m.pixels_compared,
        100.0 * m.share_within_1_lsb,
        100.0 * m.share_exact,
        m.max_lsb,
        m.max_abs,
        m.psnr_db,
        m.nan_count,
        m.inf_count
    )
}

impl Report {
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
        if self.backend == Backend::Cpu {
            s += "the cpu backend is the reference itself: nothing to compare\n";
        }
        if let Some(st) = &self.stats {
            match st.gpu_ms {
                Some(g) => {
                    s += &format!(
                        "GPU {g:.3} ms (timestamps), submit-to-fence {:.3} ms, wall {:.3} ms\n",
                        st.submit_ms, st.wall_ms
                    )
                }
                None => {
                    s += &format!(
                        "submit-to-idle {:.3} ms, wall {:.3} ms\n",
                        st.submit_ms, st.wall_ms
                    )
                }
            }
        }
        s
    }
}

fn backend_name(b: Backend) -> &'static str {
    match b {
        Backend::Vulkan => "vulkan",
        Backend::Wgpu => "wgpu",
        Backend::Cpu => "cpu",
    }
}
