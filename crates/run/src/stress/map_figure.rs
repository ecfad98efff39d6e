//! An error map as a figure: the 64 × 64 cells on their real axes (log scale where the plane
//! spans decades), a colour bar that names every colour the heatmap uses (exact, 1 …
//! [`SCALE_LSB`] LSB, beyond, NaN/Inf), and a title with the variant, the model and the
//! device. A map without error is black, so the subtitle counts the cells of each colour: a
//! black square then reads "4096 of 4096 cells exact", not as a picture that failed to draw.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::maps::{x_axis, y_axis, Map, SCALE_LSB, SIZE};
use crate::compare::heatmap::{error_colour, BEYOND, EXACT, NON_FINITE};
use crate::plot_png::{plot_error, FONT};

/// The figure's size in pixels.
pub const WIDTH: u32 = 900;
/// The figure's size in pixels.
pub const HEIGHT: u32 = 640;
/// The colour bar's strip on the right.
const BAR_WIDTH: u32 = 170;

fn rgb(c: [u8; 4]) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// How many cells show each class of error: exact, 1 … scale LSB, beyond, NaN/Inf.
fn counts(map: &Map) -> [usize; 4] {
    let mut n = [0; 4];
    for p in &map.image.pixels {
        let k = match *p {
            EXACT => 0,
            BEYOND => 2,
            NON_FINITE => 3,
            _ => 1,
        };
        n[k] += 1;
    }
    n
}

/// `1e-6`, `1e3`: a power of ten as the axis shows it; other values in short scientific form.
fn decade_label(v: &f64) -> String {
    let e = v.log10();
    if (e - e.round()).abs() < 1e-6 {
        format!("1e{}", e.round() as i32)
    } else {
        format!("{v:.0e}")
    }
}

/// The map as a PNG figure of [`WIDTH`] × [`HEIGHT`].
pub fn png(map: &Map) -> Result<Vec<u8>, String> {
    let [exact, small, beyond, non_finite] = counts(map);
    let cells = SIZE * SIZE;
    let (model, source) = if map.model == "gpu" {
        ("the GPU", format!("probe mode, f32, on {}", map.device))
    } else {
        (
            "the f16 model",
            "the reference's f16 model: every operation rounded to f16, on the CPU (no device)"
                .to_owned(),
        )
    };
    let title = format!(
        "{}: {model} against the f64 model, {} plane",
        map.variant, map.plane
    );
    let tally = format!(
        "{exact} of {cells} cells exact, {small} within 1–{SCALE_LSB} LSB, {beyond} beyond {SCALE_LSB} LSB, {non_finite} NaN or Inf"
    );
    crate::plot_png::png(WIDTH, HEIGHT, |root| {
        let root = root
            .titled(&title, (FONT, 22))
            .map_err(plot_error)?
            .titled(&source, (FONT, 14))
            .map_err(plot_error)?
            .titled(&tally, (FONT, 14))
            .map_err(plot_error)?;
        let (left, right) = root.split_horizontally(WIDTH - BAR_WIDTH);
        cells_chart(&left, map)?;
        colour_bar(&right)
    })
}

/// The cells on the plane's axes: cell (i, j) covers half a step either side of its x (log)
/// and its angle.
fn cells_chart(area: &DrawingArea<BitMapBackend<'_>, Shift>, map: &Map) -> Result<(), String> {
    let (lo, hi, x_desc) = x_axis(map.plane);
    let step = (hi - lo) / f64::from(SIZE - 1);
    let degrees = 90.0 / f64::from(SIZE - 1);
    let x_range = 10f64.powf(lo - step / 2.0)..10f64.powf(hi + step / 2.0);
    let y_range = -degrees / 2.0..90.0 + degrees / 2.0;
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(50)
        .y_label_area_size(64)
        .build_cartesian_2d(x_range.log_scale(), y_range)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(x_desc)
        .y_desc(y_axis(map.plane))
        .x_label_formatter(&decade_label)
        .y_label_formatter(&|v| format!("{v:.0}°"))
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 15))
        .draw()
        .map_err(plot_error)?;
    let rects = (0..SIZE).flat_map(|i| {
        (0..SIZE).map(move |j| {
            let x = lo + step * f64::from(i);
            let y = degrees * f64::from(j);
            let colour = rgb(map.image.get(i, j));
            Rectangle::new(
                [
                    (10f64.powf(x - step / 2.0), y - degrees / 2.0),
                    (10f64.powf(x + step / 2.0), y + degrees / 2.0),
                ],
                colour.filled(),
            )
        })
    });
    chart.draw_series(rects).map_err(plot_error)?;
    Ok(())
}

/// The colour bar: NaN/Inf and "beyond" as boxes on top, the ramp from [`SCALE_LSB`] down to
/// 1 LSB, and exact at the bottom, each labelled.
fn colour_bar(area: &DrawingArea<BitMapBackend<'_>, Shift>) -> Result<(), String> {
    let text = (FONT, 14).into_font().color(&BLACK);
    let (x0, x1) = (12, 40);
    let label_x = x1 + 8;
    area.draw(&Text::new("error against f64", (x0, 14), text.clone()))
        .map_err(plot_error)?;
    area.draw(&Text::new("(8-bit codes, LSB)", (x0, 32), text.clone()))
        .map_err(plot_error)?;
    let mut y = 62;
    let boxed = |y: i32, colour: [u8; 4], label: &str| -> Result<(), String> {
        area.draw(&Rectangle::new(
            [(x0, y), (x1, y + 22)],
            rgb(colour).filled(),
        ))
        .map_err(plot_error)?;
        area.draw(&Rectangle::new([(x0, y), (x1, y + 22)], BLACK))
            .map_err(plot_error)?;
        area.draw(&Text::new(label.to_owned(), (label_x, y + 4), text.clone()))
            .map_err(plot_error)
    };
    boxed(y, NON_FINITE, "NaN or ±Inf")?;
    y += 32;
    boxed(y, BEYOND, &format!("> {SCALE_LSB} LSB"))?;
    y += 36;
    // The ramp, one band per LSB, SCALE_LSB at the top.
    let band = 16;
    for k in (1..=SCALE_LSB).rev() {
        let top = y + (SCALE_LSB - k) as i32 * band;
        area.draw(&Rectangle::new(
            [(x0, top), (x1, top + band)],
            rgb(error_colour(k, SCALE_LSB)).filled(),
        ))
        .map_err(plot_error)?;
        if [1, 4, 8, 12, 16].contains(&k) {
            area.draw(&Text::new(
                format!("{k} LSB"),
                (label_x, top + 1),
                text.clone(),
            ))
            .map_err(plot_error)?;
        }
    }
    let bottom = y + SCALE_LSB as i32 * band;
    area.draw(&Rectangle::new([(x0, y), (x1, bottom)], BLACK))
        .map_err(plot_error)?;
    boxed(bottom + 12, EXACT, "0 (exact)")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::image::Image;

    fn map_of(pixels: &[([u8; 4], usize)]) -> Map {
        let mut image = Image::<u8>::new(SIZE, SIZE);
        let mut at = 0;
        for (colour, n) in pixels {
            for p in &mut image.pixels[at..at + n] {
                *p = *colour;
            }
            at += n;
        }
        Map {
            name: "canonical.light.gpu.png".into(),
            variant: "canonical".into(),
            plane: "light",
            model: "gpu",
            device: "llvmpipe".into(),
            image,
        }
    }

    /// The tally under the title counts each class of cell, so that a black (all exact) map
    /// says what it is.
    #[test]
    fn the_tally_counts_each_class_of_cell() {
        let cells = (SIZE * SIZE) as usize;
        assert_eq!(counts(&map_of(&[(EXACT, cells)])), [cells, 0, 0, 0]);
        let mixed = map_of(&[
            (NON_FINITE, 3),
            (BEYOND, 5),
            (error_colour(1, SCALE_LSB), 7),
            (error_colour(SCALE_LSB, SCALE_LSB), 11),
            (EXACT, cells - 26),
        ]);
        assert_eq!(counts(&mixed), [cells - 26, 18, 5, 3]);
    }

    /// The figure is a PNG of the figure's size, not of the map's 64 × 64 cells.
    #[test]
    fn an_error_map_is_drawn_as_a_figure_of_its_size() {
        let bytes = png(&map_of(&[(EXACT, (SIZE * SIZE) as usize)])).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        let reader = decoder.read_info().unwrap();
        let info = reader.info();
        assert_eq!((info.width, info.height), (WIDTH, HEIGHT));
    }
}
