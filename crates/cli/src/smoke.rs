//! `halfway smoke a.vert a.frag [--feed f.toml] [--strict] [--scene FILE] [--golden g.png]
//! [--lsb N] [--gl [LSB]]`: a user's pair drawn on lavapipe with the validation layer on, held
//! to `halfway_run::smoke`'s checks. The feed's notes go to stderr. Exit 1 with the reason on
//! the first failure.

use std::path::{Path, PathBuf};

use halfway_run::scene::Scene;
use halfway_run::smoke::{Program, Rendered};
use halfway_run::Error;

use crate::input;

#[derive(clap::Args)]
pub struct Args {
    /// The vertex stage.
    vert: PathBuf,
    /// The fragment stage.
    frag: PathBuf,
    /// The feed file (TOML, as `crosscheck --feed` reads it): uniform values and roles,
    /// attribute streams; every name must be one of the program's.
    #[arg(long, visible_alias = "uniforms")]
    feed: Option<PathBuf>,
    /// A uniform the feed gives no value is an error, not GL's initial 0 with a note.
    #[arg(long)]
    strict: bool,
    /// Scene file (TOML); absent fields keep the canonical defaults.
    #[arg(long)]
    scene: Option<PathBuf>,
    /// Golden PNG to compare the image with, every channel (HALFWAY_BLESS=1 writes it and fails:
    /// blessing is a run of its own).
    #[arg(long)]
    golden: Option<PathBuf>,
    /// Codes per channel the image may differ from the golden by.
    #[arg(long, default_value_t = 1)]
    lsb: u32,
    /// Also draw the original legacy sources in Mesa's GL and hold lavapipe's drawings of the
    /// translation to them within LSB codes (default 1). Not on by default: GL honours
    /// `mediump`, which halfway computes in f32, so a `mediump` pair may differ by more.
    #[arg(long, value_name = "LSB", num_args = 0..=1, default_missing_value = "1")]
    gl: Option<u32>,
}

pub fn run(args: Args) -> i32 {
    let scene = match &args.scene {
        Some(path) => match input::scene_file(path) {
            Ok(scene) => scene,
            Err(message) => {
                eprintln!("{}", message.trim_end());
                return 1;
            }
        },
        None => Scene::default(),
    };
    let rendered = match render(
        &args.vert,
        &args.frag,
        args.feed.as_deref(),
        args.strict,
        scene,
    ) {
        Ok(r) => r,
        Err(code) => return code,
    };
    let mut checks: Vec<(&str, Result<(), String>)> = vec![
        (
            "no validation messages",
            rendered.check_no_validation_messages(),
        ),
        ("finite output", rendered.check_finite()),
        (
            "naga/glslang and ash/wgpu agree within 1 LSB",
            rendered.check_paths_agree(),
        ),
    ];
    if let Some(golden) = &args.golden {
        checks.push((
            "matches the golden PNG",
            rendered.check_matches_png(golden, args.lsb),
        ));
    }
    if let Some(lsb) = args.gl {
        checks.push((
            "GL draws the original sources alike",
            rendered.check_matches_gl(lsb),
        ));
    }
    let mut report = String::new();
    for (what, result) in &checks {
        match result {
            Ok(()) => report.push_str(&format!("ok: {what}\n")),
            Err(why) => {
                eprint!("{report}");
                eprintln!("error: {}: {what}: {why}", rendered.name());
                return 1;
            }
        }
    }
    input::print(&report).err().unwrap_or(0)
}

/// Draws a user's pair fed by an optional feed file; prints the feed's notes; on failure
/// prints the reason (diagnostics with their excerpts) and gives the exit status.
pub fn render(
    vert: &Path,
    frag: &Path,
    feed: Option<&Path>,
    strict: bool,
    scene: Scene,
) -> Result<Rendered, i32> {
    let program = Program::from_files(vert, frag).and_then(|p| match feed {
        Some(path) => p.feed(path),
        None => Ok(p),
    });
    match program.and_then(|p| p.scene(scene).strict(strict).render()) {
        Ok(r) => {
            input::print_diagnostics(r.notes());
            Ok(r)
        }
        Err(Error::Shader(diagnostics)) => {
            input::print_diagnostics(&diagnostics.0);
            Err(1)
        }
        Err(e) => {
            eprintln!("error: {e}");
            Err(1)
        }
    }
}
