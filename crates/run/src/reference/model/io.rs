//! What one evaluation of the lighting takes and gives: the varyings ([`ShadingInputs`]),
//! the uniforms rounded into `R` once (`Uniforms`), and the result with its terms
//! ([`Shade`]). Every shader's transcription shares them.

use serde::{Deserialize, Serialize};

use crate::reference::real::Real;
use crate::reference::vec3::{self, V3};
use crate::scene::{Light, Material, Specular};

/// The fragment shader's varyings, in view space (the eye at the origin, looking down −Z):
/// exactly what `blinn_phong.vert` writes and `blinn_phong.frag` reads (`normalInterp`,
/// `vertPos`), and what `blinn_phong.hlsl`'s `VSMain` writes to `normal` and `viewPos`.
/// `normal_interp` need not be unit length: the fragment shader normalizes it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShadingInputs {
    /// The interpolated normal, as the fragment stage receives it (not renormalized).
    pub normal_interp: [f64; 3],
    /// The interpolated view-space position.
    pub vert_pos: [f64; 3],
}

/// One evaluation of the lighting, with its intermediate terms (widened to `f64`) so that a
/// mismatch can be traced to the term that caused it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Shade {
    /// `lambertian` (GLSL) / `diffuseIntensity` (HLSL): max(N·L, 0).
    pub lambertian: f64,
    /// `specular` (GLSL) / `specularIntensity` (HLSL): the highlight before colour and
    /// falloff; 0 where N·L ≤ 0.
    pub specular: f64,
    /// `colorLinear`: ambient + diffuse + specular, before gamma. May exceed 1.
    pub linear: [f64; 3],
    /// `colorGammaCorrected` / `color`: `pow(colorLinear, 1/screenGamma)`, the RGB the shader
    /// writes (its alpha is 1). Unclamped: an 8-bit attachment clamps it to [0, 1].
    pub color: [f64; 3],
}

/// The uniforms of `blinn_phong.frag` / `blinn_phong_gouraud.vert`, rounded into `R` once, as
/// uploading them to a `float` of that precision does.
pub(super) struct Uniforms<R> {
    pub(super) phong: bool,
    pub(super) light_pos: V3<R>,
    pub(super) light_color: V3<R>,
    pub(super) light_power: R,
    /// HLSL only: `PointLight.specularPower`.
    pub(super) specular_power: R,
    pub(super) ambient: V3<R>,
    pub(super) diffuse: V3<R>,
    pub(super) specular: V3<R>,
    pub(super) shininess: R,
    pub(super) screen_gamma: R,
}

impl<R: Real> Uniforms<R> {
    pub(super) fn new(light: &Light, material: &Material) -> Self {
        Uniforms {
            phong: material.specular_model == Specular::Phong,
            light_pos: vec3::lift(light.position),
            light_color: vec3::lift(light.color),
            light_power: R::from_f64(light.power),
            specular_power: R::from_f64(light.specular_power),
            ambient: vec3::lift(material.ambient),
            diffuse: vec3::lift(material.diffuse),
            specular: vec3::lift(material.specular),
            shininess: R::from_f64(material.shininess),
            screen_gamma: R::from_f64(material.screen_gamma),
        }
    }
}
