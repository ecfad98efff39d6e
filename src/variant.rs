//! Variants: named, combinable, reproducible choices that change a program's speed or error.
//!
//! One mechanism builds every variant, in two kinds of step, and nothing copies a shader
//! file:
//!
//! - **source forms**: each such choice off the canonical one sets a `HALFWAY_*` define
//!   ([`Variant::defines`]) that chooses a form written once in `shaders/variants/`, which
//!   `variant::forms` writes into the canonical text of both programs that light
//!   ([`crate::shaders::Canonical::with_defines`]; the canonical text itself is plain GLSL
//!   and stays as it is where no form is chosen); or the choice changes the scene the host
//!   feeds the same shaders (the `mode` uniform, the program, the tessellation, the
//!   attachment format);
//! - **module transforms** on the validated module the forms gave, for what a source form
//!   cannot say: the scene specialisation (`specialized`, [`mod@crate::specialize`]) and
//!   explicit `f16` arithmetic (`f16`, `crate::precision::f16`), in that order; and one pass on
//!   the SPIR-V the writer gives (`mediump`: `RelaxedPrecision`, `crate::precision::relaxed`).
//!   `halfway_run::variant_program` applies every kind; the transforms compose with any form.
//!
//! The f64 reference follows each form's arithmetic through [`Forms`]
//! (`halfway_run::reference`); a transform keeps the model (the specialised program computes
//! the same lighting, the `f16` one the same in fewer bits), so its own reference is that of
//! its forms.
//!
//! A variant is written as its choices joined by `+`, one per axis at most, in any order:
//! `phong+exp2+gamma_sqrt`. [`Variant::name`] spells it in axis order, so a name read back
//! is the same variant. `canonical` is the canonical program (every axis at its default).

mod choices;
pub(crate) mod forms;
pub mod gamma_fit;

pub use choices::{Choice, CHOICES};

use serde::Serialize;

/// The specular model (the shaders' `mode` uniform).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Model {
    #[default]
    /// (N·H)^shininess: the canonical model.
    BlinnPhong,
    /// (R·V)^(shininess/4).
    Phong,
    /// (R·V)^α with α fitted so that its lobe best matches (N·H)^shininess
    /// ([`crate::exponent::phong_for_blinn`]; the host uploads 4α as the shininess).
    PhongFitted,
}

/// Where the lighting is evaluated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Rate {
    /// `blinn_phong.vert` + `blinn_phong.frag`.
    #[default]
    PerFragment,
    /// `blinn_phong_gouraud.vert` + `.frag`: lit per vertex, colour interpolated.
    Gouraud,
}

/// How the specular power x^s is computed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpecularPower {
    /// `pow(x, s)`.
    #[default]
    Pow,
    /// `exp2(s * log2(x))`: what `pow` is usually lowered to, written out.
    Exp2,
    /// Schlick's rational approximation `x / (s - s*x + x)` (Graphics Gems IV, 1994).
    Schlick,
    /// `x` squared k times, where the exponent is 2^k: exact arithmetic, no transcendental.
    Squaring,
    /// `x^n` for a whole exponent n by binary powering (squarings, and a multiply per set
    /// bit of n): no transcendental, any whole n from 1 to 65536.
    WholePower,
}

/// How vectors are brought to unit length.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Normalize {
    /// `normalize(v)`.
    #[default]
    Normalize,
    /// `v * inversesqrt(dot(v, v))`.
    InverseSqrt,
    /// The interpolated normal used as it arrives (no renormalisation): per fragment only.
    NoRenormalize,
}

/// How the linear colour becomes the stored one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Gamma {
    /// `pow(c, 1/screenGamma)` into a UNORM attachment.
    #[default]
    Pow,
    /// `sqrt(c)` (gamma 2.0) into a UNORM attachment.
    Sqrt,
    /// `pow(c, 1/2.2)` as a fitted cubic in `c^(1/4)` ([`gamma_fit`]) into a UNORM
    /// attachment: within 0.314 of an 8-bit code.
    Fit,
    /// The linear colour into an sRGB attachment, which encodes on store.
    Srgb,
}

/// The sphere's tessellation (the plane has none to change).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Tessellation {
    /// The scene's own (32 × 64 for the canonical scene).
    #[default]
    Scene,
    /// 16 stacks × 32 slices.
    Coarse,
    /// 64 stacks × 128 slices.
    Fine,
}

impl Tessellation {
    /// (stacks, slices), `None` for the scene's own.
    pub fn grid(self) -> Option<(u32, u32)> {
        match self {
            Tessellation::Scene => None,
            Tessellation::Coarse => Some((16, 32)),
            Tessellation::Fine => Some((64, 128)),
        }
    }
}

/// What the shader does at the points where the canonical code is undefined (GLSL leaves
/// `normalize(0)`, `inversesqrt(0)` and `pow(0, s <= 0)` undefined; f32 overflows past 1.8e19
/// squared).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Robustness {
    /// The canonical code, undefined where GLSL says so.
    #[default]
    Naive,
    /// `HALFWAY_STABLE`: defined everywhere (`shaders/variants/robustness/stable.glsl`).
    Stable,
    /// `HALFWAY_STABLE` with `HALFWAY_FP16_SAFE`: the stable code with floors and bounds
    /// sized for 16-bit floats (no intermediate past 65504, none flushed below 2^-14) and
    /// the highlight from 1 − N·H = |N × H|² / (1 + N·H), so that computing in f16 neither
    /// overflows nor amplifies the cancellation near the highlight by the shininess.
    Fp16Safe,
}

impl Robustness {
    /// Whether the `HALFWAY_STABLE` code runs (both guarded forms share it).
    pub fn is_stable(self) -> bool {
        self != Robustness::Naive
    }
}

/// The float width of the fragment stage's arithmetic.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PrecisionAxis {
    /// 32-bit floats (`highp`), as naga writes every float.
    #[default]
    Highp,
    /// `mediump`: the fragment stage's float results decorated `RelaxedPrecision` in the
    /// SPIR-V (`crate::precision::relaxed`), which a driver may honour or ignore.
    Mediump,
    /// Explicit 16-bit arithmetic: the module transform `crate::precision::f16`; the device
    /// needs `shaderFloat16`.
    F16,
}

/// The arithmetic forms a variant changes, which the reference follows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
pub struct Forms {
    /// How x^s is computed.
    pub specular_power: SpecularPower,
    /// How vectors are normalised.
    pub normalize: Normalize,
    /// How the colour is gamma-encoded.
    pub gamma: Gamma,
    /// What happens where the canonical code is undefined.
    pub robustness: Robustness,
}

/// One variant: a choice on every axis.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
pub struct Variant {
    /// The specular model.
    pub model: Model,
    /// Per fragment or per vertex.
    pub rate: Rate,
    /// The arithmetic forms (the reference follows them).
    pub forms: Forms,
    /// The sphere's tessellation.
    pub tessellation: Tessellation,
    /// A module transform: the fragment stage's float width.
    pub precision: PrecisionAxis,
    /// A module transform: the program specialised to the scene it draws
    /// (`crate::run::specialized`: every uniform the scene sets, less its `dynamic` list).
    pub specialized: bool,
}

/// The name of the variant with every axis at its default.
pub const CANONICAL: &str = "canonical";

/// What `--variants all` benchmarks: the canonical program, each choice alone, and the
/// combinations a user would reach for first.
pub const ALL: &[&str] = &[
    "canonical",
    "phong",
    "gouraud",
    "exp2",
    "schlick",
    "squaring",
    "powi",
    "rsqrt",
    "no_renorm",
    "gamma_sqrt",
    "gamma_fit",
    "srgb",
    "coarse",
    "fine",
    "squaring+gamma_sqrt",
    "squaring+gamma_fit",
    "squaring+no_renorm+gamma_sqrt",
    "schlick+no_renorm+gamma_sqrt",
    "gouraud+squaring+gamma_sqrt",
    "mediump",
    "f16",
    "specialized",
];

/// Why a variant name was refused; the message names what is allowed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct Error(pub String);

fn allowed() -> String {
    let names: Vec<&str> = CHOICES.iter().map(|c| c.name).collect();
    format!(
        "`{CANONICAL}`, or one or more of {} joined by `+` (one per axis; `halfway variants` lists them)",
        names.join(", ")
    )
}

impl Variant {
    /// The canonical program.
    pub fn canonical() -> Variant {
        Variant::default()
    }

    /// Reads `a+b+c`: at most one choice per axis, and only combinations that mean something.
    pub fn parse(text: &str) -> Result<Variant, Error> {
        let text = text.trim();
        if text == CANONICAL {
            return Ok(Variant::canonical());
        }
        let mut variant = Variant::default();
        let mut axes: Vec<(&str, &str)> = Vec::new();
        for token in text.split('+').map(str::trim) {
            let Some(choice) = CHOICES.iter().find(|c| c.name == token) else {
                return Err(Error(format!(
                    "unknown variant `{token}` in `{text}`: expected {}",
                    allowed()
                )));
            };
            if let Some((_, other)) = axes.iter().find(|(axis, _)| *axis == choice.axis) {
                return Err(Error(format!(
                    "`{other}` and `{token}` are both on the {} axis: choose one",
                    choice.axis
                )));
            }
            axes.push((choice.axis, choice.name));
            (choice.apply)(&mut variant);
        }
        variant.check()?;
        Ok(variant)
    }

    /// Rejects combinations that make no sense, independently of the scene and the device.
    pub fn check(&self) -> Result<(), Error> {
        if self.rate == Rate::Gouraud && self.forms.normalize == Normalize::NoRenormalize {
            return Err(Error(
                "`no_renorm` skips the renormalisation of the interpolated normal, which only the per-fragment program has; `gouraud` normalises per vertex: drop one of them".into(),
            ));
        }
        if self.forms.robustness.is_stable() && self.forms.normalize != Normalize::Normalize {
            return Err(Error(format!(
                "`{}` brings its own zero-safe normalisation, which `rsqrt` and `no_renorm` would replace: drop one of them",
                if self.forms.robustness == Robustness::Stable { "stable" } else { "fp16_safe" }
            )));
        }
        if self.rate == Rate::Gouraud && self.precision != PrecisionAxis::Highp {
            return Err(Error(format!(
                "`{}` lowers the precision of the fragment stage's lighting; `gouraud` lights per vertex and its fragment stage only passes the colour on: drop one of them",
                self.passes().join("+")
            )));
        }
        Ok(())
    }

    /// The choices of this variant that are passes on the compiled program rather than
    /// source defines (module transforms, the SPIR-V pass), in the order they run.
    pub fn passes(&self) -> Vec<&'static str> {
        let mut passes = Vec::new();
        if self.specialized {
            passes.push("specialized");
        }
        match self.precision {
            PrecisionAxis::Highp => {}
            PrecisionAxis::Mediump => passes.push("mediump"),
            PrecisionAxis::F16 => passes.push("f16"),
        }
        passes
    }

    /// Refuses a variant with passes where only its source defines are applied (`what`: the
    /// command, which gets one shader's text, not the whole pipeline).
    pub fn defines_only(&self, what: &str) -> Result<(), Error> {
        let passes = self.passes();
        if !passes.is_empty() {
            return Err(Error(format!(
                "`{}` is a pass on the compiled program, not a source define: {what} take the source-define variants only (`halfway render --variant` and `halfway bench` apply every variant)",
                passes.join("+")
            )));
        }
        Ok(())
    }

    /// The name [`Variant::parse`] reads back: the choices in axis order, `canonical` for none.
    pub fn name(&self) -> String {
        let names: Vec<&str> = CHOICES
            .iter()
            .filter(|c| (c.is_set)(self))
            .map(|c| c.name)
            .collect();
        if names.is_empty() {
            CANONICAL.into()
        } else {
            names.join("+")
        }
    }

    /// The defines that choose this variant's forms (`shaders/variants/`) for the canonical
    /// shaders ([`crate::shaders::Canonical::with_defines`] writes them in). `exponent` is the
    /// specular exponent the shader will apply (the scene's shininess, a quarter of it for
    /// Phong): repeated squaring needs it to be 2^k.
    pub fn defines(&self, exponent: f64) -> Result<Vec<(String, String)>, Error> {
        let mut defines = Vec::new();
        let mut set = |name: &str, value: String| defines.push((name.to_owned(), value));
        match self.forms.specular_power {
            SpecularPower::Pow => {}
            SpecularPower::Exp2 => set("HALFWAY_SPEC_EXP2", "1".into()),
            SpecularPower::Schlick => set("HALFWAY_SPEC_SCHLICK", "1".into()),
            SpecularPower::Squaring => {
                set("HALFWAY_SPEC_SQUARINGS", squarings(exponent)?.to_string())
            }
            SpecularPower::WholePower => {
                set("HALFWAY_SPEC_POWI", whole_exponent(exponent)?.to_string())
            }
        }
        match self.forms.normalize {
            Normalize::Normalize => {}
            Normalize::InverseSqrt => set("HALFWAY_NORM_RSQRT", "1".into()),
            Normalize::NoRenormalize => set("HALFWAY_NO_RENORM", "1".into()),
        }
        match self.forms.gamma {
            Gamma::Pow => {}
            Gamma::Sqrt => set("HALFWAY_GAMMA_SQRT", "1".into()),
            Gamma::Fit => set("HALFWAY_GAMMA_FIT", "1".into()),
            Gamma::Srgb => set("HALFWAY_GAMMA_LINEAR", "1".into()),
        }
        if self.forms.robustness.is_stable() {
            set("HALFWAY_STABLE", "1".into());
        }
        if self.forms.robustness == Robustness::Fp16Safe {
            set("HALFWAY_FP16_SAFE", "1".into());
        }
        Ok(defines)
    }

    /// The specular exponent the shaders apply for a material's shininess.
    pub fn exponent(&self, shininess: f64) -> f64 {
        match self.model {
            Model::BlinnPhong => shininess,
            Model::Phong => shininess / 4.0,
            // The fitted exponent where the fit covers the shininess (else the host refuses
            // the variant: `Variant::apply`).
            Model::PhongFitted => crate::exponent::phong_for_blinn(shininess).unwrap_or(f64::NAN),
        }
    }
}

/// The defines that turn `blinn_phong.frag` into the benchmark's floor: the same program
/// writing a constant colour (`shaders/variants/flat.glsl`).
pub fn floor_defines() -> Vec<(String, String)> {
    vec![("HALFWAY_FLAT".into(), "1".into())]
}

/// k with 2^k = exponent, for repeated squaring.
pub fn squarings(exponent: f64) -> Result<u32, Error> {
    let k = exponent.log2().round();
    if exponent >= 1.0 && k <= 16.0 && 2f64.powi(k as i32) == exponent {
        Ok(k as u32)
    } else {
        Err(Error(format!(
            "`squaring` computes x^(2^k) and needs a specular exponent of 1, 2, 4, ... 65536; this scene's is {exponent} (shininess, or shininess/4 for Phong): use `pow`, `exp2` or `schlick`"
        )))
    }
}

/// The exponent as a whole number, for binary powering (`powi`).
pub fn whole_exponent(exponent: f64) -> Result<u32, Error> {
    if (1.0..=65536.0).contains(&exponent) && exponent.fract() == 0.0 {
        Ok(exponent as u32)
    } else {
        Err(Error(format!(
            "`powi` computes x^n for a whole n from 1 to 65536; this scene's specular exponent is {exponent} (shininess, or shininess/4 for Phong): use `pow`, `exp2` or `schlick`"
        )))
    }
}

/// Parses a comma-separated list, or `all` for [`ALL`].
pub fn parse_list(text: &str) -> Result<Vec<Variant>, Error> {
    let names: Vec<&str> = if text.trim() == "all" {
        ALL.to_vec()
    } else {
        text.split(',').map(str::trim).collect()
    };
    let mut variants = Vec::new();
    for name in names {
        let v = Variant::parse(name)?;
        if variants.contains(&v) {
            return Err(Error(format!("variant `{}` is listed twice", v.name())));
        }
        variants.push(v);
    }
    Ok(variants)
}

impl std::fmt::Display for Variant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}
