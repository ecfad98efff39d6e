//! `halfway stress`: where each variant's arithmetic breaks, an instrument above the runners
//! (`crate`).
//!
//! The records of a [`Domain`] (degenerate, grazing, huge and tiny inputs, each labelled
//! with the point of the model it tests) go through the probe mode — the variant's
//! unmodified fragment shader on the real driver, one point per record — and through the
//! reference in f64, f32 and f16, all on the values the GPU received (rounded to f32). Per
//! variant and region the report counts NaN and Inf in each model and the largest 8-bit
//! error against the f64 model, and for every failure mode (model × NaN/Inf) and every
//! failing point it keeps the smallest record that shows it, ready to paste into a test.
//!
//! - [`domain`]: the domain as data and its records.
//! - [`maps`]: error maps as PNG (light distance × angle, shininess × N·H; GPU and f16).
//! - [`output`]: the tables, `stress.md` and `stress.json`.

pub mod cost;
pub mod domain;
pub mod fp16;
pub mod map_figure;
pub mod maps;
pub mod output;

use crate::scene::SceneVariant;
use serde::Serialize;

use crate::compare::unorm8;
use crate::program::CompiledProgram;
use crate::reference::{shade_fragment_with, shade_hlsl_with, FloatWidth, ShadingInputs};
use crate::scene::{Light, Material, Program, Scene};
use crate::vulkan::probe::{as_uploaded, probe};
use crate::vulkan::{Gpu, GpuOptions};
use crate::Error;
use halfway::variant::{Forms, Rate, Variant};
use halfway::Via;

pub use domain::{Domain, Record};

/// What to run.
#[derive(Clone, Debug)]
pub struct Options {
    /// The variants to stress.
    pub variants: Vec<Variant>,
    /// The program whose fragment stage is probed: `blinn_phong` (the default) or `hlsl`
    /// (which takes `canonical` and `stable`).
    pub program: Program,
    /// The records' domain.
    pub domain: Domain,
    /// The reduced-precision reference model the tables show beside the GPU (f32 or f16);
    /// the JSON has all of them.
    pub precision: FloatWidth,
    /// The front end the shaders go through.
    pub via: Via,
    /// The Vulkan device by name (default: lavapipe).
    pub device: Option<String>,
    /// Runs with the validation layer on.
    pub validation: bool,
    /// Also draw the error maps ([`maps`]).
    pub maps: bool,
}

impl Options {
    /// The canonical variant and `stable` on the built-in domain.
    pub fn new(variants: Vec<Variant>) -> Options {
        Options {
            variants,
            program: Program::BlinnPhong,
            domain: Domain::builtin(),
            precision: FloatWidth::F32,
            via: Via::Naga,
            device: None,
            validation: false,
            maps: false,
        }
    }
}

/// The models every record is evaluated in.
pub const MODELS: [&str; 4] = ["gpu", "f64", "f32", "f16"];

/// NaN and Inf counts of one model (a record counts once, NaN before Inf).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Counts {
    /// Records with a NaN.
    pub nan: usize,
    /// Records with an infinity (and no NaN).
    pub inf: usize,
}

/// One region of one variant.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RegionStats {
    /// The region's name.
    pub region: String,
    /// Records in it.
    pub records: usize,
    /// Per model, in the order of [`MODELS`].
    pub counts: [Counts; 4],
    /// Largest 8-bit code difference against the f64 model, per model of [`MODELS`] (the
    /// f64 entry is 0), over the records where both are finite; `None` for none.
    pub max_lsb: [Option<u32>; 4],
    /// Per model of [`MODELS`], what the record with that largest error tests.
    pub worst: [Option<String>; 4],
}

/// Further than this from the f64 model (in 8-bit codes) is a failure: Vulkan allows a
/// float-to-UNORM conversion to round either way, so 1 LSB is within the rules.
pub const TOLERANCE_LSB: u32 = 1;

/// A failure mode (one model; `NaN`, `Inf`, or `off`: finite but more than
/// [`TOLERANCE_LSB`] from a finite f64 result) and the smallest record that shows it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mode {
    /// The model (`gpu`, `f64`, `f32`, `f16`).
    pub model: &'static str,
    /// `NaN`, `Inf` or `off`.
    pub kind: &'static str,
    /// Records that show it.
    pub records: usize,
    /// The smallest of them (the one to paste in a test).
    pub smallest: Record,
}

/// A point of the domain (a `what` label) where some model fails, and what each does there.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Point {
    /// The point's label.
    pub what: String,
    /// Its region.
    pub region: String,
    /// Per model of [`MODELS`] on the smallest record: `NaN`, `Inf`, `off` or `ok`.
    pub outcome: [&'static str; 4],
    /// Per model of [`MODELS`], the 8-bit error against f64 where both are finite.
    pub lsb: [Option<u32>; 4],
    /// The records with this label where some model fails.
    pub records: usize,
    /// The smallest of those records.
    pub smallest: Record,
    /// Per model of [`MODELS`], the RGB on the smallest record.
    pub values: [[f64; 3]; 4],
}

/// Everything about one variant.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct VariantReport {
    /// The variant's name.
    pub variant: String,
    /// Per region.
    pub regions: Vec<RegionStats>,
    /// Over every region.
    pub total: RegionStats,
    /// The failure modes.
    pub modes: Vec<Mode>,
    /// The points where some model fails.
    pub points: Vec<Point>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
/// A whole stress run.
pub struct StressReport {
    /// The device the GPU results come from.
    pub device: String,
    /// The reduced-precision model shown in the tables.
    pub precision: FloatWidth,
    /// Records per variant.
    pub records: usize,
    /// One entry per variant.
    pub variants: Vec<VariantReport>,
    /// The validation layer's messages (with `validation` on).
    pub validation_messages: Vec<String>,
    /// The error maps (with `maps` on); written as PNG, not part of the JSON.
    #[serde(skip)]
    pub maps: Vec<maps::Map>,
}

/// The four models' RGB for one record.
type Outputs = [[f64; 3]; 4];

/// Runs every variant over the domain.
pub fn run(options: &Options) -> Result<StressReport, Error> {
    let records = options.domain.records();
    let mut gpu = Gpu::new(&GpuOptions {
        device: options.device.clone(),
        validation: options.validation,
    })?;
    let mut variants = Vec::new();
    let mut messages = Vec::new();
    let mut pictures = Vec::new();
    for variant in &options.variants {
        variant.defines_only("`stress` and its probes")?;
        if variant.rate == Rate::Gouraud {
            return Err(Error::Request(format!(
                "variant `{variant}` lights per vertex; stress probes the fragment stage, so it takes per-fragment variants only"
            )));
        }
        if options.program == Program::BlinnPhongGouraud {
            return Err(Error::Request(
                "blinn_phong_gouraud lights per vertex; stress probes the fragment stage of blinn_phong or hlsl".into(),
            ));
        }
        // A variant the program does not take (`fp16_safe` for hlsl) is refused before any
        // record, by name.
        variant
            .apply(&Scene {
                program: options.program,
                ..Scene::default()
            })
            .map_err(|e| Error::Request(e.0))?;
        let outputs = evaluate(
            &mut gpu,
            variant,
            options.program,
            &records,
            options.via,
            &mut messages,
        )?;
        variants.push(summarise(variant, &records, &outputs));
        if options.maps {
            pictures.extend(maps::maps(&mut gpu, variant, options.program, options.via)?);
        }
    }
    messages.extend(gpu.take_messages());
    Ok(StressReport {
        device: gpu.name.clone(),
        precision: options.precision,
        records: records.len(),
        variants,
        validation_messages: messages,
        maps: pictures,
    })
}

/// The light and material as the GPU receives them: every number rounded to f32.
fn uploaded(light: &Light, material: &Material) -> (Light, Material) {
    let r = |x: f64| x as f32 as f64;
    let v = |a: [f64; 3]| a.map(r);
    (
        Light {
            position: v(light.position),
            color: v(light.color),
            power: r(light.power),
            specular_power: r(light.specular_power),
        },
        Material {
            ambient: v(material.ambient),
            diffuse: v(material.diffuse),
            specular: v(material.specular),
            shininess: r(material.shininess),
            specular_model: material.specular_model,
            screen_gamma: r(material.screen_gamma),
        },
    )
}

/// The reference for one record of `program`'s fragment stage (`blinn_phong.frag` or
/// `blinn_phong.hlsl`'s `PSMain`) in the variant's forms, in each precision.
pub fn reference(record: &Record, program: Program, forms: &Forms) -> [[f64; 3]; 3] {
    let inputs: ShadingInputs = as_uploaded(&record.inputs);
    let (light, material) = uploaded(&record.light, &record.material);
    if program == Program::Hlsl {
        return [
            shade_hlsl_with::<f64>(&inputs, &light, &material, forms).color,
            shade_hlsl_with::<f32>(&inputs, &light, &material, forms).color,
            shade_hlsl_with::<half::f16>(&inputs, &light, &material, forms).color,
        ];
    }
    [
        shade_fragment_with::<f64>(&inputs, &light, &material, forms).color,
        shade_fragment_with::<f32>(&inputs, &light, &material, forms).color,
        shade_fragment_with::<half::f16>(&inputs, &light, &material, forms).color,
    ]
}

/// Probes the variant on every record (one draw per run of records that share a light and
/// material) and evaluates the reference on each.
pub(crate) fn evaluate(
    gpu: &mut Gpu,
    variant: &Variant,
    program: Program,
    records: &[Record],
    via: Via,
    messages: &mut Vec<String>,
) -> Result<Vec<Outputs>, Error> {
    let mut programs = Programs::new();
    let mut outputs = Vec::with_capacity(records.len());
    let mut start = 0;
    while start < records.len() {
        let first = &records[start];
        let end = start
            + records[start..]
                .iter()
                .take_while(|r| r.light == first.light && r.material == first.material)
                .count();
        let scene = Scene {
            light: first.light.clone(),
            material: first.material.clone(),
            program,
            ..Scene::default()
        };
        // A variant that does not fit a record (`squaring` and shininess 0, say) names it.
        let on_record = |e: halfway::variant::Error| {
            Error::Request(format!("{} (stress record: {})", e.0, first.what))
        };
        let scene = variant.apply(&scene).map_err(on_record)?;
        let defines = variant.defines_for(&scene).map_err(on_record)?;
        let program = compiled(&mut programs, &scene, via, defines)?;
        let inputs: Vec<ShadingInputs> = records[start..end].iter().map(|r| r.inputs).collect();
        let probed = probe(gpu, program, &inputs, &scene)?;
        messages.extend(probed.messages);
        for (record, color) in records[start..end].iter().zip(&probed.colors) {
            // The reference follows the applied scene (a `phong` variant sets the model).
            let applied = Record {
                material: scene.material.clone(),
                ..record.clone()
            };
            let [f64_, f32_, f16_] = reference(&applied, scene.program, &variant.forms);
            let gpu_rgb = [color[0], color[1], color[2]].map(f64::from);
            outputs.push([gpu_rgb, f64_, f32_, f16_]);
        }
        start = end;
    }
    Ok(outputs)
}

/// The compiled programs of one variant, by their defines.
type Programs = Vec<(Vec<(String, String)>, CompiledProgram)>;

/// The program for `defines`, compiled once.
fn compiled<'a>(
    programs: &'a mut Programs,
    scene: &Scene,
    via: Via,
    defines: Vec<(String, String)>,
) -> Result<&'a CompiledProgram, Error> {
    let index = match programs.iter().position(|(d, _)| *d == defines) {
        Some(i) => i,
        None => {
            let program = CompiledProgram::canonical_with(scene.program, via, &defines)?;
            programs.push((defines, program));
            programs.len() - 1
        }
    };
    Ok(&programs[index].1)
}

/// `NaN`, `Inf` or `finite`.
fn classify(rgb: &[f64; 3]) -> &'static str {
    if rgb.iter().any(|x| x.is_nan()) {
        "NaN"
    } else if rgb.iter().any(|x| x.is_infinite()) {
        "Inf"
    } else {
        "finite"
    }
}

/// `NaN`, `Inf`, `off` (more than [`TOLERANCE_LSB`] from a finite f64 result) or `ok`.
fn outcome(out: &Outputs, m: usize) -> &'static str {
    match classify(&out[m]) {
        "finite" if error(out, m).is_some_and(|e| e > TOLERANCE_LSB) => "off",
        "finite" => "ok",
        kind => kind,
    }
}

/// Model `m`'s 8-bit error against the f64 model, where both are finite.
fn error(out: &Outputs, m: usize) -> Option<u32> {
    (classify(&out[m]) == "finite" && classify(&out[1]) == "finite").then(|| lsb(&out[m], &out[1]))
}

/// The largest 8-bit code difference between two finite colours.
fn lsb(a: &[f64; 3], b: &[f64; 3]) -> u32 {
    a.iter()
        .zip(b)
        .map(|(x, y)| u32::from(unorm8(*x).abs_diff(unorm8(*y))))
        .max()
        .unwrap_or(0)
}

fn region_stats(region: &str, items: &[(&Record, &Outputs)]) -> RegionStats {
    let mut counts = [Counts::default(); 4];
    let mut max_lsb = [None; 4];
    let mut worst: [Option<String>; 4] = Default::default();
    for (record, out) in items {
        for (m, rgb) in out.iter().enumerate() {
            match classify(rgb) {
                "NaN" => counts[m].nan += 1,
                "Inf" => counts[m].inf += 1,
                _ => {
                    if let Some(e) = error(out, m) {
                        if max_lsb[m].is_none_or(|x| e > x) {
                            max_lsb[m] = Some(e);
                            worst[m] = (e > 0).then(|| record.what.clone());
                        }
                    }
                }
            }
        }
    }
    RegionStats {
        region: region.into(),
        records: items.len(),
        counts,
        max_lsb,
        worst,
    }
}

/// Keeps `candidate` where it is smaller than `best` (ties: the earlier record).
fn smaller<'a>(best: Option<&'a Record>, candidate: &'a Record) -> &'a Record {
    match best {
        Some(b) if b.size() <= candidate.size() => b,
        _ => candidate,
    }
}

fn summarise(variant: &Variant, records: &[Record], outputs: &[Outputs]) -> VariantReport {
    let items: Vec<(&Record, &Outputs)> = records.iter().zip(outputs).collect();
    let mut region_names: Vec<&str> = Vec::new();
    for r in records {
        if !region_names.contains(&r.region) {
            region_names.push(r.region);
        }
    }
    let regions = region_names
        .iter()
        .map(|name| {
            let of: Vec<_> = items
                .iter()
                .copied()
                .filter(|(r, _)| r.region == *name)
                .collect();
            region_stats(name, &of)
        })
        .collect();

    let mut modes: Vec<Mode> = Vec::new();
    for (m, model) in MODELS.iter().enumerate() {
        for kind in ["NaN", "Inf", "off"] {
            let failing: Vec<&Record> = items
                .iter()
                .filter(|(_, out)| outcome(out, m) == kind)
                .map(|(r, _)| *r)
                .collect();
            let Some(smallest) = failing.iter().fold(None, |best, r| Some(smaller(best, r))) else {
                continue;
            };
            modes.push(Mode {
                model,
                kind,
                records: failing.len(),
                smallest: smallest.clone(),
            });
        }
    }

    let mut points: Vec<Point> = Vec::new();
    for (record, out) in &items {
        if (0..MODELS.len()).all(|m| outcome(out, m) == "ok") {
            continue;
        }
        let point = Point {
            what: record.what.clone(),
            region: record.region.into(),
            outcome: [0, 1, 2, 3].map(|m| outcome(out, m)),
            lsb: [0, 1, 2, 3].map(|m| error(out, m)),
            records: 1,
            smallest: (*record).clone(),
            values: **out,
        };
        match points.iter_mut().find(|p| p.what == record.what) {
            Some(p) => {
                p.records += 1;
                if record.size() < p.smallest.size() {
                    *p = Point {
                        records: p.records,
                        ..point
                    };
                }
            }
            None => points.push(point),
        }
    }

    VariantReport {
        variant: variant.name(),
        regions,
        total: region_stats("all", &items),
        modes,
        points,
    }
}
