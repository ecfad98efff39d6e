//! The canonical shaders' lighting, transcribed operation by operation.
//!
//! Each function of these files follows one shader's source line by line: the same built-ins
//! (`normalize`, `reflect`, `pow`, `max`, `saturate`), the same association of every `*`,
//! `/` and `+` (GLSL and HLSL evaluate left to right), the same branches. That is what makes
//! the generic parameter meaningful: evaluated in `f32` the functions round exactly where a
//! GPU that honours IEEE order rounds, in [`half::f16`] they show what `mediump` costs, and in
//! `f64` they are the truth the other two are measured against. Where a GPU compiler is
//! allowed to differ (reassociating the scalar factors of `diffuseColor * lambertian *
//! lightColor * lightPower / distance`, fusing multiply-adds, approximating `pow`), this code
//! keeps the written order; see [`super::real`] for the rounding rules.
//!
//! Inputs and outputs are `f64`: inputs are rounded into `R` where the shader receives them
//! (uniforms, varyings), results are widened back exactly.
//!
//! One file per shader, beside what they share: `glsl` (`blinn_phong.vert`/`.frag`),
//! `gouraud` (`blinn_phong_gouraud.vert`), `hlsl` (`blinn_phong.hlsl`), `guards` (the GLSL
//! body under `HALFWAY_STABLE`), `forms` (the helpers in each variant's form), `io` (inputs,
//! uniforms, results).

mod forms;
mod glsl;
mod gouraud;
mod guards;
mod hlsl;
mod io;

pub use glsl::{
    shade_fragment, shade_fragment_detail, shade_fragment_linear, shade_fragment_with, vertex_stage,
};
pub use gouraud::{shade_vertex_gouraud, shade_vertex_gouraud_with};
pub use hlsl::{shade_hlsl, shade_hlsl_detail, shade_hlsl_with};
pub use io::{Shade, ShadingInputs};

use serde::{Deserialize, Serialize};

use super::real::Real;
use crate::scene::{Light, Material};

/// `blinn_phong.frag` in `f64` for every record: the truth for probe-mode comparisons, where
/// a runner feeds the shader chosen varyings and reads back its output per record.
pub fn shade_records(
    records: &[ShadingInputs],
    light: &Light,
    material: &Material,
) -> Vec<[f64; 3]> {
    records
        .iter()
        .map(|r| shade_fragment::<f64>(r, light, material))
        .collect()
}

/// `blinn_phong.hlsl`'s `PSMain` in `f64` for every record (see [`shade_records`]).
pub fn shade_records_hlsl(
    records: &[ShadingInputs],
    light: &Light,
    material: &Material,
) -> Vec<[f64; 3]> {
    records
        .iter()
        .map(|r| shade_hlsl::<f64>(r, light, material))
        .collect()
}

/// A float type chosen at run time (e.g. from a CLI flag), for callers that cannot name `R`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FloatWidth {
    /// The truth.
    #[default]
    F64,
    /// `highp` / 32-bit IEEE.
    F32,
    /// `mediump` computed in 16 bits.
    F16,
}

impl FloatWidth {
    /// Every precision, in reporting order.
    pub const ALL: [FloatWidth; 3] = [FloatWidth::F64, FloatWidth::F32, FloatWidth::F16];

    /// The precision's name in reports (`f64`, `f32`, `f16`).
    pub fn name(self) -> &'static str {
        match self {
            FloatWidth::F64 => f64::NAME,
            FloatWidth::F32 => f32::NAME,
            FloatWidth::F16 => half::f16::NAME,
        }
    }

    /// [`shade_fragment`] in this precision.
    pub fn shade_fragment(
        self,
        inputs: &ShadingInputs,
        light: &Light,
        material: &Material,
    ) -> [f64; 3] {
        match self {
            FloatWidth::F64 => shade_fragment::<f64>(inputs, light, material),
            FloatWidth::F32 => shade_fragment::<f32>(inputs, light, material),
            FloatWidth::F16 => shade_fragment::<half::f16>(inputs, light, material),
        }
    }

    /// [`shade_hlsl`] in this precision.
    pub fn shade_hlsl(
        self,
        inputs: &ShadingInputs,
        light: &Light,
        material: &Material,
    ) -> [f64; 3] {
        match self {
            FloatWidth::F64 => shade_hlsl::<f64>(inputs, light, material),
            FloatWidth::F32 => shade_hlsl::<f32>(inputs, light, material),
            FloatWidth::F16 => shade_hlsl::<half::f16>(inputs, light, material),
        }
    }
}

impl std::fmt::Display for FloatWidth {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
