//! The fitted exponent's error against 4α's and the optimum's, as a PNG (plotters; the font
//! as `crate::bench::plot` loads it).

use plotters::prelude::*;

use halfway::exponent::{fitted, lobe_difference, log_spaced, optimal};

const WIDTH: u32 = 900;
const HEIGHT: u32 = 600;
const FONT: &str = "sans-serif";

/// A line: its legend, its colour, its points.
type Series = (&'static str, RGBColor, Vec<(f64, f64)>);

/// Max lobe difference against α (log–log) for 4α, the fit and the optimum, PNG-encoded.
pub fn png() -> Result<Vec<u8>, String> {
    crate::bench::plot::register_font()?;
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
    let mut rgb = vec![0u8; (WIDTH * HEIGHT * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (WIDTH, HEIGHT)).into_drawing_area();
        let e = |e: DrawingAreaErrorKind<_>| format!("plot: {e}");
        root.fill(&WHITE).map_err(e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "Phong (R·V)^α against Blinn–Phong (N·H)^α', normal incidence",
                (FONT, 22),
            )
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d((0.9..1100.0).log_scale(), (3e-5..0.4).log_scale())
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("Phong exponent α (log scale)")
            .y_desc("max lobe difference over the hemisphere (log scale)")
            .label_style((FONT, 16))
            .draw()
            .map_err(e)?;
        for (label, colour, points) in series {
            chart
                .draw_series(LineSeries::new(points, colour.stroke_width(2)))
                .map_err(e)?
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
            .map_err(e)?;
        root.present().map_err(e)?;
    }
    crate::bench::plot::rgb_png(WIDTH, HEIGHT, rgb)
}
