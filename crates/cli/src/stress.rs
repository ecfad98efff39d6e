//! `halfway stress [--variant V]... [--program P] [--precision f32|f16] [--domain FILE] [--out DIR] [--json]`:
//! parses arguments, runs `halfway_run::stress` and prints its tables.

use std::path::PathBuf;

use halfway::variant::Variant;
use halfway::Via;
use halfway_run::reference::FloatWidth;
use halfway_run::stress::{self, output, Domain, Options};

use crate::input::{self, ViaArg};

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
enum PrecisionArg {
    F32,
    F16,
}

#[derive(clap::Args)]
pub struct Args {
    /// A variant to stress (repeatable; `halfway variants` lists them). Default: canonical
    /// and stable.
    #[arg(long = "variant")]
    variants: Vec<String>,
    /// The program whose fragment stage is probed: blinn_phong, or hlsl (canonical and
    /// stable only).
    #[arg(long, default_value = "blinn_phong")]
    program: String,
    /// The reduced-precision reference model the tables show beside the GPU and f64.
    #[arg(long, value_enum, default_value_t = PrecisionArg::F32)]
    precision: PrecisionArg,
    /// A stress domain (TOML, the form of the built-in src/stress/domain.toml).
    #[arg(long)]
    domain: Option<PathBuf>,
    /// Folder for stress.md, stress.json and the error maps (PNG; created if missing).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print the report as JSON on stdout.
    #[arg(long)]
    json: bool,
    /// Which front end reads the GLSL shaders.
    #[arg(long, value_enum, default_value_t = ViaArg::Naga)]
    via: ViaArg,
    /// Vulkan device: an index or a name substring (default: lavapipe).
    #[arg(long)]
    device: Option<String>,
    /// Turn on the Vulkan validation layer and report its messages.
    #[arg(long)]
    validation: bool,
}

fn options(args: &Args) -> Result<Options, String> {
    let names: Vec<&str> = if args.variants.is_empty() {
        vec!["canonical", "stable"]
    } else {
        args.variants.iter().map(String::as_str).collect()
    };
    let mut variants = Vec::new();
    for name in names {
        let v = Variant::parse(name).map_err(|e| format!("error: {e}"))?;
        if variants.contains(&v) {
            return Err(format!("error: variant `{v}` is listed twice"));
        }
        variants.push(v);
    }
    let mut options = Options::new(variants);
    options.program = halfway_run::program::program_by_name(&args.program).ok_or_else(|| {
        format!(
            "error: unknown program `{}`: expected blinn_phong or hlsl",
            args.program
        )
    })?;
    if let Some(path) = &args.domain {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("{}: error: cannot read the domain: {e}", path.display()))?;
        options.domain = Domain::from_toml(&path.display().to_string(), &text)
            .map_err(|d| d.render(&text, false))?;
    }
    options.precision = match args.precision {
        PrecisionArg::F32 => FloatWidth::F32,
        PrecisionArg::F16 => FloatWidth::F16,
    };
    options.via = match args.via {
        ViaArg::Naga => Via::Naga,
        ViaArg::Glslang => Via::Glslang,
    };
    options.device = args.device.clone();
    options.validation = args.validation;
    options.maps = args.out.is_some();
    Ok(options)
}

pub fn run(args: Args) -> i32 {
    let options = match options(&args) {
        Ok(o) => o,
        Err(message) => {
            eprintln!("{}", message.trim_end());
            return 1;
        }
    };
    let report = match stress::run(&options) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    let text = if args.json {
        halfway_run::report_files::json(&report)
    } else {
        Ok(output::markdown(&report))
    };
    input::finish_report(args.out.as_deref(), || output::files(&report), text)
}
