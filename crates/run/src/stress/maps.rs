//! Error maps: the stress domain's two main planes as pictures, coloured by
//! `crate::compare::heatmap` (black exact, blue 1 LSB … red [`SCALE_LSB`], white beyond,
//! magenta NaN or Inf).
//!
//! - **light**: x is the light distance, 10^-6 … 10^6 log-spaced; y is the angle between N
//!   and L, 0 (top) … 90° (bottom). The point is two units in front of the eye.
//! - **shininess**: x is the shininess, 10^-3 … 10^4 log-spaced (Blinn–Phong); y is the angle
//!   between N and H, 0 (top) … 90° (bottom).
//!
//! Each map is drawn for the GPU (probe mode, f32) and for the reference's f16 model, both
//! against the f64 model in the variant's forms. One probe draw per column (the column's light
//! and material), one record per cell. [`png()`](fn@png) draws a map as a figure that reads without the
//! source (`super::map_figure`: axes with units, a colour bar, the counts per colour).

use crate::compare::{heatmap, Stored};
use crate::image::Image;
use crate::reference::ShadingInputs;
use crate::scene::SceneVariant;
use crate::scene::{Light, Material, Program, Scene};
use crate::vulkan::probe::probe;
use crate::vulkan::Gpu;
use crate::Error;
use halfway::variant::Variant;
use halfway::Via;

use super::domain::Record;

/// Cells per side.
pub const SIZE: u32 = 64;
/// The error (8-bit codes) drawn red; more is white.
pub const SCALE_LSB: u32 = 16;

/// One PNG: `<variant>.<plane>.<model>.png`.
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    /// The map's file name.
    pub name: String,
    /// The variant it shows.
    pub variant: String,
    /// `light` or `shininess`: which plane of inputs.
    pub plane: &'static str,
    /// `gpu` (the probe on `device`) or `f16` (the reference's f16 model).
    pub model: &'static str,
    /// The Vulkan device the GPU cells come from.
    pub device: String,
    /// The heatmap, one pixel per cell: column i is x step i, row j the angle step j.
    pub image: Image<u8>,
}

/// The decades a plane's x axis spans (log10 of its first and last cell), and its unit.
pub(crate) fn x_axis(plane: &str) -> (f64, f64, &'static str) {
    if plane == "light" {
        (
            -6.0,
            6.0,
            "light distance from the shaded point (scene units, log scale)",
        )
    } else {
        (
            -3.0,
            4.0,
            "shininess s of the highlight (N·H)^s (an exponent, no unit; log scale)",
        )
    }
}

/// The angle the y axis shows, in words.
pub(crate) fn y_axis(plane: &str) -> &'static str {
    if plane == "light" {
        "angle between N and L (degrees)"
    } else {
        "angle between N and H (degrees)"
    }
}

fn log_spaced(i: u32, lo: f64, hi: f64) -> f64 {
    10f64.powf(lo + (hi - lo) * f64::from(i) / f64::from(SIZE - 1))
}

/// Cell j's angle, in radians: 0 … 90° over the map's rows.
pub(crate) fn angle(j: u32) -> f64 {
    std::f64::consts::FRAC_PI_2 * f64::from(j) / f64::from(SIZE - 1)
}

/// The records of one plane, column by column (a column shares its light and material).
fn plane(name: &str) -> Vec<Vec<Record>> {
    let point = [0.0, 0.0, -2.0];
    (0..SIZE)
        .map(|i| {
            let (lo, hi, _) = x_axis(name);
            let (light, material) = if name == "light" {
                let d = log_spaced(i, lo, hi);
                // The light along +X from the point; N turns from L toward the viewer.
                let light = Light {
                    position: [d, 0.0, point[2]],
                    ..Light::default()
                };
                (light, Material::default())
            } else {
                let material = Material {
                    shininess: log_spaced(i, lo, hi),
                    ..Material::default()
                };
                // L = +X, V = +Z: H at 45°; N turns from H away from L.
                let light = Light {
                    position: [2.0, 0.0, point[2]],
                    ..Light::default()
                };
                (light, material)
            };
            (0..SIZE)
                .map(|j| {
                    let a = angle(j);
                    let normal = if name == "light" {
                        [a.cos(), 0.0, a.sin()]
                    } else {
                        let b = std::f64::consts::FRAC_PI_4 + a;
                        [b.sin(), 0.0, b.cos()]
                    };
                    Record {
                        region: "map",
                        what: format!("{name} map cell ({i}, {j})"),
                        light: light.clone(),
                        material: material.clone(),
                        inputs: ShadingInputs {
                            normal_interp: normal,
                            vert_pos: point,
                        },
                    }
                })
                .collect()
        })
        .collect()
}

/// The four maps of one variant (light and shininess planes, GPU and f16).
pub fn maps(
    gpu: &mut Gpu,
    variant: &Variant,
    program: Program,
    via: Via,
) -> Result<Vec<Map>, Error> {
    let mut out = Vec::new();
    let mut programs = super::Programs::new();
    for name in ["light", "shininess"] {
        let mut gpu_image = Image::<f32>::new(SIZE, SIZE);
        let mut f16_image = Image::<f32>::new(SIZE, SIZE);
        let mut truth = Image::<f64>::new(SIZE, SIZE);
        for (i, column) in plane(name).iter().enumerate() {
            let scene = variant.apply(&Scene {
                light: column[0].light.clone(),
                material: column[0].material.clone(),
                program,
                ..Scene::default()
            })?;
            let defines = variant.defines_for(&scene)?;
            let program = super::compiled(&mut programs, &scene, via, defines)?;
            let inputs: Vec<ShadingInputs> = column.iter().map(|r| r.inputs).collect();
            let probed = probe(gpu, program, &inputs, &scene)?;
            for (j, (record, color)) in column.iter().zip(&probed.colors).enumerate() {
                let applied = Record {
                    material: scene.material.clone(),
                    ..record.clone()
                };
                let [f64_, _, f16_] = super::reference(&applied, scene.program, &variant.forms);
                let (x, y) = (i as u32, j as u32);
                gpu_image.set(x, y, [color[0], color[1], color[2], 1.0]);
                f16_image.set(x, y, [f16_[0] as f32, f16_[1] as f32, f16_[2] as f32, 1.0]);
                truth.set(x, y, [f64_[0], f64_[1], f64_[2], 1.0]);
            }
        }
        for (model, image) in [("gpu", &gpu_image), ("f16", &f16_image)] {
            out.push(Map {
                name: format!("{}.{name}.{model}.png", variant.name()),
                variant: variant.name(),
                plane: name,
                model,
                device: gpu.name.clone(),
                image: heatmap(Stored::Float32(image), &truth, None, SCALE_LSB),
            });
        }
    }
    Ok(out)
}

/// A map as a PNG figure ([`super::map_figure::WIDTH`] × [`super::map_figure::HEIGHT`]).
pub fn png(map: &Map) -> Result<Vec<u8>, String> {
    super::map_figure::png(map).map_err(|e| format!("{}: {e}", map.name))
}
