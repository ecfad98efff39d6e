//! The stress report as text: the tables (`stress.md`, what the CLI prints) and the JSON
//! (`stress.json`, with every record in full).

use super::{Counts, Point, RegionStats, StressReport, MODELS};
use crate::reference::FloatWidth;

/// The columns a table shows: the GPU, the f64 model and the chosen reduced precision.
fn shown(precision: FloatWidth) -> [usize; 3] {
    let reduced = if precision == FloatWidth::F16 { 3 } else { 2 };
    [0, 1, reduced]
}

fn counts(c: Counts) -> String {
    format!("{}/{}", c.nan, c.inf)
}

fn lsb(x: Option<u32>) -> String {
    x.map_or("–".into(), |x| x.to_string())
}

fn region_row(r: &RegionStats, cols: [usize; 3]) -> String {
    format!(
        "| {} | {} | {} | {} | {} | {} | {} | {} |\n",
        r.region,
        r.records,
        counts(r.counts[cols[0]]),
        counts(r.counts[cols[1]]),
        counts(r.counts[cols[2]]),
        lsb(r.max_lsb[cols[0]]),
        lsb(r.max_lsb[cols[2]]),
        r.worst[cols[0]].as_deref().unwrap_or("–"),
    )
}

/// A point's outcome in one model: `NaN`, `Inf`, `off (N LSB)` or `ok`.
fn said(p: &Point, m: usize) -> String {
    match (p.outcome[m], p.lsb[m]) {
        ("off", Some(e)) => format!("off ({e} LSB)"),
        (o, _) => o.into(),
    }
}

fn rgb(v: &[f64; 3]) -> String {
    format!("({:.4e}, {:.4e}, {:.4e})", v[0], v[1], v[2])
}

/// The report as Markdown: per variant, the regions, the failure modes and the points.
pub fn markdown(report: &StressReport) -> String {
    let cols = shown(report.precision);
    let names = cols.map(|c| MODELS[c]);
    let mut s = format!(
        "# halfway stress\n\n{} records on {}; NaN/Inf counts per model, max LSB (8-bit code) against the f64 model where both are finite.\n",
        report.records, report.device
    );
    for v in &report.variants {
        s += &format!(
            "\n## {}\n\n| region | records | {} NaN/Inf | {} NaN/Inf | {} NaN/Inf | {} max LSB | {} max LSB | {} worst record |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n",
            v.variant, names[0], names[1], names[2], names[0], names[2], names[0]
        );
        for r in &v.regions {
            s += &region_row(r, cols);
        }
        s += &region_row(&v.total, cols);
        if v.modes.is_empty() {
            s += "\nNo NaN, no Inf and nothing off in any model.\n";
            continue;
        }
        s += &format!(
            "\nFailure modes in all four models ({}):\n\n| failure mode | records | smallest record: what it tests |\n| --- | --- | --- |\n",
            MODELS.join(", ")
        );
        for m in &v.modes {
            s += &format!(
                "| {} {} | {} | {} ({}) |\n",
                m.model, m.kind, m.records, m.smallest.what, m.smallest.region
            );
        }
        let fails = |p: &&Point| cols.iter().any(|&c| p.outcome[c] != "ok");
        let points: Vec<&Point> = v.points.iter().filter(fails).collect();
        if points.is_empty() {
            continue;
        }
        s += &format!(
            "\nThe points where {}, {} or {} fails (NaN, Inf, or off: more than 1 LSB from a finite f64), on their smallest record:\n\n| point | {} | {} | {} | {} | {} output | f64 output |\n| --- | --- | --- | --- | --- | --- | --- |\n",
            names[0], names[1], names[2], MODELS[0], MODELS[1], MODELS[2], MODELS[3], MODELS[0]
        );
        for p in points {
            s += &format!(
                "| {} | {} | {} | {} | {} | {} | {} |\n",
                p.what,
                said(p, 0),
                said(p, 1),
                said(p, 2),
                said(p, 3),
                rgb(&p.values[0]),
                rgb(&p.values[1])
            );
        }
    }
    if !report.validation_messages.is_empty() {
        s += &format!(
            "\n{} validation messages:\n",
            report.validation_messages.len()
        );
        for m in &report.validation_messages {
            s += &format!("- {m}\n");
        }
    }
    s
}

/// `stress.md`, `stress.json` and the error maps' PNGs, for
/// [`crate::report_files::write_all`].
pub fn files(report: &StressReport) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut files = vec![
        ("stress.md".to_owned(), markdown(report).into_bytes()),
        (
            "stress.json".to_owned(),
            crate::report_files::json(report)?.into_bytes(),
        ),
    ];
    for map in &report.maps {
        files.push((map.name.clone(), super::maps::png(map)?));
    }
    Ok(files)
}
