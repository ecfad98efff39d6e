//! A tuning run as text and files: `tune.md` (what was tried, rejected and why, what the
//! winner saves), `tune.json` (what `halfway::build` reads back), and the winner's program
//! in every target.

use std::fmt::Write;

use super::TuneReport;
use crate::scene::{Scene, SceneVariant};
use crate::Error;
use halfway::emit::{self, CanonicalStage};
use halfway::{Target, Via};

/// The report as Markdown.
pub fn markdown(report: &TuneReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Device: {}; budget {} LSB from the canonical image (what the canonical program draws on this device); {}×{}; stress seed {}; {} timed frames, interleaved.\n",
        report.device, report.budget_lsb, report.size, report.size, report.seed, report.frames
    );
    let _ = writeln!(
        s,
        "**Winner: {}** at {:.2}× the floor; the canonical program {:.2}× ({:.0}% of its time saved).\n",
        report.winner,
        report.winner_ratio,
        report.canonical_ratio,
        100.0 * (1.0 - report.winner_ratio / report.canonical_ratio)
    );
    for a in &report.anchors {
        let _ = writeln!(
            s,
            "Against `{}` (compiled elsewhere, {} LSB from the canonical image, {} from the f64 model): {:.2}× the floor; the winner takes {:.2} of its time.\n",
            a.name,
            a.max_lsb,
            a.reference_lsb,
            a.ratio,
            report.winner_ratio / a.ratio
        );
    }
    s += "| candidate | scene max LSB | from the f64 model | stress in-range records | stress max LSB | × floor | verdict |\n";
    s += "| --- | --- | --- | --- | --- | --- | --- |\n";
    for t in &report.tried {
        let cell = |v: Option<String>| v.unwrap_or_else(|| "–".into());
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} |",
            t.variant,
            cell(t.scene_max_lsb.map(|l| l.to_string())),
            cell(t.scene_reference_lsb.map(|l| l.to_string())),
            cell(
                t.stress
                    .as_ref()
                    .map(|f| format!("{}/{}", f.in_range, f.records))
            ),
            cell(t.stress.as_ref().map(|f| f.max_lsb.to_string())),
            cell(t.ratio.map(|r| format!("{r:.2}"))),
            t.rejected.as_deref().unwrap_or("survived"),
        );
    }
    s += "\nThe search drops a choice that is over the budget alone before combining; choices not searched:\n";
    for (name, why) in &report.not_searched {
        let _ = writeln!(s, "- `{name}`: {why}");
    }
    if report.combinations_cut {
        s += "- the combinations were cut at the limit (`--max-combinations`)\n";
    }
    for m in &report.messages {
        let _ = writeln!(s, "- note: {m}");
    }
    s
}

/// `tune.md`, `tune.json`, and the winner's two stages in every target, named as `halfway
/// emit` names them (`blinn_phong.frag.wgsl`, ...), for `scene` through `via`.
pub fn files(
    report: &TuneReport,
    scene: &Scene,
    via: Via,
) -> Result<Vec<(String, Vec<u8>)>, Error> {
    let winner = report.winner_variant()?;
    let applied = winner.apply(scene)?;
    let (vert, frag, _) = crate::variant_program::stages(&winner, &applied, via)?;
    let stem = crate::program::program_name(applied.program);
    let Some(&(_, vert_name, frag_name)) = halfway::shaders::PROGRAMS.iter().find(|p| p.0 == stem)
    else {
        return Err(Error::Request(format!(
            "`tune` writes the GLSL programs; the scene asks for {stem}"
        )));
    };
    let stages = [(vert_name, vert), (frag_name, frag)].map(|(name, parsed)| CanonicalStage {
        name: name.to_owned(),
        source_name: name,
        parsed,
    });
    let emitted = emit::write_targets(&stages, &Target::ALL).map_err(|(_, d)| Error::Shader(d))?;
    let mut files = vec![
        ("tune.md".to_owned(), markdown(report).into_bytes()),
        (
            "tune.json".to_owned(),
            crate::report_files::json(report)
                .map_err(Error::Request)?
                .into_bytes(),
        ),
    ];
    files.extend(
        emitted
            .into_iter()
            .map(|e| (e.file_name, e.output.to_bytes())),
    );
    Ok(files)
}
