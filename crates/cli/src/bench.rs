//! `halfway bench [--variants LIST|all] [--sizes 256,512,1024] [--frames N] [--out DIR] ...`:
//! parses arguments, runs `halfway_run::bench`, shows its progress on stderr and prints its table.

use std::io::IsTerminal;
use std::path::PathBuf;

use halfway::Via;
use halfway_run::bench::{self, output, Options};
use indicatif::{ProgressBar, ProgressStyle};

use crate::input::{self, ViaArg};

#[derive(clap::Args)]
pub struct Args {
    /// Comma-separated variants (`halfway variants` lists them), or `all`.
    #[arg(long, default_value = "all")]
    variants: String,
    /// Comma-separated square image sizes (default 256,512,1024; --quick: 64,128).
    #[arg(long)]
    sizes: Option<String>,
    /// Timed frames per variant and size (default 30; --quick: 3).
    #[arg(long)]
    frames: Option<u32>,
    /// Untimed warm-up frames per variant and size (default 3; --quick: 1).
    #[arg(long)]
    warmup: Option<u32>,
    /// Scene file (TOML); its size is replaced by each of --sizes.
    #[arg(long)]
    scene: Option<PathBuf>,
    /// Folder for bench.md, bench.csv, bench.json and bench.png (created if missing).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Small sizes and few frames: a check that everything runs, not a measurement.
    #[arg(long)]
    quick: bool,
    /// Print the report as JSON on stdout (and no progress bar).
    #[arg(long)]
    json: bool,
    /// Which front end reads the GLSL shaders.
    #[arg(long, value_enum, default_value_t = ViaArg::Naga)]
    via: ViaArg,
    /// Vulkan device: an index or a name substring (default: lavapipe).
    #[arg(long)]
    device: Option<String>,
    /// The feed file (TOML): values for the canonical programs' uniforms by name
    /// (`shininess = 32.0`), put into the scene, so that the f64 reference shades them too.
    #[arg(long, visible_alias = "uniforms")]
    feed: Option<PathBuf>,
    /// Turn on the Vulkan validation layer (slows every frame: not for figures).
    #[arg(long)]
    validation: bool,
    /// A program compiled elsewhere, timed and measured beside the variants (repeatable):
    /// `NAME=VERT.spv,FRAG.spv`, with the canonical program's interface.
    #[arg(long = "spv", value_name = "NAME=VERT.spv,FRAG.spv")]
    spv: Vec<String>,
}

fn parse_sizes(text: &str) -> Result<Vec<u32>, String> {
    text.split(',')
        .map(|s| {
            s.trim().parse::<u32>().map_err(|_| {
                format!(
                    "error: --sizes: `{}` is not a whole number (e.g. --sizes 256,512,1024)",
                    s.trim()
                )
            })
        })
        .collect()
}

fn options(args: &Args) -> Result<Options, String> {
    let mut options = if args.quick {
        Options::quick()
    } else {
        Options::full()
    };
    options.variants =
        halfway::variant::parse_list(&args.variants).map_err(|e| format!("error: {e}"))?;
    if let Some(sizes) = &args.sizes {
        options.sizes = parse_sizes(sizes)?;
    }
    if let Some(frames) = args.frames {
        options.frames = frames;
    }
    if let Some(warmup) = args.warmup {
        options.warmup = warmup;
    }
    if let Some(path) = &args.scene {
        options.scene = input::scene_file(path)?;
    }
    options.external = input::external_programs(&args.spv)?;
    options.via = match args.via {
        ViaArg::Naga => Via::Naga,
        ViaArg::Glslang => Via::Glslang,
    };
    if let Some(path) = &args.feed {
        let feed = input::feed_file(path, false)?;
        let text = std::fs::read_to_string(path).unwrap_or_default();
        let program = halfway_run::CompiledProgram::canonical(options.scene.program, options.via)
            .map_err(|e| format!("error: {e}"))?;
        let blocks = halfway_run::uniforms::program_blocks(&program.interfaces())
            .map_err(|e| format!("error: {e}"))?;
        // A name the program lacks is an error at the file's key, not a value silently unused.
        feed.check(&blocks, &program.vertex.interface().attributes)
            .map_err(|d| d.render(&text, false))?;
        let refuse =
            |name: &str, why: String| feed.uniforms.located(name, why).render(&text, false);
        if let Some(name) = feed.roles.keys().next() {
            return Err(refuse(name, format!("`{name}`: the benchmark draws the canonical programs, whose uniforms the scene feeds by name; a role has nothing to bind")));
        }
        // The values go into the scene itself, so that the f64 reference every row is
        // measured against shades them too.
        for (name, value) in &feed.uniforms.values {
            if let halfway_run::uniforms::Value::Floats(numbers) = value {
                halfway_run::uniforms::set_value(&mut options.scene, name, numbers)
                    .map_err(|why| refuse(name, why))?;
            }
        }
    }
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
    let bar = if args.json || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        let bar = ProgressBar::new(0);
        if let Ok(style) = ProgressStyle::with_template("{bar:30} {pos}/{len} {wide_msg} ETA {eta}")
        {
            bar.set_style(style);
        }
        bar
    };
    let result = bench::run(&options, &mut |step| {
        bar.set_length(step.total);
        bar.set_position(step.done);
        bar.set_message(step.label);
    });
    bar.finish_and_clear();
    let report = match result {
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
