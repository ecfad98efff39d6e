//! `halfway tune --budget LSB [--scene S] [--size N] [--frames N] [--seed N] -o DIR`: parses
//! arguments, runs `halfway_run::tune`, prints its report and writes the winner.

use std::path::PathBuf;

use halfway::Via;
use halfway_run::tune::{self, output, Options};

use crate::input::{self, ViaArg};

#[derive(clap::Args)]
pub struct Args {
    /// The error budget: 8-bit codes from the canonical image (0 = bit-identical).
    #[arg(long)]
    budget: u32,
    /// Scene file (TOML); its size is replaced by --size.
    #[arg(long)]
    scene: Option<PathBuf>,
    /// Pixels per side of the square image drawn and timed.
    #[arg(long, default_value_t = 512)]
    size: u32,
    /// Timed frames per candidate.
    #[arg(long, default_value_t = 30)]
    frames: u32,
    /// Seed of the stress domain's random records.
    #[arg(long)]
    seed: Option<u64>,
    /// At most this many combinations of the surviving choices.
    #[arg(long, default_value_t = 64)]
    max_combinations: usize,
    /// Folder for tune.md, tune.json and the winner in every target (created if missing).
    #[arg(short, long)]
    out: PathBuf,
    /// Which front end reads the GLSL shaders.
    #[arg(long, value_enum, default_value_t = ViaArg::Naga)]
    via: ViaArg,
    /// Vulkan device: an index or a name substring (default: lavapipe).
    #[arg(long)]
    device: Option<String>,
    /// A program compiled elsewhere, timed beside the survivors as an anchor (repeatable):
    /// `NAME=VERT.spv,FRAG.spv` (`scripts/peer-build.sh` makes glslang + spirv-opt's).
    #[arg(long = "spv", value_name = "NAME=VERT.spv,FRAG.spv")]
    spv: Vec<String>,
}

fn options(args: &Args) -> Result<Options, String> {
    let mut options = Options::new(args.budget);
    if let Some(path) = &args.scene {
        options.scene = input::scene_file(path)?;
    }
    if args.frames == 0 {
        return Err("error: --frames must be at least 1".into());
    }
    options.size = args.size;
    options.frames = args.frames;
    if let Some(seed) = args.seed {
        options.seed = seed;
    }
    options.max_combinations = args.max_combinations;
    options.via = match args.via {
        ViaArg::Naga => Via::Naga,
        ViaArg::Glslang => Via::Glslang,
    };
    options.device = args.device.clone();
    options.external = input::external_programs(&args.spv)?;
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
    let report = match tune::run(&options, &mut |step| eprintln!("tune: {step}")) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    let files = || output::files(&report, &options.scene, options.via).map_err(|e| e.to_string());
    input::finish_report(Some(&args.out), files, Ok(output::markdown(&report)))
}
