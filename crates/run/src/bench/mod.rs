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
//! - `measure`: [`run`] itself, step by step.

mod measure;
pub mod output;
pub mod pareto;
pub mod plot;

pub use measure::run;

use crate::scene::SceneVariant;
use serde::Serialize;

use crate::compare::Metrics;
use crate::scene::{Program, Scene};
use crate::Error;
use halfway::variant::{self, Variant};
use halfway::Via;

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
    /// Programs compiled elsewhere, timed and measured beside the variants.
    pub external: Vec<External>,
}

/// A program compiled elsewhere, timed and measured in the same interleaved run as the
/// variants: the anchor a user would otherwise ship, such as the canonical shaders through
/// `glslangValidator -V` and `spirv-opt -O`. Its SPIR-V is drawn exactly as given; halfway
/// only reads it (to check it and to learn its interface), so it must keep the canonical
/// program's interface, and its error is measured against the canonical reference.
#[derive(Clone, Debug)]
pub struct External {
    /// Its name in the table.
    pub name: String,
    /// The vertex stage's SPIR-V file.
    pub vertex: halfway::Source,
    /// The fragment stage's SPIR-V file.
    pub fragment: halfway::Source,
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
            external: Vec::new(),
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
    /// The largest 8-bit distance from what the canonical program itself draws on this
    /// device, every pixel and channel (0: bit-identical). `canonical` measures the model's
    /// truth; this measures what a user who swaps the canonical shader for this one sees
    /// change, which is what `halfway tune`'s budget bounds.
    pub canonical_render_lsb: u32,
    /// An untimed RGBA32F draw against the variant's own reference: where NaN and Inf are
    /// counted, since the timed 8-bit targets above cannot hold them.
    pub float: Metrics,
    /// Gouraud only: pixels left out of `own` because two rasterizations disagreed.
    pub coverage_mismatch: u64,
    /// On the Pareto front of its size (time ratio against max LSB from the canonical image).
    pub pareto: bool,
    /// A program compiled elsewhere ([`External`]): in the table and on the front, never
    /// recommended.
    pub external: bool,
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
pub struct BenchReport {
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

/// The fastest variant (of one size) within each of [`BUDGETS_LSB`] of the canonical image;
/// external programs are measured, not recommended (their time stands as infinite here).
pub fn recommend(rows: &[Row], size: u32) -> Vec<Recommendation> {
    let points: Vec<pareto::Point> = rows
        .iter()
        .map(|r| pareto::Point {
            time: if r.external {
                f64::INFINITY
            } else {
                r.timing.ratio
            },
            ..point(r)
        })
        .collect();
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
