//! A benchmark [`BenchReport`] as text: the Markdown table (also what the terminal shows), CSV,
//! and the files of its folder (JSON and the plot beside them), which
//! [`crate::report_files::write_all`] writes all or nothing.

use std::fmt::Write as _;

use super::{BenchReport, Row, Timing};

fn pct(x: f64) -> String {
    format!("{:.2}%", 100.0 * x)
}

/// The report as Markdown: per size, one table row per variant and the floor, then the
/// recommendations.
pub fn markdown(report: &BenchReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Device: {}; {} timed frames after {} warm-up, interleaved; GPU time by timestamps around the render pass.\n",
        report.device, report.frames, report.warmup
    );
    for &size in &report.sizes {
        let _ = writeln!(s, "### {size}×{size}\n");
        s += "| variant | pipeline ms | GPU median ms | spread | × floor | own max LSB | own exact | vs canonical: max LSB | within 1 LSB | RMSE | PSNR dB | vs canonical's render: max LSB | NaN/Inf | front |\n";
        s += "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
        for floor in report.floor.iter().filter(|f| f.size == size) {
            let t = &floor.timing;
            let _ = writeln!(
                s,
                "| floor (constant colour) | {:.1} | {:.3} | {} | 1.00 | – | – | – | – | – | – | – | – | |",
                t.pipeline_ms,
                t.median_ms,
                pct(t.spread())
            );
        }
        for row in report.rows.iter().filter(|r| r.size == size) {
            let _ = writeln!(
                s,
                "| {} | {:.1} | {:.3} | {} | {:.2} | {} | {} | {} | {} | {:.2e} | {:.1} | {} | {} | {} |",
                row.variant,
                row.timing.pipeline_ms,
                row.timing.median_ms,
                pct(row.timing.spread()),
                row.timing.ratio,
                row.own.max_lsb,
                pct(row.own.share_exact),
                row.canonical.max_lsb,
                pct(row.canonical.share_within_1_lsb),
                row.canonical.rmse,
                row.canonical.psnr_db,
                row.canonical_render_lsb,
                row.float.nan_inf(),
                if row.pareto { "◆" } else { "" }
            );
        }
        s += "\n";
        for r in report.recommendations.iter().filter(|r| r.size == size) {
            let _ = match (&r.variant, r.ratio) {
                (Some(v), Some(ratio)) => writeln!(
                    s,
                    "- within {} LSB of the canonical image: **{v}** ({ratio:.2}× the floor)",
                    r.budget_lsb
                ),
                _ => writeln!(
                    s,
                    "- within {} LSB of the canonical image: no variant",
                    r.budget_lsb
                ),
            };
        }
        s += "\n";
    }
    if !report.messages.is_empty() {
        let _ = writeln!(s, "Validation messages: {}\n", report.messages.len());
    }
    s
}

const CSV_HEADER: &str = "variant,size,pipeline_ms,gpu_median_ms,gpu_q1_ms,gpu_q3_ms,frames,ratio_to_floor,own_max_lsb,own_share_exact,own_share_within_1_lsb,own_rmse,own_psnr_db,canonical_max_lsb,canonical_share_exact,canonical_share_within_1_lsb,canonical_rmse,canonical_psnr_db,canonical_render_lsb,nan,inf,pareto";

fn timing_cells(t: &Timing) -> String {
    format!(
        "{},{},{},{},{},{}",
        t.pipeline_ms, t.median_ms, t.q1_ms, t.q3_ms, t.frames, t.ratio
    )
}

/// An empty cell where nothing was counted.
fn count(n: Option<u64>) -> String {
    n.map(|n| n.to_string()).unwrap_or_default()
}

fn row_line(row: &Row) -> String {
    format!(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        row.variant,
        row.size,
        timing_cells(&row.timing),
        row.own.max_lsb,
        row.own.share_exact,
        row.own.share_within_1_lsb,
        row.own.rmse,
        row.own.psnr_db,
        row.canonical.max_lsb,
        row.canonical.share_exact,
        row.canonical.share_within_1_lsb,
        row.canonical.rmse,
        row.canonical.psnr_db,
        row.canonical_render_lsb,
        count(row.float.nan_count),
        count(row.float.inf_count),
        row.pareto
    )
}

/// One line per variant and size, the floor's lines with empty error cells.
pub fn csv(report: &BenchReport) -> String {
    let mut s = String::from(CSV_HEADER);
    s += "\n";
    for floor in &report.floor {
        let _ = writeln!(
            s,
            "floor,{},{},,,,,,,,,,,,,,false",
            floor.size,
            timing_cells(&floor.timing)
        );
    }
    for row in &report.rows {
        s += &row_line(row);
        s += "\n";
    }
    s
}

/// Every file of a report, by name: `bench.md`, `bench.csv`, `bench.json`, `bench.png`.
pub fn files(report: &BenchReport) -> Result<Vec<(&'static str, Vec<u8>)>, String> {
    Ok(vec![
        ("bench.md", markdown(report).into_bytes()),
        ("bench.csv", csv(report).into_bytes()),
        (
            "bench.json",
            crate::report_files::json(report)?.into_bytes(),
        ),
        ("bench.png", super::plot::png(report)?),
    ])
}
