//! `halfway bench`: run time against error for shading variants, an instrument above the
//! runners (`crate`).
//!
//! Per image size, every variant (`halfway::variant`) is compiled from the canonical shaders,
//! its fragment inputs are captured and shaded by the f64 reference in the variant's own
//! forms (its *own* error: shading arithmetic on identical inputs), and the canonical
//! program's f64 image is made the same way (the *canonical* error: what choosing the
//! variant costs the picture). Then all variants and **the floor** (the same vertex shader
//! and geometry with a fragment shader writing a constant colour) are prepared as one
//! [`crate::vulkan::draw::Batch`]: pipeline creation is timed, every draw is submitted
//! `warmup` times, then `frames` rounds submit each once in a rotating order (so drift hits
//! all alike), each timed by GPU timestamp queries around the render pass. Times are also
//! given as ratios to the floor's median, which is what carries from one machine to another.
//!
//! - [`pareto`]: the front and the budget recommendation, on plain numbers.
//! - [`output`]: the table, `bench.md`, `bench.csv`, and the files of `--out`.
//! - [`plot`]: time ratio against error as a PNG (plotters).

pub mod output;
pub mod pareto;
pub mod plot;

use crate::scene::SceneVariant;
use serde::Serialize;

use crate::accuracy;
use crate::compare::{self, Metrics};
use crate::image::Image;
use crate::program::CompiledProgram;
use crate::scene::{Program, Scene};
use crate::stats;
use crate::vulkan::draw::{self, Draw, Format, Shader, Topology};
use crate::vulkan::render::{scene_inputs, unorm_image};
use crate::vulkan::{Gpu, GpuOptions};
use crate::Error;
use halfway::translate::Via;
use halfway::variant::{self, Gamma, Variant};

/// The error budgets the recommendation answers, in LSB of an 8-bit channel against the
/// canonical f64 image.
pub const BUDGETS_LSB: [u32; 3] = [0, 1, 4];

/// What to measure.
#[derive(Clone, Debug)]
pub struct Options {
    /// The variants to time, each against its own f64 reference.
    pub variants: Vec<Variant>,
    /// Square image sizes (pixels per side).
    pub sizes: Vec<u32>,
    /// Timed frames per variant and size.
    pub frames: u32,
    /// Untimed frames per variant and size before the timed ones.
    pub warmup: u32,
    /// The scene every variant draws (variants change it as `Variant::apply` says).
    pub scene: Scene,
    /// The front end the shaders go through (naga, or glslang for the second path).
    pub via: Via,
    /// The Vulkan device by name (default: lavapipe), so a run on real hardware is one flag.
    pub device: Option<String>,
    /// Runs with the validation layer on: slower, but a message makes the timings suspect.
    pub validation: bool,
}

impl Options {
    /// The full run: every variant of [`variant::ALL`] at 256, 512 and 1024.
    pub fn full() -> Options {
        Options {
            variants: variant::parse_list("all").unwrap_or_default(),
            sizes: vec![256, 512, 1024],
            frames: 30,
            warmup: 3,
            scene: Scene::default(),
            via: Via::Naga,
            device: None,
            validation: false,
        }
    }

    /// `--quick`: small sizes, few frames (for tests).
    pub fn quick() -> Options {
        Options {
            sizes: vec![64, 128],
            frames: 3,
            warmup: 1,
            ..Options::full()
        }
    }
}

/// GPU time over the timed frames.
#[derive(Clone, Debug, Serialize)]
pub struct Timing {
    /// Host wall time of `vkCreateGraphicsPipelines` (lavapipe compiles the shaders there).
    pub pipeline_ms: f64,
    /// Median GPU time of one frame: the figure the ratios are made of (robust to outliers).
    pub median_ms: f64,
    /// First and third quartiles: the spread.
    pub q1_ms: f64,
    /// See `q1_ms`.
    pub q3_ms: f64,
    /// The timed frames the median is over.
    pub frames: u32,
    /// Median over the floor's median at the same size.
    pub ratio: f64,
}

impl Timing {
    /// (q3 − q1) / median.
    pub fn spread(&self) -> f64 {
        (self.q3_ms - self.q1_ms) / self.median_ms
    }
}

/// One variant at one size.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The variant's name, as `--variant` reads it back.
    pub variant: String,
    /// Pixels per side of the square image.
    pub size: u32,
    /// Its GPU time and ratio to the floor.
    pub timing: Timing,
    /// Against the variant's own f64 reference on the inputs its fragment stage received.
    pub own: Metrics,
    /// Against the canonical program's f64 image (pixels covered by either).
    pub canonical: Metrics,
    /// Gouraud only: pixels left out of `own` because two rasterizations disagreed.
    pub coverage_mismatch: u64,
    /// On the Pareto front of its size (time ratio against max LSB from the canonical image).
    pub pareto: bool,
}

/// The flat-colour floor at one size.
#[derive(Clone, Debug, Serialize)]
pub struct Floor {
    /// Pixels per side of the square image.
    pub size: u32,
    /// The flat-colour program's time: the cost of a frame with no lighting, which the ratios divide by.
    pub timing: Timing,
}

/// The fastest variant within one error budget at one size.
#[derive(Clone, Debug, Serialize)]
pub struct Recommendation {
    /// Pixels per side of the square image.
    pub size: u32,
    /// The error budget in 8-bit codes from the canonical image.
    pub budget_lsb: u32,
    /// `None` when no variant stays within the budget.
    pub variant: Option<String>,
    /// The chosen variant's time over the floor's; `None` with the variant.
    pub ratio: Option<f64>,
}

/// A whole benchmark.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    /// The device the timings come from (they hold for it only).
    pub device: String,
    /// Timed frames per variant and size.
    pub frames: u32,
    /// Untimed frames before them.
    pub warmup: u32,
    /// The image sizes measured.
    pub sizes: Vec<u32>,
    /// The floor at each size (ratio 1 by definition).
    pub floor: Vec<Floor>,
    /// Every variant at every size.
    pub rows: Vec<Row>,
    /// The fastest variant per budget and size ([`BUDGETS_LSB`]).
    pub recommendations: Vec<Recommendation>,
    /// Validation messages (with `validation`), which make the run suspect.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub messages: Vec<String>,
}

/// One step done, for a progress bar.
#[derive(Clone, Debug)]
pub struct Step {
    /// Steps finished so far.
    pub done: u64,
    /// Steps in the whole run, known up front so the bar can show a fraction.
    pub total: u64,
    /// The step just done: `512 px, schlick reference`, `512 px, frame 3`.
    pub label: String,
}

/// Rejects what no run can measure, before anything runs; `max_size` is the device's limit.
pub fn check(options: &Options, max_size: u32) -> Result<(), Error> {
    let bad = |m: String| Err(Error::Request(m));
    if options.variants.is_empty() {
        return bad("no variants to measure: pass --variants all or a list".into());
    }
    if options.sizes.is_empty() {
        return bad("no sizes to measure: pass --sizes, e.g. 256,512,1024".into());
    }
    for &size in &options.sizes {
        if size == 0 || size > max_size {
            return bad(format!(
                "size {size} is outside what the device draws: 1..={max_size} pixels per side"
            ));
        }
        Scene {
            width: size,
            height: size,
            ..options.scene.clone()
        }
        .check("--sizes")?;
    }
    if options.scene.program == Program::Hlsl {
        return bad("the benchmark measures the GLSL programs (blinn_phong, blinn_phong_gouraud), whose floor shares their vertex shader; the scene asks for hlsl".into());
    }
    if options.frames == 0 {
        return bad("--frames must be at least 1".into());
    }
    for v in &options.variants {
        let scene = v.apply(&options.scene)?;
        v.defines_for(&scene)?;
    }
    Ok(())
}

/// Compiled once, drawn at every size.
struct Candidate {
    name: String,
    variant: Option<Variant>,
    scene: Scene,
    program: CompiledProgram,
}

fn compile(variant: &Variant, options: &Options) -> Result<Candidate, Error> {
    let scene = variant.apply(&options.scene)?;
    Ok(Candidate {
        name: variant.name(),
        variant: Some(*variant),
        program: crate::variant_program::program(variant, &scene, options.via)?,
        scene,
    })
}

/// Runs the benchmark; `progress` hears of every step.
pub fn run(options: &Options, progress: &mut dyn FnMut(Step)) -> Result<Report, Error> {
    let mut gpu = Gpu::new(&GpuOptions {
        device: options.device.clone(),
        validation: options.validation,
    })?;
    check(options, gpu.max_framebuffer)?;
    if let Some(v) = options
        .variants
        .iter()
        .find(|v| v.precision == variant::Precision::F16 && !gpu.float16)
    {
        return Err(Error::NoDevice(format!(
            "{} lacks shaderFloat16 (or 16-bit uniform and storage access), which variant `{v}` computes with: choose another device with --device, or drop `f16`",
            gpu.name
        )));
    }
    if gpu.timestamp_period_ns.is_none() {
        return Err(Error::NoDevice(format!(
            "{} has no timestamp queries on its graphics queue: the benchmark times with them",
            gpu.name
        )));
    }
    let mut candidates = options
        .variants
        .iter()
        .map(|v| compile(v, options))
        .collect::<Result<Vec<_>, _>>()?;
    let canonical = compile(&Variant::canonical(), options)?;
    candidates.push(Candidate {
        name: "floor".into(),
        variant: None,
        scene: canonical.scene.clone(),
        program: CompiledProgram::canonical_with(
            Program::BlinnPhong,
            options.via,
            &variant::floor_defines(),
        )?,
    });
    let per_size = options.variants.len() as u64 + 1 + options.frames as u64;
    let total = per_size * options.sizes.len() as u64;
    let mut done = 0;
    let mut step = |done: &mut u64, label: String| {
        *done += 1;
        progress(Step {
            done: *done,
            total,
            label,
        })
    };
    let mut report = Report {
        device: gpu.name.clone(),
        frames: options.frames,
        warmup: options.warmup,
        sizes: options.sizes.clone(),
        floor: Vec::new(),
        rows: Vec::new(),
        recommendations: Vec::new(),
        messages: Vec::new(),
    };
    for &size in &options.sizes {
        let sized = |scene: &Scene| Scene {
            width: size,
            height: size,
            ..scene.clone()
        };
        // The references, on identical inputs, before the batch takes the GPU.
        let canon_scene = sized(&canonical.scene);
        let canon = accuracy::identical_inputs_reference(
            &mut gpu,
            &canonical.program,
            canon_scene.program,
            &Default::default(),
            options.via,
            &canon_scene,
        )?;
        step(&mut done, format!("{size} px, canonical reference"));
        let mut references = Vec::new();
        for c in candidates.iter().filter(|c| c.variant.is_some()) {
            let scene = sized(&c.scene);
            let forms = c.variant.map(|v| v.forms).unwrap_or_default();
            references.push(accuracy::identical_inputs_reference(
                &mut gpu,
                &c.program,
                scene.program,
                &forms,
                options.via,
                &scene,
            )?);
            step(&mut done, format!("{size} px, {} reference", c.name));
        }
        report.messages.extend(gpu.take_messages());

        // The timed draws.
        let scenes: Vec<Scene> = candidates.iter().map(|c| sized(&c.scene)).collect();
        let inputs = candidates
            .iter()
            .zip(&scenes)
            .map(|(c, s)| {
                scene_inputs(
                    &c.program.vertex,
                    &c.program.interfaces(),
                    s,
                    c.program.clip,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        let targets: Vec<[(Format, [f32; 4]); 1]> = candidates
            .iter()
            .zip(&scenes)
            .map(|(c, s)| {
                let srgb = c.variant.is_some_and(|v| v.forms.gamma == Gamma::Srgb);
                let format = if srgb {
                    Format::Rgba8Srgb
                } else {
                    Format::Rgba8Unorm
                };
                [(format, s.background.map(|x| x as f32))]
            })
            .collect();
        let draws: Vec<Draw<'_>> = candidates
            .iter()
            .zip(&inputs)
            .zip(&targets)
            .map(|((c, (mesh, streams, buffers)), targets)| Draw {
                vertex: Shader::from(&c.program.vertex),
                fragment: Shader::from(&c.program.fragment),
                streams,
                vertex_count: mesh.positions.len() as u32,
                indices: Some(&mesh.indices),
                topology: Topology::Triangles,
                uniforms: buffers,
                textures: &[],
                width: size,
                height: size,
                targets,
                depth: true,
            })
            .collect();
        let n = draws.len();
        let times;
        let mut images = Vec::new();
        let mut pipeline_ms = Vec::new();
        {
            let mut batch = draw::prepare(&mut gpu, &draws)?;
            times = batch.interleaved(options.warmup, options.frames, |frame| {
                step(&mut done, format!("{size} px, frame {}", frame + 1))
            })?;
            for i in 0..n {
                let bytes = batch.targets(i)?;
                images.push(unorm_image(&bytes[0], size, size));
                pipeline_ms.push(batch.pipeline_ms(i));
            }
        }
        report.messages.extend(gpu.take_messages());

        let stats = |i: usize, floor: f64| {
            let t = &times[i];
            let median = stats::median(t).unwrap_or(f64::NAN);
            Timing {
                pipeline_ms: pipeline_ms[i],
                median_ms: median,
                q1_ms: stats::quantile(t, 0.25).unwrap_or(f64::NAN),
                q3_ms: stats::quantile(t, 0.75).unwrap_or(f64::NAN),
                frames: t.len() as u32,
                ratio: median / floor,
            }
        };
        let floor_median = stats::median(&times[n - 1]).unwrap_or(f64::NAN);
        report.floor.push(Floor {
            size,
            timing: stats(n - 1, floor_median),
        });
        let first = report.rows.len();
        for (i, (c, own)) in candidates.iter().zip(&references).enumerate() {
            let image = &images[i];
            let srgb = c.variant.is_some_and(|v| v.forms.gamma == Gamma::Srgb);
            report.rows.push(Row {
                variant: c.name.clone(),
                size,
                timing: stats(i, floor_median),
                own: own_metrics(image, own, srgb),
                canonical: canonical_metrics(image, &canon, own),
                coverage_mismatch: own.coverage_mismatch,
                pareto: false,
            });
        }
        mark_front(&mut report.rows[first..]);
        report
            .recommendations
            .extend(recommend(&report.rows[first..], size));
    }
    Ok(report)
}

fn own_metrics(image: &Image<u8>, own: &accuracy::IdenticalInputs, srgb: bool) -> Metrics {
    if srgb {
        compare::compare_srgb8(image, &own.reference, Some(&own.covered))
    } else {
        compare::compare_unorm8(image, &own.reference, Some(&own.covered))
    }
}

/// The stored codes against the canonical f64 image's codes, wherever either program drew.
fn canonical_metrics(
    image: &Image<u8>,
    canon: &accuracy::IdenticalInputs,
    own: &accuracy::IdenticalInputs,
) -> Metrics {
    let mask: Vec<bool> = canon
        .covered
        .iter()
        .zip(&own.covered)
        .map(|(a, b)| *a || *b)
        .collect();
    compare::compare_unorm8(image, &canon.reference, Some(&mask))
}

fn point(row: &Row) -> pareto::Point {
    pareto::Point {
        time: row.timing.ratio,
        error: row.canonical.max_lsb as f64,
    }
}

/// Marks the rows (of one size) that are on the Pareto front.
pub fn mark_front(rows: &mut [Row]) {
    let points: Vec<pareto::Point> = rows.iter().map(point).collect();
    for (row, on) in rows.iter_mut().zip(pareto::front(&points)) {
        row.pareto = on;
    }
}

/// The fastest row (of one size) within each of [`BUDGETS_LSB`] of the canonical image.
pub fn recommend(rows: &[Row], size: u32) -> Vec<Recommendation> {
    let points: Vec<pareto::Point> = rows.iter().map(point).collect();
    BUDGETS_LSB
        .iter()
        .map(|&budget| {
            let best = pareto::fastest_within(&points, budget as f64);
            Recommendation {
                size,
                budget_lsb: budget,
                variant: best.map(|i| rows[i].variant.clone()),
                ratio: best.map(|i| rows[i].timing.ratio),
            }
        })
        .collect()
}
