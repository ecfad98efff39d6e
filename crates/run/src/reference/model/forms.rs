//! The shaders' helper functions in every form a variant picks: `unit` (`normalize`,
//! `HALFWAY_NORM_RSQRT`'s inverse square root, `HALFWAY_STABLE`'s `safeUnit`), the
//! specular power (`pow`, `exp2`, Schlick, squarings), and the guarded forms'
//! `GUARDED_POWER`, `INVERSE_LENGTH`, `halfLobe` and `SAFE_*` bounds, and `ENCODE_GAMMA`.

use crate::reference::real::Real;
use crate::reference::vec3::{self, V3};
use halfway::variant::{gamma_fit, Forms, Gamma, Normalize, Robustness, SpecularPower};

/// The shaders' `SAFE_*` floors and bounds (`HALFWAY_STABLE`, sized for f16 with
/// `HALFWAY_FP16_SAFE`).
pub(super) struct Safe<R> {
    pub(super) tiny: R,
    pub(super) half_floor: R,
    /// `SAFE_BOUND`, `SAFE_CLAMP`, `SAFE_PAIR`, `SAFE_FACTOR`: `None` where the code leaves
    /// the value (f32 bounds the colours' products, f16 the colours as well).
    pub(super) color: Option<R>,
    pub(super) clamp: Option<R>,
    pub(super) pair: Option<R>,
    pub(super) factor: Option<R>,
}

impl<R: Real> Safe<R> {
    pub(super) fn new(robustness: Robustness) -> Safe<R> {
        let r = R::from_f64;
        if robustness == Robustness::Fp16Safe {
            let tiny = r(2f64.powi(-14));
            Safe {
                tiny,
                half_floor: tiny,
                color: Some(r(255.0)),
                clamp: Some(r(65504.0)),
                pair: Some(r(255.0)),
                factor: Some(r(85.0)),
            }
        } else {
            Safe {
                // `2.3509887e-38`, 2^-125, as the shader's literal rounds.
                tiny: r(f64::from(2.350_988_7e-38_f32)),
                half_floor: r(f64::from(1e-30_f32)),
                color: None,
                clamp: None,
                pair: Some(r(65504.0)),
                factor: None,
            }
        }
    }
}

/// `min(x, bound)` where the shader clamps, `x` where it does not.
pub(super) fn bounded<R: Real>(x: R, bound: Option<R>) -> R {
    bound.map_or(x, |b| x.min(b))
}

/// The shaders' `GUARDED_POWER(x, s)`: x^0 is 1, the base at most 1; 0^s is 0 as pow,
/// Schlick's form and the squarings give it, and by a test of x only for exp2(s · log2 x).
pub(super) fn guarded_power<R: Real>(x: R, s: R, forms: &Forms) -> R {
    if s > R::zero() {
        if x > R::zero() || !matches!(forms.specular_power, SpecularPower::Exp2) {
            specular_power(x.min(R::one()), s, forms)
        } else {
            R::zero()
        }
    } else {
        R::one()
    }
}

/// The GLSL shaders' `INVERSE_LENGTH(q)`, 1 / √q for a length² q: f32 floors q at 2^-126
/// (a zero vector stays zero without a comparison); `HALFWAY_FP16_SAFE` gives 0 at or below
/// the largest f32 subnormal, which f16 rounds to 0.
pub(super) fn inverse_length<R: Real>(q: R, robustness: Robustness) -> R {
    if robustness == Robustness::Fp16Safe {
        if q > largest_subnormal() {
            q.inverse_sqrt()
        } else {
            R::zero()
        }
    } else {
        q.max(smallest_normal()).inverse_sqrt()
    }
}

/// `HALFWAY_FP16_SAFE`'s `halfLobe(n, h, s)`: (N·H)^s from t = 1 − N·H = |N × H|² / (1 + N·H)
/// (Filament's half-precision lobe), never forming N·H again; in the variant's specular form.
pub(super) fn half_lobe<R: Real>(n: V3<R>, h: V3<R>, s: R, forms: &Forms) -> R {
    // `!(s > 0.0)`, `!(nh > 0.0)`: a NaN takes the guarded value, as in GUARDED_POWER.
    let positive = |x: R| x.partial_cmp(&R::zero()) == Some(std::cmp::Ordering::Greater);
    if !positive(s) {
        return R::one();
    }
    let nh = vec3::dot(n, h);
    if !positive(nh) {
        return R::zero();
    }
    let c = vec3::cross(n, h);
    let t = (vec3::dot(c, c) / (R::one() + nh)).min(R::one());
    let r = R::from_f64;
    match forms.specular_power {
        SpecularPower::Schlick => (R::one() - t) / (s * t + (R::one() - t)),
        SpecularPower::Squaring => {
            let k = s.to_f64().log2().round().max(0.0) as u32;
            R::one() - (0..k).fold(t, |u, _| u * (r(2.0) - u))
        }
        // `powi` has no lobe of its own: stable.glsl's `#else`, the series, then its power.
        SpecularPower::Pow | SpecularPower::Exp2 | SpecularPower::WholePower => {
            if t < r(0.5) {
                // log(1 − t) = −2 atanh(u), u = t / (2 − t), by four terms of its series.
                let u = t / (r(2.0) - t);
                let u2 = u * u;
                let series = R::one()
                    + u2 * (r(f64::from(0.333_333_34_f32))
                        + u2 * (r(0.2) + u2 * r(f64::from(0.142_857_15_f32))));
                let lnx = r(-2.0) * u * series;
                (s * (lnx * r(f64::from(std::f32::consts::LOG2_E)))).exp2()
            } else {
                specular_power(R::one() - t, s, forms)
            }
        }
    }
}

/// The shaders' `1.1754942e-38`, the largest f32 subnormal: `x >` it means x is a normal f32
/// (in f16 it rounds to 0, and the test is x > 0).
pub(super) fn largest_subnormal<R: Real>() -> R {
    R::from_f64(f64::from(f32::from_bits(0x007f_ffff)))
}

/// The shaders' `1.1754944e-38`, 2^-126, the smallest normal f32.
pub(super) fn smallest_normal<R: Real>() -> R {
    R::from_f64(f64::from(f32::MIN_POSITIVE))
}

/// The largest absolute component.
pub(super) fn max_abs<R: Real>(v: V3<R>) -> R {
    let a = |x: R| x.max(-x);
    a(v[0]).max(a(v[1])).max(a(v[2]))
}

/// `HALFWAY_STABLE`'s `safeUnit(v)`: scaled by 4 / the largest component; at or below
/// `SAFE_TINY` (2^-125, or f16's 2^-14 with `HALFWAY_FP16_SAFE`) it is the zero vector, and
/// zero stays zero.
pub(super) fn safe_unit<R: Real>(v: V3<R>, robustness: Robustness) -> V3<R> {
    let m = max_abs(v);
    // Branch-free in the shaders: the scale is 0 for a small vector, and |w|² is floored at 1
    // (a scaled vector's is at least 16).
    let k = if m > Safe::<R>::new(robustness).tiny {
        R::from_f64(4.0) / m
    } else {
        R::zero()
    };
    let w = vec3::scale(v, k);
    vec3::scale(w, vec3::dot(w, w).max(R::one()).inverse_sqrt())
}

/// The shaders' `unit(v)`: `normalize(v)`, or `v * inversesqrt(dot(v, v))` with
/// `HALFWAY_NORM_RSQRT`. (The two agree here: [`vec3::normalize`] already follows the
/// inverse-square-root form that Mesa lowers `normalize` to.)
pub(super) fn unit<R: Real>(v: V3<R>, forms: &Forms) -> V3<R> {
    if forms.robustness.is_stable() {
        return safe_unit(v, forms.robustness);
    }
    match forms.normalize {
        Normalize::InverseSqrt => vec3::scale(v, vec3::dot(v, v).inverse_sqrt()),
        Normalize::Normalize | Normalize::NoRenormalize => vec3::normalize(v),
    }
}

/// The shaders' `specularPower(x, s)` in the variant's form.
pub(super) fn specular_power<R: Real>(x: R, s: R, forms: &Forms) -> R {
    match forms.specular_power {
        SpecularPower::Pow => x.pow(s),
        SpecularPower::Exp2 => (s * x.log2()).exp2(),
        SpecularPower::Schlick => x / (s - s * x + x),
        SpecularPower::Squaring => {
            // The host defines HALFWAY_SPEC_SQUARINGS = log2(s) only where s is 2^k
            // (`halfway::variant::squarings`); the same k here.
            let k = s.to_f64().log2().round().max(0.0) as u32;
            (0..k).fold(x, |p, _| p * p)
        }
        SpecularPower::WholePower => {
            // `wholePower`: HALFWAY_SPEC_POWI = s, a whole number (`variant::whole_exponent`),
            // its bits from the lowest; the same products in the same order.
            let mut n = s.to_f64().round().max(0.0) as u32;
            let (mut result, mut base) = (R::one(), x);
            for _ in 0..17 {
                if n % 2 == 1 {
                    result = result * base;
                }
                n /= 2;
                base = base * base;
            }
            result
        }
    }
}

/// `ENCODE_GAMMA(c)` of the chosen gamma form, per channel.
pub(super) fn encode_gamma<R: Real>(linear: V3<R>, screen_gamma: R, forms: &Forms) -> V3<R> {
    match forms.gamma {
        Gamma::Pow => vec3::pow(linear, R::one() / screen_gamma),
        Gamma::Sqrt => linear.map(R::sqrt),
        // `gammaFit`: the cubic in sqrt(sqrt(clamp(c, 0, 1))), in R's arithmetic.
        Gamma::Fit => linear.map(|c| {
            let x = c.max(R::zero()).min(R::one()).sqrt().sqrt();
            let [a1, a2, a3] = gamma_fit::COEFFICIENTS.map(R::from_f64);
            x * (a1 + x * (a2 + x * a3))
        }),
        // HALFWAY_GAMMA_LINEAR: the shader writes the linear colour; the sRGB attachment
        // encodes it (the comparison applies the encoding to this reference).
        Gamma::Srgb => linear,
    }
}
