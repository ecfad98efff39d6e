//! Time ratio against error as a PNG (plotters): one point per variant at the largest size,
//! labelled, with the Pareto front drawn through its points.
//!
//! plotters draws text with a TrueType font it is handed (its `ab_glyph` back end: pure Rust,
//! no fontconfig); halfway reads DejaVu Sans (Debian's `fonts-dejavu-core`, which
//! `scripts/setup.sh` installs) at run time rather than embedding a font in the binary.

use std::sync::OnceLock;

use plotters::prelude::*;

use super::Report;

/// Where Debian (and most distributions) put DejaVu Sans.
const FONT_PATHS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
];

const FONT: &str = "sans-serif";

pub(crate) fn register_font() -> Result<(), String> {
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

/// A row's x: 1 + its max LSB from the canonical image, so that 0 has a place on a log axis.
fn x(row: &super::Row) -> f64 {
    1.0 + row.canonical.max_lsb as f64
}

const WIDTH: u32 = 1000;
const HEIGHT: u32 = 700;

/// The plot of `report`'s largest size, PNG-encoded.
pub fn png(report: &Report) -> Result<Vec<u8>, String> {
    register_font()?;
    let size = report.sizes.iter().copied().max().unwrap_or(0);
    let rows: Vec<_> = report.rows.iter().filter(|r| r.size == size).collect();
    let mut rgb = vec![0u8; (WIDTH * HEIGHT * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (WIDTH, HEIGHT)).into_drawing_area();
        let e = |e: DrawingAreaErrorKind<_>| format!("plot: {e}");
        root.fill(&WHITE).map_err(e)?;
        let max_err = rows
            .iter()
            .map(|r| r.canonical.max_lsb as f64)
            .fold(1.0, f64::max);
        let max_ratio = rows
            .iter()
            .map(|r| r.timing.ratio)
            .filter(|x| x.is_finite())
            .fold(1.0, f64::max);
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("halfway bench, {size}×{size} on {}", report.device),
                (FONT, 24),
            )
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(
                (0.8..(max_err + 1.0) * 1.6).log_scale(),
                0.9..max_ratio * 1.1,
            )
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("1 + max error against the canonical f64 image (LSB of 8 bits), log scale")
            .y_desc("GPU time / flat-colour floor")
            .label_style((FONT, 16))
            .draw()
            .map_err(e)?;
        let mut front: Vec<(f64, f64)> = rows
            .iter()
            .filter(|r| r.pareto)
            .map(|r| (x(r), r.timing.ratio))
            .collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.total_cmp(&a.1)));
        chart
            .draw_series(LineSeries::new(front, RED.stroke_width(2)))
            .map_err(e)?
            .label("Pareto front")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(2)));
        chart
            .draw_series(LineSeries::new(
                vec![(0.8, 1.0), ((max_err + 1.0) * 1.6, 1.0)],
                BLACK.mix(0.4),
            ))
            .map_err(e)?
            .label("floor (constant colour)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.mix(0.4)));
        for row in &rows {
            let at = (x(row), row.timing.ratio);
            let colour = if row.pareto { RED } else { BLUE };
            // The label sits beside its point, not on it.
            let point = EmptyElement::at(at)
                + Circle::new((0, 0), 5, colour.filled())
                + Text::new(
                    row.variant.clone(),
                    (8, -16),
                    (FONT, 14).into_font().color(&BLACK),
                );
            chart.draw_series(std::iter::once(point)).map_err(e)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .label_font((FONT, 16))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(e)?;
        root.present().map_err(e)?;
    }
    rgb_png(WIDTH, HEIGHT, rgb)
}

/// The RGB buffer a plotters bitmap backend drew into, as PNG bytes (every plot here).
pub(crate) fn rgb_png(width: u32, height: u32, rgb: Vec<u8>) -> Result<Vec<u8>, String> {
    let image = image::RgbImage::from_raw(width, height, rgb)
        .ok_or_else(|| "plot: wrong buffer size".to_string())?;
    let mut png = Vec::new();
    image
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .map_err(|e| format!("plot: cannot encode PNG: {e}"))?;
    Ok(png)
}
