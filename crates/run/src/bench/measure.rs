//! The benchmark's run: the device opened and checked, every variant and the floor compiled
//! once, then per size the references on identical inputs, the interleaved timed frames as
//! one batch, and the rows with their metrics.

use crate::scene::SceneVariant;

use super::{
    check, mark_front, recommend, BenchReport, External, Floor, Options, Row, Step, Timing,
};
use crate::accuracy;
use crate::compare::{self, Metrics};
use crate::image::Image;
use crate::program::CompiledProgram;
use crate::scene::{Program, Scene};
use crate::stats;
use crate::vulkan::draw::{self, Draw, Format, Shader, Topology};
use crate::vulkan::render::{scene_inputs, unorm_image};
use crate::vulkan::{self, Gpu, GpuOptions};
use crate::Error;
use halfway::variant::{self, Gamma, Variant};

/// Compiled once, drawn at every size.
struct Candidate {
    name: String,
    /// The forms its reference follows (`None`: the floor, which has no reference).
    variant: Option<Variant>,
    /// Compiled elsewhere ([`super::External`]).
    external: bool,
    scene: Scene,
    program: CompiledProgram,
}

impl Candidate {
    /// Whether the candidate writes linear colour into an sRGB target.
    fn srgb(&self) -> bool {
        self.variant.is_some_and(|v| v.forms.gamma == Gamma::Srgb)
    }
}

fn compile(variant: &Variant, options: &Options) -> Result<Candidate, Error> {
    let scene = variant.apply(&options.scene)?;
    Ok(Candidate {
        name: variant.name(),
        variant: Some(*variant),
        external: false,
        program: crate::variant_program::program(variant, &scene, options.via)?,
        scene,
    })
}

/// An external program: read (so that a bad file is a located error, and its interface map
/// comes from its own module), then drawn with its own words, not naga's rewrite of them.
fn compile_external(external: &External, canonical: &Candidate) -> Result<Candidate, Error> {
    let options = halfway::FrontOptions::new();
    let read = |source: &halfway::Source| -> Result<(halfway::Parsed, Vec<u32>), Error> {
        let parsed = halfway::parse(source, &options)?;
        let words = source
            .bytes
            .chunks_exact(4)
            .map(|w| u32::from_le_bytes([w[0], w[1], w[2], w[3]]))
            .collect();
        Ok((parsed, words))
    };
    let (vertex, vertex_words) = read(&external.vertex)?;
    let (fragment, fragment_words) = read(&external.fragment)?;
    let mut program =
        CompiledProgram::new(&external.name, vertex, fragment, canonical.program.clip)?;
    program.vertex.spirv = vertex_words;
    program.fragment.spirv = fragment_words;
    Ok(Candidate {
        name: external.name.clone(),
        variant: Some(Variant::canonical()),
        external: true,
        scene: canonical.scene.clone(),
        program,
    })
}

/// Counts the steps of a run for a progress bar.
struct Progress<'p> {
    done: u64,
    total: u64,
    report: &'p mut dyn FnMut(Step),
}

impl Progress<'_> {
    fn step(&mut self, label: String) {
        self.done += 1;
        (self.report)(Step {
            done: self.done,
            total: self.total,
            label,
        })
    }
}

/// Runs the benchmark; `progress` hears of every step.
pub fn run(options: &Options, progress: &mut dyn FnMut(Step)) -> Result<BenchReport, Error> {
    let mut gpu = open_gpu(options)?;
    let mut candidates = options
        .variants
        .iter()
        .map(|v| compile(v, options))
        .collect::<Result<Vec<_>, _>>()?;
    let canonical = compile(&Variant::canonical(), options)?;
    for external in &options.external {
        candidates.push(compile_external(external, &canonical)?);
    }
    candidates.push(Candidate {
        name: "floor".into(),
        variant: None,
        external: false,
        scene: canonical.scene.clone(),
        program: CompiledProgram::canonical_with(
            Program::BlinnPhong,
            options.via,
            &variant::floor_defines(),
        )?,
    });
    let per_size =
        (options.variants.len() + options.external.len()) as u64 + 1 + options.frames as u64;
    let mut progress = Progress {
        done: 0,
        total: per_size * options.sizes.len() as u64,
        report: progress,
    };
    let mut report = BenchReport {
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
        measure_size(
            &mut gpu,
            options,
            &candidates,
            &canonical,
            size,
            &mut progress,
            &mut report,
        )?;
    }
    Ok(report)
}

/// The device the options name, refused where it cannot run them: the options checked
/// against its limits, `f16` variants against its 16-bit support, and timestamp queries
/// on its graphics queue, which the timings are made of.
fn open_gpu(options: &Options) -> Result<Gpu, Error> {
    let gpu = Gpu::new(&GpuOptions {
        device: options.device.clone(),
        validation: options.validation,
    })?;
    check(options, gpu.max_framebuffer)?;
    if let Some(v) = options
        .variants
        .iter()
        .find(|v| v.precision == variant::PrecisionAxis::F16 && !gpu.float16)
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
    Ok(gpu)
}

/// One size: the references, the timed frames, and the size's rows, floor, front and
/// recommendations added to `report`.
fn measure_size(
    gpu: &mut Gpu,
    options: &Options,
    candidates: &[Candidate],
    canonical: &Candidate,
    size: u32,
    progress: &mut Progress<'_>,
    report: &mut BenchReport,
) -> Result<(), Error> {
    let sized = |scene: &Scene| Scene {
        width: size,
        height: size,
        ..scene.clone()
    };
    // The references, on identical inputs, before the batch takes the GPU.
    let canon_scene = sized(&canonical.scene);
    let canon = accuracy::identical_inputs_reference(
        gpu,
        &canonical.program,
        canon_scene.program,
        &Default::default(),
        options.via,
        &canon_scene,
    )?;
    // What the canonical program itself draws (the image a user would swap away from).
    let canon_render = vulkan::render(gpu, &canonical.program, &canon_scene, false)?;
    report.messages.extend(canon_render.messages);
    progress.step(format!("{size} px, canonical reference"));
    let mut references = Vec::new();
    for c in candidates.iter().filter(|c| c.variant.is_some()) {
        let scene = sized(&c.scene);
        let forms = c.variant.map(|v| v.forms).unwrap_or_default();
        references.push(accuracy::identical_inputs_reference(
            gpu,
            &c.program,
            scene.program,
            &forms,
            options.via,
            &scene,
        )?);
        progress.step(format!("{size} px, {} reference", c.name));
    }
    report.messages.extend(gpu.take_messages());

    let scenes: Vec<Scene> = candidates.iter().map(|c| sized(&c.scene)).collect();
    let timed = time_frames(gpu, options, candidates, &scenes, size, progress)?;
    report.messages.extend(gpu.take_messages());

    let n = timed.images.len();
    let floor_median = stats::median(&timed.times[n - 1]).unwrap_or(f64::NAN);
    report.floor.push(Floor {
        size,
        timing: timed.timing(n - 1, floor_median),
    });
    let first = report.rows.len();
    for (i, (c, own)) in candidates.iter().zip(&references).enumerate() {
        let image = &timed.images[i];
        // The timed targets are 8-bit, which hold no NaN or Inf: one float draw counts them.
        let frame = vulkan::render(gpu, &c.program, &scenes[i], false)?;
        report.messages.extend(frame.messages);
        report.rows.push(Row {
            variant: c.name.clone(),
            size,
            timing: timed.timing(i, floor_median),
            own: own_metrics(image, own, c.srgb()),
            canonical: canonical_metrics(image, &canon, own),
            canonical_render_lsb: compare::max_lsb(image, &canon_render.unorm),
            float: compare::compare_f32(&frame.float, &own.reference, Some(&own.covered)),
            coverage_mismatch: own.coverage_mismatch,
            pareto: false,
            external: c.external,
        });
    }
    mark_front(&mut report.rows[first..]);
    report
        .recommendations
        .extend(recommend(&report.rows[first..], size));
    Ok(())
}

/// What the batch measured, per candidate in order (the floor last).
struct Timed {
    /// GPU milliseconds of each timed frame.
    times: Vec<Vec<f64>>,
    /// The image the last frame left.
    images: Vec<Image<u8>>,
    /// Host milliseconds of the pipeline's creation.
    pipeline_ms: Vec<f64>,
}

impl Timed {
    /// Candidate `i`'s timing, its ratio over the floor's median `floor`.
    fn timing(&self, i: usize, floor: f64) -> Timing {
        let t = &self.times[i];
        let median = stats::median(t).unwrap_or(f64::NAN);
        Timing {
            pipeline_ms: self.pipeline_ms[i],
            median_ms: median,
            q1_ms: stats::quantile(t, 0.25).unwrap_or(f64::NAN),
            q3_ms: stats::quantile(t, 0.75).unwrap_or(f64::NAN),
            frames: t.len() as u32,
            ratio: median / floor,
        }
    }
}

/// Every candidate drawn at `size` as one batch: `warmup` untimed rounds, then `frames`
/// timed ones interleaved.
fn time_frames(
    gpu: &mut Gpu,
    options: &Options,
    candidates: &[Candidate],
    scenes: &[Scene],
    size: u32,
    progress: &mut Progress<'_>,
) -> Result<Timed, Error> {
    let inputs = candidates
        .iter()
        .zip(scenes)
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
        .zip(scenes)
        .map(|(c, s)| {
            let format = if c.srgb() {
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
    let mut batch = draw::prepare(gpu, &draws)?;
    let times = batch.interleaved(options.warmup, options.frames, |frame| {
        progress.step(format!("{size} px, frame {}", frame + 1))
    })?;
    let mut images = Vec::new();
    let mut pipeline_ms = Vec::new();
    for i in 0..draws.len() {
        let bytes = batch.targets(i)?;
        images.push(unorm_image(&bytes[0], size, size));
        pipeline_ms.push(batch.pipeline_ms(i));
    }
    Ok(Timed {
        times,
        images,
        pipeline_ms,
    })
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
