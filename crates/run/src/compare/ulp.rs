//! An RGBA32F image against the f64 truth as floats: the absolute error and the distance in
//! f32 steps (units in the last place).
//!
//! [`Metrics`](super::Metrics) judges every image by 8-bit codes, clamped to [0, 1], so an
//! f32 error below half a code, or any error above 1.0, cannot show there. A claim about f32
//! output ("max error 2.5e-6") needs the values themselves; the ULP error is the scale-free
//! figure: |gpu − truth| in units of the f32 spacing at the truth, so a correctly rounded
//! value is at most 0.5 ULP off. Below [`ULP_FLOOR`] the spacing of the floor is the unit: a
//! channel whose truth is 1e-20 (a colour component that is practically zero) and which the
//! GPU stores as 0 is not 10^17 ULP wrong, it is right to far below any display's step.

use crate::image::Image;
use serde::Serialize;

/// What [`float_error`] found. Every channel counts, alpha included: a shader that wrote a
/// wrong alpha is wrong, even where an 8-bit comparison of RGB would not say so.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct FloatError {
    /// Pixels in the mask whose reference is finite.
    pub pixels_compared: u64,
    /// Largest |gpu − truth| over finite channels, in the values' own units (unclamped).
    pub max_abs: f64,
    /// Largest |gpu − truth| in units of the f32 spacing at the truth (at [`ULP_FLOOR`] for
    /// smaller truths); at most 0.5 where every value is correctly rounded.
    pub max_ulp: f64,
    /// Channels the GPU stored as NaN or ±Inf where the truth is finite.
    pub nonfinite: u64,
}

/// Compares every channel of the pixels `mask` admits (all when `None`); pixels whose
/// reference is not finite are left out.
///
/// # Panics
/// If the images differ in size, or `mask` does not have one entry per pixel.
pub fn float_error(gpu: &Image<f32>, reference: &Image<f64>, mask: Option<&[bool]>) -> FloatError {
    assert_eq!(
        (gpu.width, gpu.height),
        (reference.width, reference.height),
        "the GPU image and the reference differ in size"
    );
    if let Some(m) = mask {
        assert_eq!(m.len(), reference.pixels.len(), "one mask entry per pixel");
    }
    let mut e = FloatError::default();
    for (i, (stored, truth)) in gpu.pixels.iter().zip(&reference.pixels).enumerate() {
        if mask.is_some_and(|m| !m[i]) || truth.iter().any(|v| !v.is_finite()) {
            continue;
        }
        e.pixels_compared += 1;
        for (&g, &t) in stored.iter().zip(truth) {
            if !g.is_finite() {
                e.nonfinite += 1;
                continue;
            }
            e.max_abs = e.max_abs.max((g as f64 - t).abs());
            e.max_ulp = e.max_ulp.max(ulp_error(g, t));
        }
    }
    e
}

/// The magnitude below which [`ulp_error`] measures in the spacing of this value: 2^-8,
/// under one step of an 8-bit attachment, where a relative error no longer means anything
/// for a colour.
pub const ULP_FLOOR: f64 = 1.0 / 256.0;

/// |`gpu` − `truth`| in units of the f32 spacing (the distance between neighbouring f32
/// values) at |`truth`|, or at [`ULP_FLOOR`] when |`truth`| is smaller.
pub fn ulp_error(gpu: f32, truth: f64) -> f64 {
    let scale = truth.abs().max(ULP_FLOOR);
    // f32 has 24 significant bits: the spacing in [2^e, 2^(e+1)) is 2^(e-23).
    let spacing = 2f64.powi(scale.log2().floor() as i32 - 23);
    (gpu as f64 - truth).abs() / spacing
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ulp_error_is_in_the_spacing_at_the_truth() {
        let step = |x: f32| f32::from_bits(x.to_bits() + 1);
        assert_eq!(ulp_error(1.0, 1.0), 0.0);
        assert_eq!(ulp_error(step(step(step(1.0))), 1.0), 3.0);
        // Just below 2 the spacing is half that above it.
        let below_two = f32::from_bits(2.0f32.to_bits() - 1);
        assert_eq!(ulp_error(below_two, 2.0), 0.5);
        assert_eq!(ulp_error(step(2.0), 2.0), 1.0);
        // A correctly rounded value is at most half a ULP off.
        let third = 1.0 / 3.0;
        assert!(ulp_error(third as f32, third) <= 0.5);
        // Under the floor the floor's spacing is the unit: 0 for 1e-20 is no error at all.
        assert!(ulp_error(0.0, 1e-20) < 1e-9);
        assert_eq!(ulp_error(ULP_FLOOR as f32 + 2f32.powi(-31), ULP_FLOOR), 1.0);
    }
}
