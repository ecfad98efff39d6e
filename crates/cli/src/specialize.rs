//! `halfway specialize [--scene S.toml] [--constant NAME=VALUE]... IN... -o OUT [--to LANG]
//! [--report] [--json]`: parses arguments, calls `halfway::specialize` (through the scene's
//! values), writes and prints what it returns. Nothing is written unless everything
//! succeeded.

use std::path::Path;

use halfway::specialize::{stats, Specialization, SpecializationReport};
use halfway::{Diagnostics, Language, Parsed, Source, Target};
use halfway_run::scene::Scene;
use halfway_run::specialized;
use halfway_run::uniforms::ClipDepth;

use crate::input::{self, FrontArgs};
use crate::translate::TargetArg;

#[derive(clap::Args)]
pub struct Args {
    /// One shader, or a vertex and a fragment shader (specialised together).
    #[arg(required = true, num_args = 1..=2)]
    inputs: Vec<String>,
    /// Output file for one input (its extension names the target unless --to does); a folder
    /// for a pair (files named after the inputs, e.g. `blinn_phong.frag.spv`).
    #[arg(short, long)]
    output: String,
    /// Target language (needed for a pair).
    #[arg(long, value_enum)]
    to: Option<TargetArg>,
    /// Scene file (TOML): every uniform it sets is fixed, except those in its `dynamic` list;
    /// its `[constants]` table fixes uniforms and overrides by name.
    #[arg(long)]
    scene: Option<String>,
    /// Fix a uniform or an override: NAME=VALUE, VALUE a number, `true`/`false`, or `1,0,0`.
    #[arg(long = "constant", value_name = "NAME=VALUE", value_parser = Specialization::parse_assignment)]
    constants: Vec<halfway::specialize::Constant>,
    /// Print what was removed and what it saved, per stage.
    #[arg(long)]
    report: bool,
    /// Print the same as JSON on stdout.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    front: FrontArgs,
}

/// One stage's outcome, as `--json` prints it.
#[derive(serde::Serialize)]
struct StageReport {
    input: String,
    output: String,
    #[serde(flatten)]
    report: SpecializationReport,
    generic: stats::Counts,
    specialized: stats::Counts,
}

fn target_of(args: &Args) -> Result<Target, String> {
    if let Some(to) = args.to {
        return Ok(to.target());
    }
    if args.inputs.len() > 1 {
        return Err("a pair is written to a folder: name the target with --to".into());
    }
    Target::from_file_name(&args.output).ok_or_else(|| {
        format!(
            "cannot tell the target language from `{}`: use --to",
            args.output
        )
    })
}

/// Prints each diagnostic against the text of the file it names.
fn report_all(diagnostics: &Diagnostics, files: &[(&str, String)]) {
    for d in &diagnostics.0 {
        let text = files
            .iter()
            .find(|(name, _)| *name == d.file)
            .map(|(_, t)| t.as_str())
            .unwrap_or("");
        eprint!("{}", d.render(text, false));
    }
}

pub fn run(args: Args) -> i32 {
    let target = match target_of(&args) {
        Ok(t) => t,
        Err(message) => {
            eprintln!("error: {message}");
            return 2;
        }
    };
    let mut sources: Vec<Source> = Vec::new();
    for path in &args.inputs {
        match input::read_source(path) {
            Ok(s) => sources.push(s),
            Err(code) => return code,
        }
    }
    let mut files: Vec<(&str, String)> = sources
        .iter()
        .map(|s| (s.name.as_str(), s.display_text()))
        .collect();
    let scene = match &args.scene {
        Some(path) => match std::fs::read_to_string(path) {
            Ok(text) => {
                let scene = Scene::from_toml(path, &text);
                files.push((path.as_str(), text));
                match scene {
                    Ok(s) => Some(s),
                    Err(d) => {
                        report_all(&d.into(), &files);
                        return 1;
                    }
                }
            }
            Err(e) => {
                eprintln!("{path}: error: cannot read the scene: {e}");
                return 1;
            }
        },
        None => None,
    };
    let options = args.front.options(false);
    let parsed: Result<Vec<Parsed>, Diagnostics> = match sources.as_slice() {
        [one] => halfway::parse(one, &options).map(|p| vec![p]),
        [vert, frag] => halfway::parse_pair(vert, frag, &options).map(|(v, f)| vec![v, f]),
        _ => unreachable!("clap takes one or two inputs"),
    };
    let parsed = match parsed {
        Ok(p) => p,
        Err(d) => {
            report_all(&d, &files);
            return 1;
        }
    };
    let outcome = specialize_all(&args, scene.as_ref(), &parsed, target);
    let stages = match outcome {
        Ok(s) => s,
        Err(d) => {
            report_all(&d, &files);
            return 1;
        }
    };
    for (stage, bytes) in &stages {
        if let Err(code) = input::write_output(&stage.output, bytes) {
            return code;
        }
    }
    let reports: Vec<&StageReport> = stages.iter().map(|(s, _)| s).collect();
    if args.json {
        match serde_json::to_string_pretty(&reports) {
            Ok(text) => {
                if let Err(code) = input::print(&(text + "\n")) {
                    return code;
                }
            }
            Err(e) => {
                eprintln!("error: cannot write JSON: {e}");
                return 1;
            }
        }
    } else if args.report {
        if let Err(code) = input::print(&table(&reports)) {
            return code;
        }
    }
    0
}

fn specialize_all(
    args: &Args,
    scene: Option<&Scene>,
    parsed: &[Parsed],
    target: Target,
) -> Result<Vec<(StageReport, Vec<u8>)>, Diagnostics> {
    let refs: Vec<&Parsed> = parsed.iter().collect();
    let mut spec = match (scene, &args.scene) {
        (Some(scene), Some(file)) => {
            let clip = if parsed.iter().any(|p| p.language() == Language::Hlsl) {
                ClipDepth::ZeroToOne
            } else {
                ClipDepth::MinusOneToOne
            };
            specialized::specialization(scene, file, &refs, clip)?
        }
        _ => Specialization::default(),
    };
    // The command line wins over the scene.
    spec.constants
        .retain(|c| !args.constants.iter().any(|a| a.name == c.name));
    spec.constants.extend(args.constants.iter().cloned());
    let done: Vec<(Parsed, SpecializationReport)> = match refs.as_slice() {
        [one] => vec![halfway::specialize::specialize_reported(one, &spec, true)?],
        [vert, frag] => {
            let (v, f) = halfway::specialize::specialize_pair_reported(vert, frag, &spec)?;
            vec![v, f]
        }
        _ => Vec::new(),
    };
    let mut out = Vec::new();
    for (generic, (special, report)) in parsed.iter().zip(done) {
        let bytes = halfway::write(&special, target)?.to_bytes();
        let output = if parsed.len() == 1 {
            args.output.clone()
        } else {
            let name = Path::new(generic.file())
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| "shader".into());
            Path::new(&args.output)
                .join(format!("{name}.{}", target.extension()))
                .display()
                .to_string()
        };
        out.push((
            StageReport {
                input: generic.file().to_owned(),
                output,
                report,
                generic: stats::counts(generic)?,
                specialized: stats::counts(&special)?,
            },
            bytes,
        ));
    }
    Ok(out)
}

fn table(reports: &[&StageReport]) -> String {
    let mut s = String::new();
    for r in reports {
        s += &format!("{} -> {}\n", r.input, r.output);
        s += &format!(
            "  folded: {} uniform(s) [{}], {} override(s) [{}]\n",
            r.report.folded_uniforms.len(),
            r.report.folded_uniforms.join(", "),
            r.report.folded_overrides.len(),
            r.report.folded_overrides.join(", ")
        );
        s += &format!(
            "  removed: {} branch(es), {} dead store(s), {} local(s), uniform members [{}]\n",
            r.report.removed.branches,
            r.report.removed.stores,
            r.report.removed.locals,
            r.report.removed_members.join(", ")
        );
        s += "  | | generic | specialised | ratio |\n  | --- | --- | --- | --- |\n";
        let row = |name: &str, g: Option<f64>, sp: Option<f64>| {
            let show = |v: Option<f64>| v.map_or("-".to_owned(), |v| v.to_string());
            let ratio = match (g, sp) {
                (Some(g), Some(sp)) if g > 0.0 => format!("{:.2}", sp / g),
                _ => "-".into(),
            };
            format!("  | {name} | {} | {} | {ratio} |\n", show(g), show(sp))
        };
        let (g, sp) = (&r.generic, &r.specialized);
        let n = |v: usize| Some(v as f64);
        s += &row(
            "SPIR-V instructions",
            g.spirv_instructions.and_then(n),
            sp.spirv_instructions.and_then(n),
        );
        s += &row("naga expressions", n(g.expressions), n(sp.expressions));
        s += &row("naga statements", n(g.statements), n(sp.statements));
        s += &row(
            "uniform-block bytes",
            n(g.uniform_bytes as usize),
            n(sp.uniform_bytes as usize),
        );
        s += &row("varyings", n(g.varyings), n(sp.varyings));
        s += &row("attributes", n(g.attributes), n(sp.attributes));
    }
    s
}
