//! Time ratio against error as a PNG (plotters, on `crate::plot_png`'s canvas): one point
//! per variant at the largest size, labelled, with the Pareto front drawn through its points.
//!
//! Nothing may hide a point: the legend sits in a strip of its own under the chart, variants
//! that land on the same spot (canonical and `mediump` do: lavapipe ignores `mediump`) share
//! one label, and each label takes the first place around its point that covers no other
//! label and no point (`place`), with a leader line where it had to move away.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::BenchReport;
use crate::plot_png::{plot_error, FONT};

/// A row's x: 1 + its max LSB from the canonical image, so that 0 has a place on a log axis.
fn x(row: &super::Row) -> f64 {
    1.0 + row.canonical.max_lsb as f64
}

const WIDTH: u32 = 1000;
const HEIGHT: u32 = 740;
/// The legend's strip under the chart.
const LEGEND_HEIGHT: u32 = 44;
/// Points closer than this (pixels) are one spot with one label.
const SAME_SPOT: i32 = 4;
/// Half the side of the box a point's marker keeps free of labels.
const MARKER: i32 = 7;

/// A box in pixels: left, top, right, bottom.
type Rect = (i32, i32, i32, i32);

fn overlap(a: Rect, b: Rect) -> i64 {
    let w = (a.2.min(b.2) - a.0.max(b.0)).max(0) as i64;
    let h = (a.3.min(b.3) - a.1.max(b.1)).max(0) as i64;
    w * h
}

/// Where a `w` × `h` label of the point at `p` goes: the first of a ring of places around it,
/// nearest first, inside `bounds` and clear of `taken` (labels and markers); else the place
/// that covers least. Returns the label's box and whether it left its point's side (then a
/// leader line joins them).
fn place(p: (i32, i32), (w, h): (i32, i32), bounds: Rect, taken: &[Rect]) -> (Rect, bool) {
    let mut best: Option<(i64, Rect, bool)> = None;
    for (ring, d) in [9, 20, 34, 50, 72, 100].into_iter().enumerate() {
        let candidates = [
            (p.0 + d, p.1 - h - d / 2),
            (p.0 + d, p.1 + d / 2),
            (p.0 - w - d, p.1 - h - d / 2),
            (p.0 - w - d, p.1 + d / 2),
            (p.0 - w / 2, p.1 - h - d),
            (p.0 - w / 2, p.1 + d),
        ];
        for (x0, y0) in candidates {
            let r = (x0, y0, x0 + w, y0 + h);
            let inside = r.0 >= bounds.0 && r.1 >= bounds.1 && r.2 <= bounds.2 && r.3 <= bounds.3;
            if !inside {
                continue;
            }
            let covered: i64 = taken.iter().map(|t| overlap(r, *t)).sum();
            if covered == 0 {
                return (r, ring > 0);
            }
            if best.is_none_or(|(c, _, _)| covered < c) {
                best = Some((covered, r, ring > 0));
            }
        }
    }
    best.map(|(_, r, far)| (r, far))
        .unwrap_or(((p.0 + 6, p.1 - h - 3, p.0 + 6 + w, p.1 - 3), false))
}

/// Ticks of the time ratio's log axis: 1, 1.5, 2, 3, 4, 6, 8, 12, … up to `max`.
fn ratio_ticks(max: f64) -> Vec<f64> {
    let mut ticks = vec![1.0, 1.5];
    let mut t = 2.0;
    while t <= max {
        ticks.extend([t, t * 1.5]);
        t *= 2.0;
    }
    ticks.retain(|t| *t <= max);
    ticks
}

/// The plot of `report`'s largest size, PNG-encoded.
pub fn png(report: &BenchReport) -> Result<Vec<u8>, String> {
    let size = report.sizes.iter().copied().max().unwrap_or(0);
    let rows: Vec<_> = report.rows.iter().filter(|r| r.size == size).collect();
    crate::plot_png::png(WIDTH, HEIGHT, |root| {
        let (top, strip) = root.split_vertically(HEIGHT - LEGEND_HEIGHT);
        let max_err = rows
            .iter()
            .map(|r| r.canonical.max_lsb as f64)
            .fold(1.0, f64::max);
        let max_ratio = rows
            .iter()
            .map(|r| r.timing.ratio)
            .filter(|x| x.is_finite())
            .fold(1.0, f64::max);
        let x_max = (max_err + 1.0) * 1.6;
        // Ticks at 0, 1, 2, 4, … LSB (x = 1 + LSB).
        let ticks: Vec<f64> = std::iter::once(1.0)
            .chain((0..12).map(|k| 1.0 + f64::from(1u32 << k)))
            .filter(|t| *t <= x_max)
            .collect();
        let mut chart = ChartBuilder::on(&top)
            .caption(
                format!(
                    "halfway bench: every variant at {size}×{size} on {}",
                    report.device
                ),
                (FONT, 22),
            )
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(
                (0.8..x_max).log_scale().with_key_points(ticks),
                (0.8..max_ratio * 1.25)
                    .log_scale()
                    .with_key_points(ratio_ticks(max_ratio * 1.25)),
            )
            .map_err(plot_error)?;
        chart
            .configure_mesh()
            .x_desc("max error against the canonical f64 image (8-bit codes, LSB; log scale of 1 + LSB)")
            .y_desc("GPU time / the flat-colour floor's, same size (×, log scale)")
            .y_label_formatter(&|v| format!("{v}×"))
            .x_label_formatter(&|v| format!("{}", (v - 1.0).round()))
            .label_style((FONT, 15))
            .axis_desc_style((FONT, 15))
            .light_line_style(WHITE)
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
            .map_err(plot_error)?;
        chart
            .draw_series(LineSeries::new(
                vec![(0.8, 1.0), (x_max, 1.0)],
                BLACK.mix(0.5).stroke_width(2),
            ))
            .map_err(plot_error)?;
        // One spot per group of points that coincide on the canvas.
        let mut spots: Vec<((i32, i32), bool, Vec<String>)> = Vec::new();
        for row in &rows {
            let p = chart.backend_coord(&(x(row), row.timing.ratio));
            match spots
                .iter_mut()
                .find(|(q, _, _)| (q.0 - p.0).abs() <= SAME_SPOT && (q.1 - p.1).abs() <= SAME_SPOT)
            {
                Some((_, pareto, names)) => {
                    *pareto |= row.pareto;
                    names.push(row.variant.clone());
                }
                None => spots.push((p, row.pareto, vec![row.variant.clone()])),
            }
        }
        for (p, pareto, _) in &spots {
            let colour = if *pareto { RED } else { BLUE };
            root.draw(&Circle::new(*p, 5, colour.filled()))
                .map_err(plot_error)?;
        }
        let (xs, ys) = chart.plotting_area().get_pixel_range();
        let bounds = (xs.start + 2, ys.start + 2, xs.end - 2, ys.end - 2);
        let mut taken: Vec<Rect> = spots
            .iter()
            .map(|((x, y), _, _)| (x - MARKER, y - MARKER, x + MARKER, y + MARKER))
            .collect();
        let font = (FONT, 14).into_font().color(&BLACK);
        for (p, _, names) in &spots {
            let label = names.join(", ");
            let (w, h) = root.estimate_text_size(&label, &font).map_err(plot_error)?;
            let (r, far) = place(*p, (w as i32, h as i32), bounds, &taken);
            if far {
                let to = ((r.0 + r.2) / 2, if r.1 > p.1 { r.1 } else { r.3 });
                root.draw(&PathElement::new(vec![*p, to], BLACK.mix(0.7)))
                    .map_err(plot_error)?;
            }
            root.draw(&Text::new(label, (r.0, r.1), font.clone()))
                .map_err(plot_error)?;
            taken.push(r);
        }
        legend(&strip)
    })
}

/// The legend, in its own strip so that it covers nothing.
fn legend(strip: &DrawingArea<BitMapBackend<'_>, Shift>) -> Result<(), String> {
    let font = (FONT, 15).into_font().color(&BLACK);
    let y = 14;
    let mut x = 90;
    let mut entry = |mark: &dyn Fn(i32) -> Result<(), String>, label: &str| {
        mark(x)?;
        strip
            .draw(&Text::new(label.to_owned(), (x + 28, y - 8), font.clone()))
            .map_err(plot_error)?;
        let (w, _) = strip.estimate_text_size(label, &font).map_err(plot_error)?;
        x += 28 + w as i32 + 30;
        Ok::<(), String>(())
    };
    let line = |colour: RGBAColor| {
        move |x: i32| {
            strip
                .draw(&PathElement::new(
                    vec![(x, y), (x + 20, y)],
                    colour.stroke_width(2),
                ))
                .map_err(plot_error)
        }
    };
    let dot = |colour: RGBColor| {
        move |x: i32| {
            strip
                .draw(&Circle::new((x + 10, y), 5, colour.filled()))
                .map_err(plot_error)
        }
    };
    entry(&line(RED.to_rgba()), "Pareto front")?;
    entry(&dot(RED), "variant on the front")?;
    entry(&dot(BLUE), "variant off it")?;
    entry(&line(BLACK.mix(0.5)), "floor: constant colour (1×)")?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Crowded points (a column of markers 12 px apart, as canonical, `rsqrt` and `exp2`
    /// stand at 1 LSB): every label lands inside the chart and covers no marker and no other
    /// label.
    #[test]
    fn labels_take_a_free_place_inside_the_chart() {
        let bounds = (0, 0, 600, 400);
        let points: Vec<(i32, i32)> = (0..8).map(|k| (40, 100 + 12 * k)).collect();
        let mut taken: Vec<Rect> = points
            .iter()
            .map(|(x, y)| (x - MARKER, y - MARKER, x + MARKER, y + MARKER))
            .collect();
        for p in &points {
            let (r, _) = place(*p, (90, 14), bounds, &taken);
            assert!(r.0 >= 0 && r.1 >= 0 && r.2 <= 600 && r.3 <= 400, "{r:?}");
            for t in &taken {
                assert_eq!(overlap(r, *t), 0, "label {r:?} covers {t:?}");
            }
            taken.push(r);
        }
    }

    /// A point at the chart's right edge gets its label on the left, inside.
    #[test]
    fn a_label_at_the_edge_stays_inside() {
        let (r, _) = place((595, 200), (120, 14), (0, 0, 600, 400), &[]);
        assert!(r.2 <= 600 && r.0 >= 0, "{r:?}");
    }
}
