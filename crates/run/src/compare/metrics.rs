//! Error metrics between what a GPU stored and the `f64` truth of `crate::reference`.
//!
//! ## What is compared
//!
//! The **RGB** channels of every pixel the mask admits. Alpha is excluded: every canonical
//! shader writes 1, and the background's alpha is the clear value, so alpha says nothing about
//! shading and would only dilute the statistics.
//!
//! ## "Correctly rounded"
//!
//! For an 8-bit attachment the best any GPU can do is store the truth rounded once: with the
//! reference value `r` (the `f64` truth, clamped to [0, 1], as storing to UNORM clamps), the
//! correctly rounded code is `round(r · 255)` (nearest integer; an exact tie, which an `f64`
//! truth practically never produces, rounds away from zero). For an sRGB attachment it is
//! `round(encode_srgb(r) · 255)`. [`Metrics::share_exact`] is the share of pixels whose three
//! codes all equal that; [`Metrics::max_lsb`] is the largest code difference. Note that
//! Vulkan lets a conforming implementation store *either* neighbouring code when converting
//! float to UNORM ("should round to nearest"), so `share_within_1_lsb` = 1 is what
//! conformance promises and `share_exact` measures how close to ideal a run is.
//!
//! ## Units
//!
//! `max_abs` and `rmse` are in the attachment's value units, full scale 1.0: for 8-bit
//! attachments that is `code / 255` against the clamped (and for sRGB, encoded) truth, so a
//! perfect 8-bit image still shows up to 0.5/255 ≈ 0.00196 of quantization error; for `f32`
//! images it is the stored value against the unclamped truth. `psnr_db` = −10·log10(mse) with
//! peak 1.0.
//!
//! ## Non-finite values
//!
//! Only a float target can hold a NaN or ±Inf: an 8-bit attachment stores *some* code for
//! one (Vulkan leaves which undefined), so an 8-bit image cannot show whether the shader
//! produced one, and its `nan_count` / `inf_count` are `None` ("n/a" in reports), never a 0
//! that nothing counted. Whoever claims "no NaN" must draw a float target and compare that.
//! On an `f32` image a NaN or ±Inf is counted (per channel), makes its pixel neither exact
//! nor within 1 LSB, and is left out of `max_abs`, `rmse` and `max_lsb` (which would
//! otherwise be NaN or infinite and hide everything else). A pixel whose *reference* is not
//! finite is skipped and counted in `reference_nonfinite`.

use crate::image::Image;
use serde::Serialize;
use std::fmt;

/// How the GPU stored the shader's RGB output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Encoding {
    /// An 8-bit UNORM attachment: code = round(clamp(v) · 255).
    Unorm8,
    /// An 8-bit sRGB attachment: the hardware stored round(encode_srgb(clamp(v)) · 255),
    /// treating the shader's (already gamma-corrected) output as linear.
    Srgb8,
    /// An RGBA32F attachment or probe output: the value itself.
    Float32,
}

impl Encoding {
    /// The encoding's name in reports.
    pub fn name(self) -> &'static str {
        match self {
            Encoding::Unorm8 => "unorm8",
            Encoding::Srgb8 => "srgb8",
            Encoding::Float32 => "f32",
        }
    }
}

/// A GPU image together with how it was stored.
#[derive(Clone, Copy, Debug)]
pub enum Stored<'a> {
    /// 8-bit UNORM codes: compared with the reference quantized the same way.
    Unorm8(&'a Image<u8>),
    /// 8-bit sRGB codes: the reference is encoded with the sRGB curve before comparing.
    Srgb8(&'a Image<u8>),
    /// 32-bit floats: compared unquantized, to see error below one code.
    Float32(&'a Image<f32>),
}

impl Stored<'_> {
    /// How the image stores its values, which decides how the reference is quantized.
    pub fn encoding(&self) -> Encoding {
        match self {
            Stored::Unorm8(_) => Encoding::Unorm8,
            Stored::Srgb8(_) => Encoding::Srgb8,
            Stored::Float32(_) => Encoding::Float32,
        }
    }

    fn size(&self) -> (u32, u32) {
        match self {
            Stored::Unorm8(i) | Stored::Srgb8(i) => (i.width, i.height),
            Stored::Float32(i) => (i.width, i.height),
        }
    }
}

/// The sRGB transfer function (IEC 61966-2-1), linear → encoded, on [0, 1].
pub fn encode_srgb(linear: f64) -> f64 {
    if linear <= 0.0031308 {
        12.92 * linear
    } else {
        1.055 * linear.powf(1.0 / 2.4) - 0.055
    }
}

/// The correctly rounded 8-bit UNORM code of a value: round(clamp(v, 0, 1) · 255).
/// NaN maps to 0 (callers that care check finiteness first).
pub fn unorm8(value: f64) -> u8 {
    if value.is_nan() {
        return 0;
    }
    (value.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// The numbers a comparison produces. See the module documentation for definitions.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Metrics {
    /// How the GPU image was stored, which fixes the units below.
    pub encoding: Encoding,
    /// Pixels in the mask with a finite reference.
    pub pixels_compared: u64,
    /// Largest |gpu − reference| over finite RGB values, full scale 1.0.
    pub max_abs: f64,
    /// Root mean square of the same differences.
    pub rmse: f64,
    /// −10·log10(rmse²), peak 1.0. Infinite when rmse is 0 (the images agree exactly), which
    /// JSON cannot hold: `serde_json` writes it as `null`.
    pub psnr_db: f64,
    /// Largest difference, in 8-bit codes, between the GPU's code (for `f32`: its value
    /// quantized as a UNORM store would) and the correctly rounded reference code.
    pub max_lsb: u32,
    /// Share of compared pixels whose three 8-bit codes equal the correctly rounded ones.
    pub share_exact: f64,
    /// Share of compared pixels whose three codes are within 1 of the correctly rounded ones.
    pub share_within_1_lsb: f64,
    /// RGB channel values the GPU stored as NaN; `None` for an 8-bit image, which cannot hold
    /// one (see the module documentation).
    pub nan_count: Option<u64>,
    /// RGB channel values the GPU stored as ±Inf; `None` for an 8-bit image.
    pub inf_count: Option<u64>,
    /// Pixels in the mask skipped because the reference itself is not finite.
    pub reference_nonfinite: u64,
}

/// One RGB channel, prepared for comparison.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Channel {
    /// The GPU value is NaN or ±Inf.
    NonFinite { nan: bool },
    Finite {
        /// |gpu − reference| in value units.
        abs: f64,
        /// |gpu code − correctly rounded code|.
        lsb: u32,
    },
}

/// What one pixel contributes.
pub(crate) enum PixelError {
    /// Outside the mask.
    Masked,
    /// The reference is not finite.
    BadReference,
    Compared([Channel; 3]),
}

/// Evaluates pixel `i`: the one definition that [`compare`] and the heatmap share.
pub(crate) fn pixel_error(
    gpu: &Stored<'_>,
    reference: &Image<f64>,
    mask: Option<&[bool]>,
    i: usize,
) -> PixelError {
    if mask.is_some_and(|m| !m[i]) {
        return PixelError::Masked;
    }
    let r = reference.pixels[i];
    if r[..3].iter().any(|v| !v.is_finite()) {
        return PixelError::BadReference;
    }
    let channel = |c: usize| -> Channel {
        let truth = r[c];
        match gpu {
            Stored::Unorm8(img) => {
                let code = img.pixels[i][c];
                let want = unorm8(truth);
                Channel::Finite {
                    abs: (code as f64 / 255.0 - truth.clamp(0.0, 1.0)).abs(),
                    lsb: code.abs_diff(want) as u32,
                }
            }
            Stored::Srgb8(img) => {
                let code = img.pixels[i][c];
                let encoded = encode_srgb(truth.clamp(0.0, 1.0));
                let want = unorm8(encoded);
                Channel::Finite {
                    abs: (code as f64 / 255.0 - encoded).abs(),
                    lsb: code.abs_diff(want) as u32,
                }
            }
            Stored::Float32(img) => {
                let v = img.pixels[i][c] as f64;
                if !v.is_finite() {
                    return Channel::NonFinite { nan: v.is_nan() };
                }
                Channel::Finite {
                    abs: (v - truth).abs(),
                    lsb: unorm8(v).abs_diff(unorm8(truth)) as u32,
                }
            }
        }
    };
    PixelError::Compared([channel(0), channel(1), channel(2)])
}

/// Checks that the images and the mask have the same size.
pub(crate) fn check_sizes(gpu: &Stored<'_>, reference: &Image<f64>, mask: Option<&[bool]>) {
    let (w, h) = gpu.size();
    assert_eq!(
        (w, h),
        (reference.width, reference.height),
        "GPU image is {w}x{h}, reference is {}x{}",
        reference.width,
        reference.height
    );
    if let Some(m) = mask {
        assert_eq!(
            m.len(),
            reference.pixels.len(),
            "mask has {} entries for {} pixels",
            m.len(),
            reference.pixels.len()
        );
    }
}

/// Compares a GPU image with the reference over the pixels `mask` admits (all when `None`).
///
/// # Panics
/// If the two images differ in size, or `mask` does not have one entry per pixel.
pub fn compare(gpu: Stored<'_>, reference: &Image<f64>, mask: Option<&[bool]>) -> Metrics {
    check_sizes(&gpu, reference, mask);
    let mut m = Metrics {
        encoding: gpu.encoding(),
        pixels_compared: 0,
        max_abs: 0.0,
        rmse: 0.0,
        psnr_db: f64::INFINITY,
        max_lsb: 0,
        share_exact: 0.0,
        share_within_1_lsb: 0.0,
        nan_count: None,
        inf_count: None,
        reference_nonfinite: 0,
    };
    let (mut nan, mut inf) = (0u64, 0u64);
    let (mut sum_sq, mut finite_channels, mut exact, mut within1) = (0.0f64, 0u64, 0u64, 0u64);
    for i in 0..reference.pixels.len() {
        let channels = match pixel_error(&gpu, reference, mask, i) {
            PixelError::Masked => continue,
            PixelError::BadReference => {
                m.reference_nonfinite += 1;
                continue;
            }
            PixelError::Compared(channels) => channels,
        };
        m.pixels_compared += 1;
        let mut worst = 0u32;
        for ch in &channels {
            match *ch {
                Channel::NonFinite { nan: is_nan } => {
                    if is_nan {
                        nan += 1;
                    } else {
                        inf += 1;
                    }
                    worst = u32::MAX;
                }
                Channel::Finite { abs, lsb } => {
                    m.max_abs = m.max_abs.max(abs);
                    sum_sq += abs * abs;
                    finite_channels += 1;
                    m.max_lsb = m.max_lsb.max(lsb);
                    worst = worst.max(lsb);
                }
            }
        }
        exact += (worst == 0) as u64;
        within1 += (worst <= 1) as u64;
    }
    if m.encoding == Encoding::Float32 {
        (m.nan_count, m.inf_count) = (Some(nan), Some(inf));
    }
    if finite_channels > 0 {
        m.rmse = (sum_sq / finite_channels as f64).sqrt();
        m.psnr_db = if m.rmse > 0.0 {
            -20.0 * m.rmse.log10()
        } else {
            f64::INFINITY
        };
    }
    if m.pixels_compared > 0 {
        m.share_exact = exact as f64 / m.pixels_compared as f64;
        m.share_within_1_lsb = within1 as f64 / m.pixels_compared as f64;
    }
    m
}

/// An 8-bit UNORM attachment against the truth (RGB; see the module documentation).
pub fn compare_unorm8(gpu: &Image<u8>, reference: &Image<f64>, mask: Option<&[bool]>) -> Metrics {
    compare(Stored::Unorm8(gpu), reference, mask)
}

/// An 8-bit sRGB attachment (the hardware encoded the shader's output) against the truth.
pub fn compare_srgb8(gpu: &Image<u8>, reference: &Image<f64>, mask: Option<&[bool]>) -> Metrics {
    compare(Stored::Srgb8(gpu), reference, mask)
}

/// An RGBA32F attachment or probe output against the truth: `max_abs`/`rmse` on the values
/// themselves, the LSB figures as if both had been stored to 8-bit UNORM.
pub fn compare_f32(gpu: &Image<f32>, reference: &Image<f64>, mask: Option<&[bool]>) -> Metrics {
    compare(Stored::Float32(gpu), reference, mask)
}

impl Metrics {
    /// NaN and Inf values the GPU stored, together; `None` for an 8-bit image.
    pub fn non_finite(&self) -> Option<u64> {
        Some(self.nan_count? + self.inf_count?)
    }

    /// `NaN/Inf` as reports print it: `3/0`, or `n/a` for an 8-bit image, which cannot hold
    /// either (so that an uncounted 0 is never printed as a finding).
    pub fn nan_inf(&self) -> String {
        match (self.nan_count, self.inf_count) {
            (Some(nan), Some(inf)) => format!("{nan}/{inf}"),
            _ => "n/a".to_owned(),
        }
    }
}

impl fmt::Display for Metrics {
    /// A small two-column table, one figure a line.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let pct = |s: f64| format!("{:.3} %", 100.0 * s);
        writeln!(
            f,
            "{:<20} {} pixels (RGB, {})",
            "compared",
            self.pixels_compared,
            self.encoding.name()
        )?;
        writeln!(
            f,
            "{:<20} {:.3e} ({:.3} LSB)",
            "max abs error",
            self.max_abs,
            self.max_abs * 255.0
        )?;
        writeln!(f, "{:<20} {:.3e}", "rmse", self.rmse)?;
        if self.psnr_db.is_finite() {
            writeln!(f, "{:<20} {:.2} dB", "psnr", self.psnr_db)?;
        } else {
            writeln!(f, "{:<20} inf (identical)", "psnr")?;
        }
        writeln!(f, "{:<20} {}", "max 8-bit error", self.max_lsb)?;
        writeln!(f, "{:<20} {}", "exact (8-bit)", pct(self.share_exact))?;
        writeln!(f, "{:<20} {}", "within 1 LSB", pct(self.share_within_1_lsb))?;
        write!(f, "{:<20} {}", "NaN / Inf values", self.nan_inf())?;
        if self.reference_nonfinite > 0 {
            write!(
                f,
                "\n{:<20} {} pixels skipped",
                "bad reference", self.reference_nonfinite
            )?;
        }
        Ok(())
    }
}

/// The largest difference, in 8-bit codes, between two images of one size on any channel,
/// alpha included.
///
/// # Panics
/// If the sizes differ.
pub fn max_lsb(a: &Image<u8>, b: &Image<u8>) -> u32 {
    assert_eq!(
        (a.width, a.height),
        (b.width, b.height),
        "the images differ in size"
    );
    a.pixels
        .iter()
        .zip(&b.pixels)
        .flat_map(|(p, q)| p.iter().zip(q).map(|(x, y)| u32::from(x.abs_diff(*y))))
        .max()
        .unwrap_or(0)
}
