//! `halfway emit -o DIR [--to LANG]...`: every canonical shader in every (or the chosen)
//! target, validated on the way.

use std::path::PathBuf;

use halfway::emit;
use halfway::Target;

use crate::input::{self, ViaArg};
use crate::translate::TargetArg;

#[derive(clap::Args)]
pub struct Args {
    /// Folder to write into (created if missing).
    #[arg(short, long)]
    output: PathBuf,
    /// Target languages (repeatable); all five by default.
    #[arg(long, value_enum)]
    to: Vec<TargetArg>,
    /// Which front end reads the GLSL shaders.
    #[arg(long, value_enum, default_value_t = ViaArg::Naga)]
    via: ViaArg,
    /// A variant of the canonical shaders (`halfway variants` lists them).
    #[arg(long)]
    variant: Option<String>,
}

pub fn run(args: Args) -> i32 {
    let targets: Vec<Target> = if args.to.is_empty() {
        Target::ALL.to_vec()
    } else {
        args.to.iter().map(|t| t.target()).collect()
    };
    let define = match args.variant.as_deref().map(input::variant_defines) {
        None => Vec::new(),
        Some(Ok(defines)) => defines,
        Some(Err(code)) => return code,
    };
    let front = input::FrontArgs {
        stage: None,
        entry: None,
        define,
        via: args.via,
        lang: None,
    };
    // The canonical shaders are halfway's own, which glslang is known to read: the HLSL file
    // compiles in this process, not in a crash-isolating worker (a process start and a fresh
    // glslang per entry point, most of emit's time).
    let options = front
        .options(false)
        .glslang_isolation(halfway::glslang::Isolation::InProcess);
    let (stages, files) = match emit::emit(&options, &targets) {
        Ok(emitted) => emitted,
        Err((file, diagnostics)) => return report(&file, &diagnostics),
    };
    for file in &files {
        let path = args.output.join(&file.file_name);
        if let Err(code) = input::write_output(&path.to_string_lossy(), &file.output.to_bytes()) {
            return code;
        }
    }
    for (name, interface) in emit::interfaces(&stages) {
        let json = serde_json::to_string_pretty(interface).unwrap_or_default();
        if let Err(code) =
            input::write_output(&args.output.join(name).to_string_lossy(), json.as_bytes())
        {
            return code;
        }
    }
    let summary = format!(
        "wrote {} shaders ({} stages x {} targets), validated by naga, to {}\n",
        files.len(),
        stages.len(),
        targets.len(),
        args.output.display()
    );
    input::print(&summary).err().unwrap_or(0)
}

fn report(file: &str, diagnostics: &halfway::Diagnostics) -> i32 {
    let source = halfway::shaders::find(file)
        .map(|c| c.source())
        .unwrap_or_else(|| halfway::Source::new(file, ""));
    input::report(&source, diagnostics);
    1
}
