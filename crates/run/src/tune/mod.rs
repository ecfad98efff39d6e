//! `halfway tune`: the fastest program within an error budget of the canonical image, an
//! instrument above the runners that composes the two beside it ([`crate::bench`] for the
//! images and the times, [`crate::stress`] for the probe).
//!
//! The search, each step recorded in the report:
//! 1. **screen**: each single choice of [`space::searched`] alone, drawn on the scene and
//!    compared with the canonical image, what the canonical program draws on the same device
//!    (the image a user swaps away from; budget 0 is bit-identical to it); a choice over the
//!    budget is dropped. The distance from the f64 model is reported beside it. This is the
//!    search's one assumption, stated in the report: a choice over the budget alone is taken
//!    to be over it in every combination (errors could cancel; the tuner does not look for
//!    that).
//! 2. **combine**: every combination of the surviving choices ([`space::combinations`]),
//!    drawn and compared the same way.
//! 3. **stress**: every candidate still in, probed on the stress domain's inputs under the
//!    scene's light and material ([`stress_check`]): no NaN/Inf that the canonical program
//!    lacks, and within the budget wherever the canonical program is right.
//! 4. **time**: the survivors and the canonical program timed in one interleaved run against
//!    the floor; the fastest wins ([`choose::winner`]).
//!
//! The search is deterministic for a seed (the stress domain's random records); the times
//! are measurements and vary from run to run, so the report keeps them beside the decision.

pub mod choose;
pub mod output;
pub mod space;
pub mod stress_check;

use serde::Serialize;

use crate::bench::{self, BenchReport};
use crate::scene::{Scene, SceneVariant};
use crate::stress::Domain;
use crate::vulkan::{Gpu, GpuOptions};
use crate::Error;
use choose::Tried;
use halfway::variant::Variant;
use halfway::Via;

/// What to tune.
#[derive(Clone, Debug)]
pub struct Options {
    /// The budget in 8-bit codes from the canonical image.
    pub budget_lsb: u32,
    /// The scene (its size is replaced by `size`).
    pub scene: Scene,
    /// Pixels per side of the square image everything is drawn and timed at.
    pub size: u32,
    /// Timed frames per candidate in the timing step.
    pub frames: u32,
    /// The stress domain's seed (its random records).
    pub seed: u64,
    /// At most this many combinations in step 2.
    pub max_combinations: usize,
    /// The front end.
    pub via: Via,
    /// The Vulkan device by name (default: lavapipe).
    pub device: Option<String>,
    /// Programs compiled elsewhere, timed beside the survivors as anchors.
    pub external: Vec<bench::External>,
}

impl Options {
    /// Budget `budget_lsb` on the canonical scene at 512 × 512, 30 frames.
    pub fn new(budget_lsb: u32) -> Options {
        Options {
            budget_lsb,
            scene: Scene::default(),
            size: 512,
            frames: 30,
            seed: Domain::builtin().seed,
            max_combinations: 64,
            via: Via::Naga,
            device: None,
            external: Vec::new(),
        }
    }
}

/// A whole tuning run.
#[derive(Clone, Debug, Serialize)]
pub struct TuneReport {
    /// The device the images and times come from.
    pub device: String,
    /// The budget in 8-bit codes from the canonical image.
    pub budget_lsb: u32,
    /// Pixels per side.
    pub size: u32,
    /// The stress domain's seed.
    pub seed: u64,
    /// Timed frames per candidate.
    pub frames: u32,
    /// Choices not searched, and why.
    pub not_searched: Vec<(String, String)>,
    /// Whether step 2 stopped at `max_combinations`.
    pub combinations_cut: bool,
    /// Every candidate: the single choices, then the combinations.
    pub tried: Vec<Tried>,
    /// The canonical program's time over the floor's.
    pub canonical_ratio: f64,
    /// The winner's name (`canonical` where nothing faster stays within the budget).
    pub winner: String,
    /// The winner's time over the floor's.
    pub winner_ratio: f64,
    /// The external programs timed beside the survivors (`--spv`).
    pub anchors: Vec<Anchor>,
    /// Validation messages and notes that make the run suspect.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub messages: Vec<String>,
}

/// An external program timed in the same run as the survivors.
#[derive(Clone, Debug, Serialize)]
pub struct Anchor {
    /// Its name.
    pub name: String,
    /// Its time over the floor's.
    pub ratio: f64,
    /// Its largest 8-bit distance from what the canonical program draws.
    pub max_lsb: u32,
    /// Its largest 8-bit distance from the canonical model's f64 image.
    pub reference_lsb: u32,
}

impl TuneReport {
    /// The winner as a variant.
    pub fn winner_variant(&self) -> Result<Variant, Error> {
        Variant::parse(&self.winner).map_err(|e| Error::Request(e.0))
    }
}

fn bench_options(options: &Options, variants: Vec<Variant>, frames: u32) -> bench::Options {
    bench::Options {
        variants,
        sizes: vec![options.size],
        frames,
        warmup: 1,
        scene: options.scene.clone(),
        via: options.via,
        device: options.device.clone(),
        validation: false,
        external: Vec::new(),
    }
}

/// Draws `variants` on the scene (one frame: the images, not the times) and lists each with
/// its scene verdict.
fn draw(options: &Options, variants: Vec<Variant>) -> Result<Vec<Tried>, Error> {
    let report = bench::run(&bench_options(options, variants, 1), &mut |_| {})?;
    Ok(report
        .rows
        .iter()
        .map(|row| {
            // NaN/Inf from the bench's untimed RGBA32F draw: the 8-bit image cannot hold them.
            let nonfinite = row.float.non_finite();
            Tried {
                variant: row.variant.clone(),
                scene_max_lsb: Some(row.canonical_render_lsb),
                scene_reference_lsb: Some(row.canonical.max_lsb),
                scene_nonfinite: nonfinite,
                stress: None,
                ratio: None,
                rejected: match nonfinite {
                    Some(n) => {
                        choose::scene_verdict(row.canonical_render_lsb, n, options.budget_lsb)
                    }
                    None => Some("no float draw counted its NaN/Inf".into()),
                },
            }
        })
        .collect())
}

/// Runs the search.
pub fn run(options: &Options, progress: &mut dyn FnMut(&str)) -> Result<TuneReport, Error> {
    let budget = options.budget_lsb;
    let scene = Scene {
        width: options.size,
        height: options.size,
        ..options.scene.clone()
    };
    // 1. Screen: each choice alone (those the scene refuses are listed as rejected).
    progress("screening single choices");
    let mut singles = Vec::new();
    let mut tried = Vec::new();
    for choice in space::searched() {
        let variant = Variant::parse(choice.name).map_err(|e| Error::Request(e.0))?;
        match variant.apply(&scene).and_then(|s| variant.defines_for(&s)) {
            Ok(_) => singles.push((choice, variant)),
            Err(e) => tried.push(refused(&variant, e.0)),
        }
    }
    let screened = draw(options, singles.iter().map(|(_, v)| *v).collect())?;
    let survivors: Vec<_> = singles
        .iter()
        .zip(&screened)
        .filter(|(_, t)| t.rejected.is_none())
        .map(|((c, _), _)| *c)
        .collect();
    tried.extend(screened);
    // 2. Combine the survivors.
    progress("drawing combinations");
    let (combos, cut) = space::combinations(&survivors, options.max_combinations);
    let combos: Vec<Variant> = combos
        .into_iter()
        .filter(|v| v.apply(&scene).and_then(|s| v.defines_for(&s)).is_ok())
        .collect();
    if !combos.is_empty() {
        tried.extend(draw(options, combos)?);
    }
    // 3. Stress: every candidate still in, against the canonical program.
    progress("stress check");
    let mut gpu = Gpu::new(&GpuOptions {
        device: options.device.clone(),
        validation: false,
    })?;
    let domain = Domain {
        seed: options.seed,
        ..Domain::builtin()
    };
    let records = stress_check::records(&domain, &scene);
    let mut messages = Vec::new();
    let canonical = stress_check::probe(
        &mut gpu,
        &Variant::canonical(),
        &scene,
        &records,
        options.via,
        &mut messages,
    )?;
    for t in tried.iter_mut().filter(|t| t.rejected.is_none()) {
        let variant = Variant::parse(&t.variant).map_err(|e| Error::Request(e.0))?;
        match stress_check::probe(
            &mut gpu,
            &variant,
            &scene,
            &records,
            options.via,
            &mut messages,
        ) {
            Ok(probed) => {
                let finding = stress_check::compare(&probed, &canonical, &records);
                t.rejected = choose::stress_verdict(&finding, budget);
                t.stress = Some(finding);
            }
            Err(e) => t.rejected = Some(format!("the stress probe refused it: {e}")),
        }
    }
    drop(gpu);
    // 4. Time the survivors and the canonical program in one interleaved run.
    progress("timing the survivors");
    let mut timed = vec![Variant::canonical()];
    for t in tried.iter().filter(|t| t.rejected.is_none()) {
        timed.push(Variant::parse(&t.variant).map_err(|e| Error::Request(e.0))?);
    }
    let bench = bench::run(
        &bench::Options {
            external: options.external.clone(),
            ..bench_options(options, timed, options.frames)
        },
        &mut |_| {},
    )?;
    let anchors = bench
        .rows
        .iter()
        .filter(|r| r.external)
        .map(|r| Anchor {
            name: r.variant.clone(),
            ratio: r.timing.ratio,
            max_lsb: r.canonical_render_lsb,
            reference_lsb: r.canonical.max_lsb,
        })
        .collect();
    let ratio_of = |bench: &BenchReport, name: &str| {
        bench
            .rows
            .iter()
            .find(|r| r.variant == name)
            .map(|r| r.timing.ratio)
    };
    for t in tried.iter_mut().filter(|t| t.rejected.is_none()) {
        t.ratio = ratio_of(&bench, &t.variant);
    }
    let canonical_ratio = ratio_of(&bench, "canonical").unwrap_or(f64::NAN);
    let (winner, winner_ratio) = match choose::winner(&tried) {
        Some(i) if tried[i].ratio.is_some_and(|r| r < canonical_ratio) => {
            (tried[i].variant.clone(), tried[i].ratio.unwrap_or(f64::NAN))
        }
        _ => ("canonical".to_owned(), canonical_ratio),
    };
    messages.extend(bench.messages);
    Ok(TuneReport {
        device: bench.device,
        budget_lsb: budget,
        size: options.size,
        seed: options.seed,
        frames: options.frames,
        not_searched: space::NOT_SEARCHED
            .iter()
            .map(|(n, why)| ((*n).to_owned(), (*why).to_owned()))
            .collect(),
        combinations_cut: cut,
        tried,
        canonical_ratio,
        winner,
        winner_ratio,
        anchors,
        messages,
    })
}

fn refused(variant: &Variant, why: String) -> Tried {
    Tried {
        variant: variant.name(),
        scene_max_lsb: None,
        scene_reference_lsb: None,
        scene_nonfinite: None,
        stress: None,
        ratio: None,
        rejected: Some(format!("the scene refuses it: {why}")),
    }
}
