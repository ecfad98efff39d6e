//! The float type the reference computes in: [`Real`], implemented for `f64` (the truth),
//! `f32` (what a GPU's `highp`/32-bit float gives) and [`half::f16`] (what `mediump` may give
//! on a phone that really computes in 16 bits).
//!
//! The emulation rule is simple and strict: **every operation the shader performs is rounded
//! to `R` once**, as an IEEE-754 unit in round-to-nearest-even would do. Uniforms and varyings
//! enter through [`Real::from_f64`] (one rounding, as the host's upload or the interpolator
//! does); `+ - * /` are the type's own operators (native for `f32`/`f64`; for `f16` the `half`
//! crate computes in `f32` and rounds, which is exact because `f32` has more than twice
//! `f16`'s 11 significant bits plus two, so the double rounding is innocuous); `sqrt`,
//! `inversesqrt` and `pow` are computed in `f64` and rounded once.
//!
//! What this deliberately does *not* model, so that `f32` is a lower bound on a real GPU's
//! error rather than a guess at one vendor's: fused multiply-add (a GPU may contract `a*b+c`;
//! we round the product), approximate transcendental functions (Vulkan lets `pow` and
//! `inversesqrt` be off by a few ULP; ours are correctly rounded), and flushing of subnormals.

use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A float type the shading model can be evaluated in. See the module documentation for the
/// rounding rule every method follows.
pub trait Real:
    Copy
    + Debug
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// Short name for reports: `"f64"`, `"f32"`, `"f16"`.
    const NAME: &'static str;

    /// Rounds an `f64` to the nearest `Self` (ties to even).
    fn from_f64(x: f64) -> Self;

    /// Widens to `f64` (exact for all three types).
    fn to_f64(self) -> f64;

    /// Correctly rounded square root.
    fn sqrt(self) -> Self {
        Self::from_f64(self.to_f64().sqrt())
    }

    /// GLSL's `inversesqrt`, correctly rounded: 1/√x computed in `f64`, rounded once.
    fn inverse_sqrt(self) -> Self {
        Self::from_f64(1.0 / self.to_f64().sqrt())
    }

    /// GLSL's `pow(x, y)`, computed in `f64` and rounded once. Like GLSL, it is only
    /// meaningful for x ≥ 0 (the shaders clamp before every `pow`).
    fn pow(self, y: Self) -> Self {
        Self::from_f64(self.to_f64().powf(y.to_f64()))
    }

    /// GLSL's `exp2(x)`, computed in `f64` and rounded once.
    fn exp2(self) -> Self {
        Self::from_f64(self.to_f64().exp2())
    }

    /// GLSL's `log2(x)`, computed in `f64` and rounded once (−∞ at 0).
    fn log2(self) -> Self {
        Self::from_f64(self.to_f64().log2())
    }

    /// GLSL's `max(x, y)`, defined by the spec as `x < y ? y : x`. Written that way on
    /// purpose: a NaN in `x` comes out (Rust's `f32::max` would hide it), so tests see NaNs.
    fn max(self, y: Self) -> Self {
        if self < y {
            y
        } else {
            self
        }
    }

    /// GLSL's `min(x, y)`: `y < x ? y : x`.
    fn min(self, y: Self) -> Self {
        if y < self {
            y
        } else {
            self
        }
    }

    /// 0 in this precision.
    fn zero() -> Self {
        Self::from_f64(0.0)
    }

    /// 1 in this precision.
    fn one() -> Self {
        Self::from_f64(1.0)
    }
}

impl Real for f64 {
    const NAME: &'static str = "f64";

    fn from_f64(x: f64) -> Self {
        x
    }

    fn to_f64(self) -> f64 {
        self
    }

    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }

    fn pow(self, y: Self) -> Self {
        self.powf(y)
    }
}

impl Real for f32 {
    const NAME: &'static str = "f32";

    fn from_f64(x: f64) -> Self {
        // `as` rounds to nearest, ties to even.
        x as f32
    }

    fn to_f64(self) -> f64 {
        self as f64
    }
}

impl Real for half::f16 {
    const NAME: &'static str = "f16";

    fn from_f64(x: f64) -> Self {
        f16_from_f64(x)
    }

    fn to_f64(self) -> f64 {
        half::f16::to_f64(self)
    }
}

/// f64 → f16 rounded once to nearest, ties to even.
///
/// Hand-written because `half::f16::from_f64` goes through `f32` on x86 with F16C
/// (`x as f32`, then f32 → f16): two roundings, which can land on the wrong neighbour when
/// the value is just off a tie. Rounding to `f32` *to odd* first (round toward zero, then set
/// the last bit if anything was lost) keeps the information needed, and `f32` has more than
/// 11 + 2 significant bits, so the second rounding is then correct.
fn f16_from_f64(x: f64) -> half::f16 {
    let near = x as f32;
    if !x.is_finite() || near as f64 == x || !near.is_finite() {
        return half::f16::from_f32(near);
    }
    // Round toward zero: step `near` one ULP toward zero if it overshot |x|.
    let mut toward_zero = near;
    if (near as f64).abs() > x.abs() {
        toward_zero = f32::from_bits(near.to_bits() - 1);
    }
    // Inexact, so make the last bit sticky (round to odd).
    let odd = f32::from_bits(toward_zero.to_bits() | 1);
    half::f16::from_f32(odd)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f16_rounding_is_single() {
        // 1 + 2^-11 is the tie between 1 and 1 + 2^-10; a hair above must round up, a hair
        // below must round down, and the tie itself goes to even (1).
        let tie = 1.0 + 2f64.powi(-11);
        assert_eq!(f16_from_f64(tie).to_f64(), 1.0);
        assert_eq!(
            f16_from_f64(tie + 2f64.powi(-40)).to_f64(),
            1.0 + 2f64.powi(-10)
        );
        assert_eq!(f16_from_f64(tie - 2f64.powi(-40)).to_f64(), 1.0);
        assert_eq!(
            f16_from_f64(-(tie + 2f64.powi(-40))).to_f64(),
            -(1.0 + 2f64.powi(-10))
        );
        assert_eq!(f16_from_f64(1e6).to_f64(), f64::INFINITY);
        assert!(f16_from_f64(f64::NAN).to_f64().is_nan());
        assert_eq!(
            f16_from_f64(0.1).to_f64(),
            half::f16::from_f32(0.1).to_f64()
        );
    }

    #[test]
    fn glsl_max_keeps_nan_in_x() {
        assert!(Real::max(f32::NAN, 0.0).is_nan());
        assert_eq!(Real::max(0.0f32, f32::NAN), 0.0);
        assert_eq!(Real::min(2.0f64, 1.0), 1.0);
    }
}
