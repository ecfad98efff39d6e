//! Time ratio against error as a PNG (plotters, on `crate::plot_png`'s canvas): one point
//! per variant at the largest size, labelled, with the Pareto front drawn through its points.

use plotters::prelude::*;

use super::BenchReport;
use crate::plot_png::{plot_error, FONT};

/// A row's x: 1 + its max LSB from the canonical image, so that 0 has a place on a log axis.
fn x(row: &super::Row) -> f64 {
    1.0 + row.canonical.max_lsb as f64
}

const WIDTH: u32 = 1000;
const HEIGHT: u32 = 700;

/// The plot of `report`'s largest size, PNG-encoded.
pub fn png(report: &BenchReport) -> Result<Vec<u8>, String> {
    let size = report.sizes.iter().copied().max().unwrap_or(0);
    let rows: Vec<_> = report.rows.iter().filter(|r| r.size == size).collect();
    crate::plot_png::png(WIDTH, HEIGHT, |root| {
        let max_err = rows
            .iter()
            .map(|r| r.canonical.max_lsb as f64)
            .fold(1.0, f64::max);
        let max_ratio = rows
            .iter()
            .map(|r| r.timing.ratio)
            .filter(|x| x.is_finite())
            .fold(1.0, f64::max);
        let mut chart = ChartBuilder::on(root)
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
            .map_err(plot_error)?;
        chart
            .configure_mesh()
            .x_desc("1 + max error against the canonical f64 image (LSB of 8 bits), log scale")
            .y_desc("GPU time / flat-colour floor")
            .label_style((FONT, 16))
            .draw()
            .map_err(plot_error)?;
        let mut front: Vec<(f64, f64)> = rows
            .iter()
            .filter(|r| r.pareto)
            .map(|r| (x(r), r.timing.ratio))
            .collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.total_cmp(&a.1)));
        chart
            .draw_series(LineSeries::new(front, RED.stroke_width(2)))
            .map_err(plot_error)?
            .label("Pareto front")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(2)));
        chart
            .draw_series(LineSeries::new(
                vec![(0.8, 1.0), ((max_err + 1.0) * 1.6, 1.0)],
                BLACK.mix(0.4),
            ))
            .map_err(plot_error)?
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
            chart
                .draw_series(std::iter::once(point))
                .map_err(plot_error)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .label_font((FONT, 16))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(plot_error)?;
        Ok(())
    })
}
