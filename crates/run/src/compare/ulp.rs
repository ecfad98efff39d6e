//! An RGBA32F image against the f64 truth as floats: the absolute error and the distance in
//! f32 steps (units in the last place).
//!
//! [`Metrics`](super::Metrics) judges every image by 8-bit codes, clamped to [0, 1], so an
//! f32 error below half a code, or any error above 1.0, cannot show there. A claim about f32
//! output ("max error 2.5e-6") needs the values themselves; the ULP distance says how many
//! representable f32 values lie between the GPU's value and the truth rounded to f32, which
//! is the scale-free figure (0 means the GPU stored the correctly rounded value).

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
    /// Largest distance, in f32 steps, between the GPU's value and the truth rounded to the
    /// nearest f32.
    pub max_ulp: u64,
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
            e.max_ulp = e.max_ulp.max(ulp_distance(g, t as f32));
        }
    }
    e
}

/// The number of f32 steps from `a` to `b` (finite): their bit patterns mapped to one ordered
/// integer line, on which -0 and +0 are one point.
pub fn ulp_distance(a: f32, b: f32) -> u64 {
    let ordered = |x: f32| -> i64 {
        let bits = x.to_bits() as i32 as i64;
        if bits < 0 {
            i32::MIN as i64 - bits
        } else {
            bits
        }
    };
    ordered(a).abs_diff(ordered(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ulp_distance_counts_representable_steps() {
        assert_eq!(ulp_distance(1.0, 1.0), 0);
        assert_eq!(ulp_distance(1.0, f32::from_bits(1.0f32.to_bits() + 3)), 3);
        assert_eq!(ulp_distance(0.0, -0.0), 0);
        assert_eq!(ulp_distance(-f32::from_bits(1), f32::from_bits(1)), 2);
        // Across the binade at 2.0 the steps double, the count does not.
        let below = f32::from_bits(2.0f32.to_bits() - 1);
        assert_eq!(ulp_distance(below, f32::from_bits(2.0f32.to_bits() + 1)), 2);
    }
}
