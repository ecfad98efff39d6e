//! A picture of where a GPU image departs from the truth: one pixel per pixel, coloured by
//! the pixel's worst RGB error in 8-bit codes (the same figure as `Metrics::max_lsb`), so
//! that a PNG shows at a glance whether errors sit on silhouettes, in the highlight, on the
//! grazing plane or everywhere.

use super::metrics::{check_sizes, pixel_error, Channel, PixelError, Stored};
use crate::image::Image;

/// Exact (error 0): black.
pub const EXACT: [u8; 4] = [0, 0, 0, 255];
/// Errors above the heatmap's scale: white.
pub const BEYOND: [u8; 4] = [255, 255, 255, 255];
/// A NaN or ±Inf in the GPU image, or a non-finite reference: magenta.
pub const NON_FINITE: [u8; 4] = [255, 0, 255, 255];
/// Outside the mask: dark grey, so the compared region stays visible.
pub const MASKED: [u8; 4] = [40, 40, 40, 255];

/// The ramp for errors 1..=scale: blue → cyan → green → yellow → red. Blue is bright enough
/// that a 1-LSB error stands out on black.
const RAMP: [[u8; 3]; 5] = [
    [0, 64, 255],
    [0, 255, 255],
    [0, 255, 0],
    [255, 255, 0],
    [255, 0, 0],
];

/// The colour of an error of `lsb` codes on a ramp that ends (red) at `scale_lsb`.
pub fn error_colour(lsb: u32, scale_lsb: u32) -> [u8; 4] {
    let scale = scale_lsb.max(1);
    if lsb == 0 {
        return EXACT;
    }
    if lsb > scale {
        return BEYOND;
    }
    // 1 → 0.0, scale → 1.0 (scale 1: 1 → 1.0, red; the lone error level gets the end colour).
    let t = if scale == 1 {
        1.0
    } else {
        (lsb - 1) as f64 / (scale - 1) as f64
    };
    let pos = t * (RAMP.len() - 1) as f64;
    let k = (pos.floor() as usize).min(RAMP.len() - 2);
    let frac = pos - k as f64;
    let (a, b) = (RAMP[k], RAMP[k + 1]);
    let mix = |c: usize| (a[c] as f64 + (b[c] as f64 - a[c] as f64) * frac).round() as u8;
    [mix(0), mix(1), mix(2), 255]
}

/// The error heatmap of `gpu` against `reference`: black where the pixel's three 8-bit codes
/// equal the correctly rounded ones, then [`error_colour`] up to `scale_lsb` codes (red),
/// white beyond, magenta for non-finite values, dark grey outside `mask`. Save it with
/// [`Image::save_png`].
///
/// # Panics
/// If the images differ in size or `mask` does not have one entry per pixel.
pub fn heatmap(
    gpu: Stored<'_>,
    reference: &Image<f64>,
    mask: Option<&[bool]>,
    scale_lsb: u32,
) -> Image<u8> {
    check_sizes(&gpu, reference, mask);
    let mut out = Image::new(reference.width, reference.height);
    for (i, px) in out.pixels.iter_mut().enumerate() {
        *px = match pixel_error(&gpu, reference, mask, i) {
            PixelError::Masked => MASKED,
            PixelError::BadReference => NON_FINITE,
            PixelError::Compared(channels) => {
                let mut worst = Some(0u32);
                for ch in &channels {
                    worst = match (*ch, worst) {
                        (Channel::Finite { lsb, .. }, Some(w)) => Some(w.max(lsb)),
                        _ => None,
                    };
                }
                match worst {
                    Some(lsb) => error_colour(lsb, scale_lsb),
                    None => NON_FINITE,
                }
            }
        };
    }
    out
}
