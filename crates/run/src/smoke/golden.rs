//! Golden PNGs: compare with one (by [`max_lsb`](crate::compare::max_lsb), the largest difference in 8-bit codes on
//! any of the four channels, which the other image checks use too), write a heatmap of the
//! difference on failure, bless a new one on request.
//!
//! Blessing is a step of its own: with [`BLESS_VAR`] set the check writes the image as the
//! golden and *fails*, saying so, so that a run that blessed can never pass as a run that
//! compared (the next run, without the variable, compares with what was written).

use std::path::{Path, PathBuf};

use crate::compare::{heatmap, max_lsb, Stored};
use crate::image::Image;

/// Set to `1` to write the rendered image as the new golden instead of comparing; the check
/// then fails, naming the file it wrote.
pub const BLESS_VAR: &str = "HALFWAY_BLESS";

/// `golden.png` → `golden.diff.png`.
pub fn diff_path(golden: &Path) -> PathBuf {
    golden.with_extension("diff.png")
}

/// Compares `image` with the golden PNG at `golden` (every channel, alpha included, within
/// `lsb` codes), or blesses it, which is an error too. The error says what differs and where
/// the heatmap went.
pub fn check(image: &Image<u8>, golden: &Path, lsb: u32) -> Result<(), String> {
    if std::env::var(BLESS_VAR).is_ok_and(|v| v == "1") {
        return bless(image, golden);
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
        "differs from the golden {} by {d} LSB (allowed {lsb}); {saved}; if the new picture is right, bless it in a run of its own with {BLESS_VAR}=1 (that run writes the golden and fails)",
        golden.display()
    ))
}

/// Writes `image` as the golden, and fails: a blessed image was compared with nothing.
fn bless(image: &Image<u8>, golden: &Path) -> Result<(), String> {
    if let Some(dir) = golden.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    image.save_png(golden)?;
    Err(format!(
        "blessed: wrote the image as the golden {} ({BLESS_VAR}=1); nothing was compared, so this run fails: run again without {BLESS_VAR} to check against it",
        golden.display()
    ))
}

fn load(path: &Path) -> Result<Image<u8>, String> {
    Image::load_png(path).map_err(|e| {
        format!(
            "cannot read the golden {}: {e} (bless it in a run of its own with {BLESS_VAR}=1, which writes it and fails)",
            path.display()
        )
    })
}
