//! What every plot here is drawn with: a plotters bitmap on white, labelled in DejaVu Sans,
//! encoded as PNG. The bench plot and the exponent plot share it, so that neither
//! instrument reaches into the other for its font.
//!
//! plotters draws text with a TrueType font it is handed (its `ab_glyph` back end: pure Rust,
//! no fontconfig); halfway reads DejaVu Sans (Debian's `fonts-dejavu-core`, which
//! `scripts/setup.sh` installs) at run time rather than embedding a font in the binary.

use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;

/// The font family every label names; [`png`] registers DejaVu Sans under it.
pub(crate) const FONT: &str = "sans-serif";

/// Where Debian (and most distributions) put DejaVu Sans.
const FONT_PATHS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
];

/// Reads DejaVu Sans once per process and hands it to plotters as [`FONT`]; a missing font
/// is an error naming the package, every time it is asked for.
fn register_font() -> Result<(), String> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            let bytes = FONT_PATHS
                .iter()
                .find_map(|p| std::fs::read(p).ok())
                .ok_or_else(|| {
                    format!(
                        "the plot needs the DejaVu Sans font ({}): install fonts-dejavu-core (apt-get install fonts-dejavu-core)",
                        FONT_PATHS[0]
                    )
                })?;
            // plotters keeps fonts for the whole process: the bytes live as long.
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            plotters::style::register_font(FONT, FontStyle::Normal, bytes)
                .map_err(|_| "DejaVu Sans could not be read as a font".to_string())
        })
        .clone()
}

/// A plotters drawing error as the plots report it.
pub(crate) fn plot_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> String {
    format!("plot: {e}")
}

/// A `width` × `height` plot, PNG-encoded: `draw` draws on a white drawing area once the
/// font is registered.
pub(crate) fn png(
    width: u32,
    height: u32,
    draw: impl FnOnce(&DrawingArea<BitMapBackend<'_>, Shift>) -> Result<(), String>,
) -> Result<Vec<u8>, String> {
    register_font()?;
    let mut rgb = vec![0u8; (width * height * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        draw(&root)?;
        root.present().map_err(plot_error)?;
    }
    crate::image::encode_png(width, height, png::ColorType::Rgb, &rgb)
        .map_err(|e| format!("plot: {e}"))
}
