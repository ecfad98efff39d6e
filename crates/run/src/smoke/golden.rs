//! Golden PNGs: compare with one (by [`max_lsb`], the largest difference in 8-bit codes,
//! which the other image checks use too), write a heatmap of the difference on failure,
//! bless a new one on request.

use std::path::{Path, PathBuf};

use crate::compare::{self, heatmap, Stored};
use crate::image::Image;

/// Set to `1` to write the rendered image as the new golden instead of comparing.
pub const BLESS_VAR: &str = "HALFWAY_BLESS";

/// `golden.png` → `golden.diff.png`.
pub fn diff_path(golden: &Path) -> PathBuf {
    golden.with_extension("diff.png")
}

/// Compares `image` with the golden PNG at `golden` (every channel within `lsb` codes), or
/// blesses it. The error says what differs and where the heatmap went.
pub fn check(image: &Image<u8>, golden: &Path, lsb: u32) -> Result<(), String> {
    if std::env::var(BLESS_VAR).is_ok_and(|v| v == "1") {
        if let Some(dir) = golden.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
        return image.save_png(golden);
    }
    let expected = load(golden)?;
    if (expected.width, expected.height) != (image.width, image.height) {
        return Err(format!(
            "the image is {}x{}, the golden {} is {}x{}",
            image.width,
            image.height,
            golden.display(),
            expected.width,
            expected.height
        ));
    }
    let reference = Image {
        width: expected.width,
        height: expected.height,
        pixels: expected
            .pixels
            .iter()
            .map(|p| p.map(|c| c as f64 / 255.0))
            .collect(),
    };
    let d = max_lsb(image, &expected);
    if d <= lsb {
        return Ok(());
    }
    let diff = diff_path(golden);
    let map = heatmap(Stored::Unorm8(image), &reference, None, (lsb * 4).max(8));
    let saved = match map.save_png(&diff) {
        Ok(()) => format!("heatmap of the difference: {}", diff.display()),
        Err(e) => format!("no heatmap: {e}"),
    };
    Err(format!(
        "differs from the golden {} by {d} LSB (allowed {lsb}); {saved}; {BLESS_VAR}=1 writes the new image as the golden",
        golden.display()
    ))
}

fn load(path: &Path) -> Result<Image<u8>, String> {
    Image::load_png(path).map_err(|e| {
        format!(
            "cannot read the golden {}: {e} (run with {BLESS_VAR}=1 to write it)",
            path.display()
        )
    })
}

/// The largest difference, in 8-bit codes, between two images of one size on any channel.
///
/// # Panics
/// If the sizes differ.
pub fn max_lsb(a: &Image<u8>, b: &Image<u8>) -> u32 {
    let as_reference = Image {
        width: b.width,
        height: b.height,
        pixels: b
            .pixels
            .iter()
            .map(|p| p.map(|c| c as f64 / 255.0))
            .collect(),
    };
    compare::compare(Stored::Unorm8(a), &as_reference, None).max_lsb
}
