//! A GPU render against the f64 reference, two ways:
//!
//! - **identical inputs**: a capture pass records, per pixel, the varyings the program's
//!   fragment stage received (same vertex shader, same rasterization); the reference shades
//!   exactly those values in f64, so the difference is the shading arithmetic alone.
//!   Gouraud shading lights vertices, not pixels: there the capture of `blinn_phong.vert`
//!   (the same `gl_Position` arithmetic, checked pixel by pixel through `gl_PrimitiveID`)
//!   gives each pixel's triangle and its interpolated view-space position, from which the
//!   perspective-correct barycentric weights follow; the reference lights the triangle's
//!   three vertices in f64 and interpolates the colours with those weights.
//! - **analytic**: the whole pipeline (tessellation, rasterization, interpolation, shading)
//!   against the exact sphere and plane ray-cast per pixel centre, away from silhouettes.

use serde::Serialize;

use super::program::CompiledProgram;
use super::uniforms::Stream;
use super::vulkan::{self, Capture, Frame, Gpu};
use super::{Error, RenderStats};
use crate::compare::{self, Metrics};
use crate::image::Image;
use crate::reference::{self, AnalyticRender, ShadingInputs};
use crate::scene::math;
use crate::scene::mesh::{scene_mesh, Mesh};
use crate::scene::{Program, Scene};
use halfway::variant::{Forms, Gamma};
use halfway::Via;

/// The result of [`measure`].
#[derive(Clone, Debug, Serialize)]
pub struct Accuracy {
    /// The program measured.
    pub program: String,
    /// The device it ran on.
    pub device: String,
    /// The UNORM8 render against the reference on identical inputs (covered pixels).
    pub identical: Metrics,
    /// The RGBA32F render against the same, unquantized.
    pub identical_f32: Metrics,
    /// The UNORM8 render against the analytic truth, covered pixels at least one pixel from
    /// any silhouette.
    pub analytic: Metrics,
    /// Pixels the capture covered (where the identical-inputs comparison looks).
    pub covered_pixels: u64,
    /// Gouraud only: pixels where the capture's and the program's rasterizations disagree on
    /// the triangle; left out of the comparison. 0 for the other programs by construction.
    pub coverage_mismatch: u64,
    /// The program's draw timings.
    pub render: RenderStats,
    /// The capture draw's timings.
    pub capture: RenderStats,
    /// Every validation message of the renders and captures.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub messages: Vec<String>,
}

/// Everything [`measure`] computed, for callers that want the images too.
#[derive(Clone, Debug)]
pub struct Measured {
    /// The figures.
    pub accuracy: Accuracy,
    /// The program's render.
    pub frame: Frame,
    /// The f64 reference on identical inputs (background outside `covered`).
    pub reference: Image<f64>,
    /// The pixels the identical-inputs comparison covers.
    pub covered: Vec<bool>,
    /// The ray-cast truth.
    pub analytic: AnalyticRender,
}

/// Renders `scene` with `program` (whose shading model is `model`) and compares it with the
/// reference. `via` is the compile path the program came through, which a Gouraud capture
/// needs for its stand-in vertex shader.
pub fn measure(
    gpu: &mut Gpu,
    program: &CompiledProgram,
    model: Program,
    via: Via,
    scene: &Scene,
) -> Result<Measured, Error> {
    measure_with(gpu, program, model, &Forms::default(), via, scene)
}

/// [`measure`] for a program built with the arithmetic `forms` of a variant
/// (`halfway::variant`): the reference follows the same forms, and an sRGB-gamma program is
/// compared through the sRGB attachment it is meant for.
pub fn measure_with(
    gpu: &mut Gpu,
    program: &CompiledProgram,
    model: Program,
    forms: &Forms,
    via: Via,
    scene: &Scene,
) -> Result<Measured, Error> {
    let scene = Scene {
        program: model,
        ..scene.clone()
    };
    let srgb = forms.gamma == Gamma::Srgb;
    let frame = vulkan::render(gpu, program, &scene, srgb)?;
    let mut messages = frame.messages.clone();
    let inputs = identical_inputs_reference(gpu, program, model, forms, via, &scene)?;
    messages.extend(inputs.messages);
    let (reference, covered) = (inputs.reference, inputs.covered);
    let identical = match &frame.srgb {
        Some(stored) => compare::compare_srgb8(stored, &reference, Some(&covered)),
        None => compare::compare_unorm8(&frame.unorm, &reference, Some(&covered)),
    };
    let identical_f32 = compare::compare_f32(&frame.float, &reference, Some(&covered));
    let analytic = reference::render_analytic_forms(&scene, forms);
    let interior = AnalyticRender::and(&analytic.covered, &analytic.interior_mask(1));
    let analytic_metrics = compare::compare_unorm8(&frame.unorm, &analytic.image, Some(&interior));
    let accuracy = Accuracy {
        program: program.name.clone(),
        device: gpu.name.clone(),
        identical,
        identical_f32,
        analytic: analytic_metrics,
        covered_pixels: covered.iter().filter(|c| **c).count() as u64,
        coverage_mismatch: inputs.coverage_mismatch,
        render: frame.stats,
        capture: inputs.capture,
        messages,
    };
    Ok(Measured {
        accuracy,
        frame,
        reference,
        covered,
        analytic,
    })
}

/// The f64 reference of a program on the inputs its fragment stage receives.
#[derive(Clone, Debug)]
pub struct IdenticalInputs {
    /// The reference image (background outside `covered`); for an sRGB-gamma program the
    /// linear colour, which the sRGB comparison encodes.
    pub reference: Image<f64>,
    /// The pixels the capture covered.
    pub covered: Vec<bool>,
    /// Gouraud only: pixels left out because two rasterizations disagree (see [`Accuracy`]).
    pub coverage_mismatch: u64,
    /// The capture draw's timings.
    pub capture: RenderStats,
    /// Validation messages of the capture.
    pub messages: Vec<String>,
}

/// Captures what `program`'s fragment stage receives on `scene` and shades it in f64 with
/// `model` and `forms`. `via` is the compile path, which a Gouraud capture needs for its
/// stand-in vertex shader.
pub fn identical_inputs_reference(
    gpu: &mut Gpu,
    program: &CompiledProgram,
    model: Program,
    forms: &Forms,
    via: Via,
    scene: &Scene,
) -> Result<IdenticalInputs, Error> {
    let varyings = &program.fragment.interface().varyings;
    match model {
        Program::BlinnPhong | Program::Hlsl => {
            let cap = vulkan::capture(gpu, &program.vertex, varyings, scene, program.clip)?;
            let (reference, covered) = shade_capture_with(&cap, scene, model, forms)?;
            Ok(IdenticalInputs {
                reference,
                covered,
                coverage_mismatch: 0,
                capture: cap.stats,
                messages: cap.messages,
            })
        }
        Program::BlinnPhongGouraud => {
            let stand_in = CompiledProgram::canonical(Program::BlinnPhong, via)?;
            let own = vulkan::capture(gpu, &program.vertex, varyings, scene, program.clip)?;
            let cap = vulkan::capture(
                gpu,
                &stand_in.vertex,
                &stand_in.fragment.interface().varyings,
                scene,
                stand_in.clip,
            )?;
            let messages = own.messages.iter().chain(&cap.messages).cloned().collect();
            let mismatch = own
                .primitive
                .iter()
                .zip(&cap.primitive)
                .filter(|(a, b)| a != b)
                .count() as u64;
            let (reference, mut covered) = gouraud_reference_with(&cap, scene, forms)?;
            for (c, (a, b)) in covered
                .iter_mut()
                .zip(own.primitive.iter().zip(&cap.primitive))
            {
                *c &= a == b;
            }
            Ok(IdenticalInputs {
                reference,
                covered,
                coverage_mismatch: mismatch,
                capture: cap.stats,
                messages,
            })
        }
    }
}

/// The reference for a per-fragment program, shaded at each covered pixel's captured
/// varyings.
pub fn shade_capture(
    cap: &Capture,
    scene: &Scene,
    model: Program,
) -> Result<(Image<f64>, Vec<bool>), Error> {
    shade_capture_with(cap, scene, model, &Forms::default())
}

/// [`shade_capture`] with a variant's arithmetic forms (the HLSL program takes only the
/// stable one).
pub fn shade_capture_with(
    cap: &Capture,
    scene: &Scene,
    model: Program,
    forms: &Forms,
) -> Result<(Image<f64>, Vec<bool>), Error> {
    shade_capture_in::<f64>(cap, scene, model, forms)
}

/// [`shade_capture_with`] with the model evaluated in `R` (`f32`, `half::f16`): what a GPU
/// computing in that precision in source order gives, to tell which one a driver computes in.
pub fn shade_capture_in<R: reference::Real>(
    cap: &Capture,
    scene: &Scene,
    model: Program,
    forms: &Forms,
) -> Result<(Image<f64>, Vec<bool>), Error> {
    let normals = cap
        .stream(Stream::Normal)
        .ok_or_else(|| Error::Interface("the fragment shader reads no normal".into()))?;
    let positions = cap
        .stream(Stream::Position)
        .ok_or_else(|| Error::Interface("the fragment shader reads no position".into()))?;
    let mut image = background(scene);
    let covered: Vec<bool> = cap.primitive.iter().map(Option::is_some).collect();
    for (i, px) in image.pixels.iter_mut().enumerate() {
        if !covered[i] {
            continue;
        }
        let inputs = ShadingInputs {
            normal_interp: widen(normals.pixels[i]),
            vert_pos: widen(positions.pixels[i]),
        };
        let rgb = match model {
            Program::Hlsl => {
                reference::shade_hlsl_with::<R>(&inputs, &scene.light, &scene.material, forms).color
            }
            _ => {
                reference::shade_fragment_with::<R>(&inputs, &scene.light, &scene.material, forms)
                    .color
            }
        };
        *px = [rgb[0], rgb[1], rgb[2], 1.0];
    }
    Ok((image, covered))
}

/// The Gouraud reference: per covered pixel, the triangle's three vertex colours in f64,
/// interpolated with the barycentric weights that reproduce the captured view position.
pub fn gouraud_reference(cap: &Capture, scene: &Scene) -> Result<(Image<f64>, Vec<bool>), Error> {
    gouraud_reference_with(cap, scene, &Forms::default())
}

/// [`gouraud_reference`] with a variant's arithmetic forms.
pub fn gouraud_reference_with(
    cap: &Capture,
    scene: &Scene,
    forms: &Forms,
) -> Result<(Image<f64>, Vec<bool>), Error> {
    let positions = cap
        .stream(Stream::Position)
        .ok_or_else(|| Error::Interface("the capture holds no position".into()))?;
    let mesh = scene_mesh(scene);
    let view = scene.view();
    let normal_mat = math::normal_matrix(&view);
    let vertex = |i: u32| -> ([f64; 3], [f64; 3]) {
        let (p, n) = (
            mesh.positions[i as usize].map(f64::from),
            mesh.normals[i as usize].map(f64::from),
        );
        let at = reference::vertex_stage::<f64>(p, n, &view, &normal_mat).vert_pos;
        let color = reference::shade_vertex_gouraud_with::<f64>(
            p,
            n,
            &view,
            &normal_mat,
            &scene.light,
            &scene.material,
            forms,
        );
        (at, color)
    };
    let mut image = background(scene);
    let mut covered = vec![false; image.pixels.len()];
    for (i, px) in image.pixels.iter_mut().enumerate() {
        let Some(prim) = cap.primitive[i] else {
            continue;
        };
        let Some(tri) = triangle(&mesh, prim) else {
            continue;
        };
        let [(p0, c0), (p1, c1), (p2, c2)] = tri.map(vertex);
        let Some((b1, b2)) = barycentric(widen(positions.pixels[i]), p0, p1, p2) else {
            continue;
        };
        let b0 = 1.0 - b1 - b2;
        let rgb: [f64; 3] = std::array::from_fn(|k| b0 * c0[k] + b1 * c1[k] + b2 * c2[k]);
        *px = [rgb[0], rgb[1], rgb[2], 1.0];
        covered[i] = true;
    }
    Ok((image, covered))
}

fn triangle(mesh: &Mesh, prim: u32) -> Option<[u32; 3]> {
    let at = prim as usize * 3;
    Some([
        *mesh.indices.get(at)?,
        *mesh.indices.get(at + 1)?,
        *mesh.indices.get(at + 2)?,
    ])
}

/// (b1, b2) with q ≈ p0 + b1 (p1 − p0) + b2 (p2 − p0), least squares (q lies in the plane up
/// to f32 rounding). `None` for a degenerate triangle.
fn barycentric(q: [f64; 3], p0: [f64; 3], p1: [f64; 3], p2: [f64; 3]) -> Option<(f64, f64)> {
    let (e1, e2, d) = (math::sub(p1, p0), math::sub(p2, p0), math::sub(q, p0));
    let (a, b, c) = (math::dot(e1, e1), math::dot(e1, e2), math::dot(e2, e2));
    let (r1, r2) = (math::dot(d, e1), math::dot(d, e2));
    let det = a * c - b * b;
    if det.abs() <= f64::EPSILON * a * c {
        return None;
    }
    Some(((c * r1 - b * r2) / det, (a * r2 - b * r1) / det))
}

fn widen(p: [f32; 4]) -> [f64; 3] {
    [p[0] as f64, p[1] as f64, p[2] as f64]
}

fn background(scene: &Scene) -> Image<f64> {
    Image {
        width: scene.width,
        height: scene.height,
        pixels: vec![scene.background; scene.width as usize * scene.height as usize],
    }
}
