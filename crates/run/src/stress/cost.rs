//! The cost of stability: the GPU time of the stable variants (`stable`, `fp16_safe`)
//! against the canonical program's, measured so that a shared machine's noise cancels, and a
//! noise-free proxy beside it.
//!
//! **Timing.** Every variant draws the same scene from one [`draw::Batch`] (recorded once,
//! submitted many times). A *round* submits each draw once, the order rotating from round to
//! round, so every variant's frame lies next to a canonical frame in time. The figure is the
//! median over rounds of the paired ratio t(variant) / t(canonical) of the same round, with
//! its quartiles: a slow stretch of the machine (other processes, frequency changes) slows
//! both frames of a round and cancels in their ratio, where a ratio of two medians taken
//! apart does not.
//!
//! A control row draws the canonical program a second time, as a variant of its own: its
//! paired ratio shows what the instrument reads for two identical programs (its bias and
//! resolution on this machine), against which a variant's ratio is judged.
//!
//! **Proxy.** The fragment stage's SPIR-V instruction count after `spirv-opt -O` (the
//! optimiser a user would reach for): what the stable forms add to the code, free of timing
//! noise (though not of how a driver weighs an instruction).

use crate::scene::SceneVariant;
use serde::Serialize;

use crate::program::{program_name, CompiledProgram};
use crate::scene::{Program, Scene};
use crate::stats::{median, quantile};
use crate::vulkan::draw::{self, Draw, Format, Shader, Topology};
use crate::vulkan::render::scene_inputs;
use crate::vulkan::{Gpu, GpuOptions};
use crate::Error;
use halfway::specialize::stats::{optimized_instructions, spirv_instructions};
use halfway::variant::Variant;
use halfway::Via;

/// What to measure.
#[derive(Clone, Debug)]
pub struct Options {
    /// `blinn_phong` or `hlsl` (its canonical scene, sized below).
    pub program: Program,
    /// The variants to set against `canonical` (which is measured first, always).
    pub variants: Vec<Variant>,
    /// The square target's side in pixels.
    pub size: u32,
    /// Timed rounds, one frame of every row each, in a rotating order.
    pub rounds: u32,
    /// Untimed rounds before them (lavapipe compiles part of the draw state at first use).
    pub warmup: u32,
    /// The Vulkan device whose name contains this (`None`: lavapipe).
    pub device: Option<String>,
}

impl Options {
    /// `stable` and `fp16_safe` against canonical on `blinn_phong`, 1024 × 1024, 300 rounds.
    pub fn new() -> Options {
        Options {
            program: Program::BlinnPhong,
            variants: ["stable", "fp16_safe"]
                .iter()
                .map(|n| Variant::parse(n).expect("a built-in variant"))
                .collect(),
            size: 1024,
            rounds: 300,
            warmup: 3,
            device: None,
        }
    }
}

impl Default for Options {
    fn default() -> Options {
        Options::new()
    }
}

/// The name of the control row: the canonical program drawn again as if it were a variant.
pub const CONTROL: &str = "canonical (control)";

/// One variant's cost.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Cost {
    /// The variant's name (or [`CONTROL`]).
    pub variant: String,
    /// Median GPU time of its frames (timestamp queries around the render pass).
    pub median_ms: f64,
    /// Median, first and third quartile of the paired ratio to canonical, round by round
    /// (1 for canonical itself).
    pub ratio: f64,
    /// The first quartile of the paired ratios.
    pub ratio_q1: f64,
    /// The third quartile of the paired ratios.
    pub ratio_q3: f64,
    /// A 95% confidence interval of the median ratio, distribution-free: the order
    /// statistics at ranks n/2 ∓ 0.98·√n of the sorted ratios (the binomial interval).
    pub ratio_ci: [f64; 2],
    /// The fragment stage's SPIR-V instructions as halfway writes them, and after
    /// `spirv-opt -O`.
    pub spirv: usize,
    /// The same after `spirv-opt -O`: the count a driver's compiler starts from, free of noise.
    pub spirv_opt: usize,
}

/// What one measurement found, with what it ran on.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CostReport {
    /// The device's name as Vulkan reports it.
    pub device: String,
    /// The program measured (`blinn_phong` or `hlsl`).
    pub program: String,
    /// The target's side in pixels.
    pub size: u32,
    /// Timed rounds.
    pub rounds: u32,
    /// `canonical` first, then [`CONTROL`], then the variants in the order asked.
    pub rows: Vec<Cost>,
}

/// Measures every variant against canonical.
pub fn run(options: &Options) -> Result<CostReport, Error> {
    if options.rounds == 0 {
        return Err(Error::Request("rounds must be at least 1".into()));
    }
    let mut gpu = Gpu::new(&GpuOptions {
        device: options.device.clone(),
        validation: false,
    })?;
    if gpu.timestamp_period_ns.is_none() {
        return Err(Error::NoDevice(format!(
            "{} has no timestamp queries on its graphics queue: the cost is timed with them",
            gpu.name
        )));
    }
    let base = Scene {
        width: options.size,
        height: options.size,
        program: options.program,
        ..Scene::default()
    };
    base.check("size")?;
    // Canonical, the control (canonical again), then the variants.
    let mut variants = vec![Variant::canonical(), Variant::canonical()];
    variants.extend(
        options
            .variants
            .iter()
            .filter(|v| **v != Variant::canonical()),
    );
    let mut compiled = Vec::new();
    for v in &variants {
        let scene = v.apply(&base)?;
        let defines = v.defines_for(&scene)?;
        let program = CompiledProgram::canonical_with(scene.program, Via::Naga, &defines)?;
        compiled.push((scene, program));
    }
    let inputs = compiled
        .iter()
        .map(|(s, p)| scene_inputs(&p.vertex, &p.interfaces(), s, p.clip))
        .collect::<Result<Vec<_>, _>>()?;
    let targets: Vec<[(Format, [f32; 4]); 1]> = compiled
        .iter()
        .map(|(s, _)| [(Format::Rgba8Unorm, s.background.map(|x| x as f32))])
        .collect();
    let draws: Vec<Draw<'_>> = compiled
        .iter()
        .zip(&inputs)
        .zip(&targets)
        .map(|(((_, p), (mesh, streams, buffers)), targets)| Draw {
            vertex: Shader::from(&p.vertex),
            fragment: Shader::from(&p.fragment),
            streams,
            vertex_count: mesh.positions.len() as u32,
            indices: Some(&mesh.indices),
            topology: Topology::Triangles,
            uniforms: buffers,
            textures: &[],
            width: options.size,
            height: options.size,
            targets,
            depth: true,
        })
        .collect();
    let times = {
        let mut batch = draw::prepare(&mut gpu, &draws)?;
        batch.interleaved(options.warmup, options.rounds, |_| {})?
    };
    let mut rows = Vec::new();
    for (i, (v, (_, program))) in variants.iter().zip(&compiled).enumerate() {
        let paired = paired_ratios(&times[i], &times[0]);
        let words = &program.fragment.spirv;
        rows.push(Cost {
            variant: if i == 1 { CONTROL.into() } else { v.name() },
            median_ms: median(&times[i]).unwrap_or(f64::NAN),
            ratio: paired.median,
            ratio_q1: paired.q1,
            ratio_q3: paired.q3,
            ratio_ci: paired.ci,
            spirv: spirv_instructions(words),
            spirv_opt: optimized_instructions(words).map_err(Error::Request)?,
        });
    }
    Ok(CostReport {
        device: gpu.name.clone(),
        program: program_name(options.program).into(),
        size: options.size,
        rounds: options.rounds,
        rows,
    })
}

/// The paired ratios' figures: [`paired_ratios`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairedRatios {
    /// The median of the round-by-round ratios.
    pub median: f64,
    /// Their first quartile.
    pub q1: f64,
    /// Their third quartile.
    pub q3: f64,
    /// The 95% interval of the median ([`median_interval`]).
    pub ci: [f64; 2],
}

/// The figures of t(variant) / t(canonical) taken round by round: `variant[r]` over
/// `canonical[r]`, the two frames of one round, so that what slowed the machine during a
/// round cancels (the module documentation). NaN where there are no rounds.
pub fn paired_ratios(variant: &[f64], canonical: &[f64]) -> PairedRatios {
    let ratios: Vec<f64> = variant.iter().zip(canonical).map(|(t, c)| t / c).collect();
    PairedRatios {
        median: median(&ratios).unwrap_or(f64::NAN),
        q1: quantile(&ratios, 0.25).unwrap_or(f64::NAN),
        q3: quantile(&ratios, 0.75).unwrap_or(f64::NAN),
        ci: median_interval(&ratios),
    }
}

/// The 95% distribution-free confidence interval of the median of `values`: the sorted
/// values at ranks ⌊n/2 − 0.98√n⌋ and ⌈n/2 + 0.98√n⌉ (clamped to the ends), from the
/// binomial count of values below the median.
pub fn median_interval(values: &[f64]) -> [f64; 2] {
    let mut sorted: Vec<f64> = values.iter().copied().filter(|v| !v.is_nan()).collect();
    if sorted.is_empty() {
        return [f64::NAN; 2];
    }
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len() as f64;
    let half = 0.98 * n.sqrt();
    let low = ((n / 2.0 - half).floor().max(0.0)) as usize;
    let high = ((n / 2.0 + half).ceil() as usize).min(sorted.len() - 1);
    [sorted[low], sorted[high]]
}

/// The report as a Markdown table, with the command's settings.
pub fn markdown(report: &CostReport) -> String {
    let mut s = String::from(
        "| variant | GPU median ms | paired ratio to canonical: median | 95% interval of the median | quartiles | SPIR-V instructions | after spirv-opt -O |\n| --- | --- | --- | --- | --- | --- | --- |\n",
    );
    for r in &report.rows {
        s += &format!(
            "| {} | {:.3} | {:.4} | {:.4} … {:.4} | {:.4} … {:.4} | {} | {} |\n",
            r.variant,
            r.median_ms,
            r.ratio,
            r.ratio_ci[0],
            r.ratio_ci[1],
            r.ratio_q1,
            r.ratio_q3,
            r.spirv,
            r.spirv_opt
        );
    }
    s += &format!(
        "\n{}, {}×{}, {} rounds (one frame of each variant per round, rotating order); device {}.\n",
        report.program, report.size, report.size, report.rounds, report.device
    );
    s
}
