//! The fitted exponent's error against 4α's and the optimum's, as a PNG (plotters, on
//! `crate::plot_png`'s canvas).

use plotters::prelude::*;

use crate::plot_png::{plot_error, FONT};
use halfway::exponent::{fitted, lobe_difference, log_spaced, optimal};

const WIDTH: u32 = 900;
const HEIGHT: u32 = 600;

/// A line: its legend, its colour, its points.
type Series = (&'static str, RGBColor, Vec<(f64, f64)>);

/// Max lobe difference against α (log–log) for 4α, the fit and the optimum, PNG-encoded.
pub fn png() -> Result<Vec<u8>, String> {
    let alphas = log_spaced(31);
    let series: [Series; 3] = [
        (
            "4α (the seed's rule)",
            BLUE,
            alphas
                .iter()
                .map(|&a| (a, lobe_difference(a, 4.0 * a)))
                .collect(),
        ),
        (
            "fitted: 4α + 1.3137 + 1.0428/α",
            RED,
            alphas
                .iter()
                .map(|&a| (a, lobe_difference(a, fitted(a))))
                .collect(),
        ),
        (
            "optimal α'",
            BLACK,
            alphas
                .iter()
                .map(|&a| (a, lobe_difference(a, optimal(a))))
                .collect(),
        ),
    ];
    crate::plot_png::png(WIDTH, HEIGHT, |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(
                "Phong (R·V)^α against Blinn–Phong (N·H)^α', normal incidence",
                (FONT, 22),
            )
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d((0.9..1100.0).log_scale(), (3e-5..0.4).log_scale())
            .map_err(plot_error)?;
        chart
            .configure_mesh()
            .x_desc("Phong exponent α (log scale)")
            .y_desc("max lobe difference over the hemisphere (log scale)")
            .label_style((FONT, 16))
            .draw()
            .map_err(plot_error)?;
        for (label, colour, points) in series {
            chart
                .draw_series(LineSeries::new(points, colour.stroke_width(2)))
                .map_err(plot_error)?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FONT, 16))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(plot_error)?;
        Ok(())
    })
}
