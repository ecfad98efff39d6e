//! Every choice a variant name may contain: its token, its axis, what it does, and how it sets
//! and recognises itself on a [`Variant`]. The table is the one list of choices: parsing,
//! naming, `halfway variants` and the tuner's search all read it.

use super::{
    Gamma, Model, Normalize, PrecisionAxis, Rate, Robustness, SpecularPower, Tessellation, Variant,
};

/// One choice a variant name may contain.
#[derive(Clone, Copy, Debug)]
pub struct Choice {
    /// The token in a variant name.
    pub name: &'static str,
    /// The axis it belongs to.
    pub axis: &'static str,
    /// What the choice does, for `halfway variants`.
    pub about: &'static str,
    pub(super) apply: fn(&mut Variant),
    pub(super) is_set: fn(&Variant) -> bool,
}

/// Every choice off the canonical one, in axis order (the order [`Variant::name`] spells).
pub const CHOICES: &[Choice] = &[
    Choice {
        name: "phong",
        axis: "shading",
        about: "Phong's (R·V)^(shininess/4) in place of Blinn–Phong's (N·H)^shininess",
        apply: |v| v.model = Model::Phong,
        is_set: |v| v.model == Model::Phong,
    },
    Choice {
        name: "phong_fit",
        axis: "shading",
        about: "Phong with the exponent fitted to the Blinn–Phong lobe (4α + 1.3137 + 1.0428/α = shininess) in place of shininess/4",
        apply: |v| v.model = Model::PhongFitted,
        is_set: |v| v.model == Model::PhongFitted,
    },
    Choice {
        name: "gouraud",
        axis: "rate",
        about: "lit per vertex, colour interpolated (blinn_phong_gouraud)",
        apply: |v| v.rate = Rate::Gouraud,
        is_set: |v| v.rate == Rate::Gouraud,
    },
    Choice {
        name: "exp2",
        axis: "specular power",
        about: "exp2(s * log2(x)) in place of pow(x, s)",
        apply: |v| v.forms.specular_power = SpecularPower::Exp2,
        is_set: |v| v.forms.specular_power == SpecularPower::Exp2,
    },
    Choice {
        name: "schlick",
        axis: "specular power",
        about: "Schlick's rational approximation x / (s - s*x + x)",
        apply: |v| v.forms.specular_power = SpecularPower::Schlick,
        is_set: |v| v.forms.specular_power == SpecularPower::Schlick,
    },
    Choice {
        name: "squaring",
        axis: "specular power",
        about: "repeated squaring; needs an exponent 2^k (shininess 16: 4 squarings)",
        apply: |v| v.forms.specular_power = SpecularPower::Squaring,
        is_set: |v| v.forms.specular_power == SpecularPower::Squaring,
    },
    Choice {
        name: "powi",
        about: "x^n by squaring and multiplying (binary powering); needs a whole exponent 1..=65536 (shininess 20: 4 squarings and 2 multiplies)",
        axis: "specular power",
        apply: |v| v.forms.specular_power = SpecularPower::WholePower,
        is_set: |v| v.forms.specular_power == SpecularPower::WholePower,
    },
    Choice {
        name: "rsqrt",
        axis: "normalisation",
        about: "v * inversesqrt(dot(v, v)) in place of normalize(v)",
        apply: |v| v.forms.normalize = Normalize::InverseSqrt,
        is_set: |v| v.forms.normalize == Normalize::InverseSqrt,
    },
    Choice {
        name: "no_renorm",
        axis: "normalisation",
        about: "the interpolated normal used unnormalised (per fragment only)",
        apply: |v| v.forms.normalize = Normalize::NoRenormalize,
        is_set: |v| v.forms.normalize == Normalize::NoRenormalize,
    },
    Choice {
        name: "gamma_sqrt",
        axis: "gamma",
        about: "sqrt(c) (gamma 2.0) in place of pow(c, 1/2.2)",
        apply: |v| v.forms.gamma = Gamma::Sqrt,
        is_set: |v| v.forms.gamma == Gamma::Sqrt,
    },
    Choice {
        name: "gamma_fit",
        axis: "gamma",
        about: "pow(c, 1/2.2) as a fitted cubic in sqrt(sqrt(c)): within 0.314 of an 8-bit code on all of [0, 1]; needs screenGamma 2.2",
        apply: |v| v.forms.gamma = Gamma::Fit,
        is_set: |v| v.forms.gamma == Gamma::Fit,
    },
    Choice {
        name: "srgb",
        axis: "gamma",
        about: "linear colour into an sRGB attachment, which encodes on store",
        apply: |v| v.forms.gamma = Gamma::Srgb,
        is_set: |v| v.forms.gamma == Gamma::Srgb,
    },
    Choice {
        name: "coarse",
        axis: "tessellation",
        about: "sphere of 16 x 32 in place of the scene's (32 x 64)",
        apply: |v| v.tessellation = Tessellation::Coarse,
        is_set: |v| v.tessellation == Tessellation::Coarse,
    },
    Choice {
        name: "fine",
        axis: "tessellation",
        about: "sphere of 64 x 128 in place of the scene's (32 x 64)",
        apply: |v| v.tessellation = Tessellation::Fine,
        is_set: |v| v.tessellation == Tessellation::Fine,
    },
    Choice {
        name: "stable",
        axis: "robustness",
        about: "defined everywhere: zero-safe scaled normalisation, guarded pow, clamped falloff and radiance",
        apply: |v| v.forms.robustness = Robustness::Stable,
        is_set: |v| v.forms.robustness == Robustness::Stable,
    },
    Choice {
        name: "fp16_safe",
        axis: "robustness",
        about: "stable, sized for 16-bit floats: nothing past 65504 or below 2^-14, the highlight from |N x H|^2 / (1 + N·H)",
        apply: |v| v.forms.robustness = Robustness::Fp16Safe,
        is_set: |v| v.forms.robustness == Robustness::Fp16Safe,
    },
    Choice {
        name: "mediump",
        axis: "precision",
        about: "the fragment stage's float results decorated RelaxedPrecision in the SPIR-V, as glslang writes mediump (a pass after the SPIR-V writer)",
        apply: |v| v.precision = PrecisionAxis::Mediump,
        is_set: |v| v.precision == PrecisionAxis::Mediump,
    },
    Choice {
        name: "f16",
        axis: "precision",
        about: "the fragment stage's arithmetic in explicit 16-bit floats (a module transform; the device needs shaderFloat16)",
        apply: |v| v.precision = PrecisionAxis::F16,
        is_set: |v| v.precision == PrecisionAxis::F16,
    },
    Choice {
        name: "specialized",
        axis: "specialisation",
        about: "the program specialised to the scene: its uniforms folded into constants, dead code and unread inputs gone (a module transform)",
        apply: |v| v.specialized = true,
        is_set: |v| v.specialized,
    },
];
