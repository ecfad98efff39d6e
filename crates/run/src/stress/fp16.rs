//! What 16-bit arithmetic does to each variant, measured on the reference's f16 model
//! (`half::f16`, every operation rounded to f16 as a GPU computing `mediump` in 16 bits
//! would): the canonical scene's largest 8-bit error, and a sweep of the light's distance
//! that finds where f16 first fails. These are the before/after figures of `fp16_safe`; the
//! same functions take any variant's [`Forms`], so a GPU f16 path can be held to them later.

use serde::Serialize;

use crate::compare::unorm8;
use crate::reference::{shade_fragment_with, trace_pixel, ShadingInputs};
use crate::scene::{Light, Material, Scene};
use halfway::variant::Forms;

/// The largest 8-bit code difference between the f16 and the f64 model over the pixels of
/// `scene` that hit the sphere or the plane (the exact varyings of the ray-cast scene), in
/// the variant's forms.
pub fn scene_codes(scene: &Scene, forms: &Forms) -> u32 {
    let mut worst = 0;
    for y in 0..scene.height {
        for x in 0..scene.width {
            let Some((_, inputs)) = trace_pixel(scene, x, y) else {
                continue;
            };
            let truth = shade_fragment_with::<f64>(&inputs, &scene.light, &scene.material, forms);
            let half =
                shade_fragment_with::<half::f16>(&inputs, &scene.light, &scene.material, forms);
            for c in 0..3 {
                let (a, b) = (unorm8(truth.color[c]), unorm8(half.color[c]));
                let off = if half.color[c].is_finite() {
                    u32::from(a.abs_diff(b))
                } else {
                    255
                };
                worst = worst.max(off);
            }
        }
    }
    worst
}

/// A sweep's verdict: within this relative error of f64, the displayed linear colour
/// (min(c, 1), what an 8-bit target can show, per channel), and finite.
pub const SWEEP_TOLERANCE: f64 = 0.02;

/// The light distances a sweep visits: 20 per decade from 1e-4 to 6e4 (f16's largest
/// number is 65504: a light further away cannot even be uploaded).
pub fn sweep_distances() -> Vec<f64> {
    (0..=((6e4f64 / 1e-4).log10() * 20.0).floor() as i32)
        .map(|i| 1e-4 * 10f64.powf(f64::from(i) / 20.0))
        .collect()
}

/// Where f16 fails on the light-distance sweep.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Sweep {
    /// The light's power (`lightPower`).
    pub power: f64,
    /// Coming in from 1: the first (largest) failing distance below 1; `None` where every
    /// distance down to 1e-4 passes.
    pub first_near_failure: Option<f64>,
    /// The first failing distance beyond 1; `None` where every distance to 6e4 passes.
    pub first_far_failure: Option<f64>,
}

/// The record of the sweep at light distance `d`: the shaded point two units in front of
/// the eye facing it (N = +Z), the light at `d` along (0.6, 0, 0.8), no ambient, so the
/// light's own contribution is what is measured.
pub fn sweep_record(d: f64, power: f64) -> (ShadingInputs, Light, Material) {
    let point = [0.0, 0.0, -2.0];
    (
        ShadingInputs {
            normal_interp: [0.0, 0.0, 1.0],
            vert_pos: point,
        },
        Light {
            position: [0.6 * d, 0.0, point[2] + 0.8 * d],
            power,
            ..Light::default()
        },
        Material {
            ambient: [0.0; 3],
            ..Material::default()
        },
    )
}

/// Whether the f16 model passes at light distance `d` (see [`SWEEP_TOLERANCE`]).
pub fn passes(forms: &Forms, d: f64, power: f64) -> bool {
    let (inputs, light, material) = sweep_record(d, power);
    let truth = shade_fragment_with::<f64>(&inputs, &light, &material, forms).linear;
    let half = shade_fragment_with::<half::f16>(&inputs, &light, &material, forms).linear;
    (0..3).all(|c| {
        // Finite first: Rust's `min` would turn a NaN into the 1.
        half[c].is_finite() && {
            let (t, h) = (truth[c].min(1.0), half[c].min(1.0));
            (h - t).abs() <= SWEEP_TOLERANCE * t.abs()
        }
    })
}

/// Sweeps the light's distance (see [`sweep_distances`]) in the variant's forms.
pub fn sweep(forms: &Forms, power: f64) -> Sweep {
    let distances = sweep_distances();
    let first_near_failure = distances
        .iter()
        .rev()
        .filter(|d| **d < 1.0)
        .find(|d| !passes(forms, **d, power))
        .copied();
    let first_far_failure = distances
        .iter()
        .filter(|d| **d > 1.0)
        .find(|d| !passes(forms, **d, power))
        .copied();
    Sweep {
        power,
        first_near_failure,
        first_far_failure,
    }
}

/// The largest absolute error of the f16 model's highlight ((N·H)^s before colour and
/// falloff) against f64's, over N turned from H by 0 … 0.6·√(16/s) rad (the lobe down to
/// about e^-3 of its peak) in 2,000 steps, under the stress domain's light (L = +X, V = +Z).
pub fn lobe_error(forms: &Forms, shininess: f64) -> f64 {
    let light = Light {
        position: [2.0, 0.0, -2.0],
        ..Light::default()
    };
    let material = Material {
        shininess,
        ..Material::default()
    };
    (0..2000)
        .map(|i| {
            let theta = f64::from(i) * 3e-4 * (16.0 / shininess).sqrt();
            let a = std::f64::consts::FRAC_PI_4 + theta;
            let inputs = ShadingInputs {
                normal_interp: [a.sin(), 0.0, a.cos()],
                vert_pos: [0.0, 0.0, -2.0],
            };
            let truth = shade_fragment_with::<f64>(&inputs, &light, &material, forms).specular;
            let half = shade_fragment_with::<half::f16>(&inputs, &light, &material, forms).specular;
            (truth - half).abs()
        })
        .fold(0.0, f64::max)
}
