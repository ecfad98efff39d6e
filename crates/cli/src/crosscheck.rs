//! `halfway crosscheck [VERT] FRAG [--feed F] [--strict] [--scene S] [--heatmap H]`: parses
//! arguments, calls `halfway_run::crosscheck`, prints and writes what it returns (the feed's
//! notes on stderr). Exit 1 on bad input or when the images differ past the tolerance.

use std::path::PathBuf;

use halfway::{Diagnostics, Source};
use halfway_run::crosscheck::{self, Request};
use halfway_run::scene::Scene;
use halfway_run::Error;

use crate::input;

#[derive(clap::Args)]
pub struct Args {
    /// A vertex and a fragment shader, or a fragment shader alone (drawn on a full-screen
    /// quad whose varyings carry its texture coordinate).
    #[arg(required = true, num_args = 1..=2, value_names = ["VERT", "FRAG"])]
    inputs: Vec<String>,
    /// The feed file (TOML): uniform values and roles, attribute streams; what it does not
    /// give comes from the scene and the names' spellings.
    #[arg(long, visible_alias = "uniforms")]
    feed: Option<PathBuf>,
    /// A uniform the feed gives no value is an error, not GL's initial 0 with a note.
    #[arg(long)]
    strict: bool,
    /// Scene file (TOML): image size, background, mesh, camera, light, material.
    #[arg(long)]
    scene: Option<PathBuf>,
    /// Write the difference heatmap (lavapipe vs GL, 4 LSB full scale).
    #[arg(long)]
    heatmap: Option<PathBuf>,
    /// Write GL's image of the original.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Draw a 4×4 grid of points instead of triangles (the vertex shader writes
    /// gl_PointSize; the full-screen quad's writes 16).
    #[arg(long)]
    points: bool,
    /// The largest difference in 8-bit codes that passes.
    #[arg(long, default_value_t = 1)]
    tolerance: u32,
    /// Print the report as JSON on stdout.
    #[arg(long)]
    json: bool,
    /// Vulkan device: an index or a name substring (default: lavapipe).
    #[arg(long)]
    device: Option<String>,
    /// Turn on the Vulkan validation layer (needs vulkan-validationlayers).
    #[arg(long)]
    validation: bool,
}

fn read_text(path: &PathBuf, what: &str) -> Result<(String, String), i32> {
    let name = path.display().to_string();
    match std::fs::read_to_string(path) {
        Ok(text) => Ok((name, text)),
        Err(e) => {
            eprintln!("{name}: error: cannot read the {what}: {e}");
            Err(1)
        }
    }
}

/// Prints each diagnostic against the text of the file it names.
fn report(diagnostics: &Diagnostics, files: &[(String, String)]) {
    for d in &diagnostics.0 {
        let text = files
            .iter()
            .find(|(name, _)| *name == d.file)
            .map_or("", |(_, t)| t.as_str());
        eprint!("{}", Diagnostics(vec![d.clone()]).render(text, false));
    }
}

pub fn run(args: Args) -> i32 {
    let mut sources: Vec<Source> = Vec::new();
    for path in &args.inputs {
        match input::read_source(path) {
            Ok(s) => sources.push(s),
            Err(code) => return code,
        }
    }
    let mut files: Vec<(String, String)> = sources
        .iter()
        .map(|s| (s.name.clone(), s.display_text()))
        .collect();
    let scene = match &args.scene {
        Some(path) => match read_text(path, "scene") {
            Ok((name, text)) => match Scene::from_toml(&name, &text) {
                Ok(s) => s,
                Err(d) => {
                    eprint!("{}", d.render(&text, false));
                    return 1;
                }
            },
            Err(code) => return code,
        },
        None => Scene::default(),
    };
    let mut feed = halfway_run::feed::FeedFile {
        strict: args.strict,
        ..Default::default()
    };
    if let Some(path) = &args.feed {
        match input::feed_file(path, args.strict) {
            Ok(f) => feed = f,
            Err(message) => {
                eprint!("{message}");
                return 1;
            }
        }
        if let Ok((name, text)) = read_text(path, "feed file") {
            files.push((name, text));
        }
    }
    let Some(fragment) = sources.pop() else {
        eprintln!("error: crosscheck needs a fragment shader");
        return 2;
    };
    let request = Request {
        vertex: sources.pop(),
        fragment,
        scene,
        feed,
        points: args.points,
        tolerance_lsb: args.tolerance,
        device: args.device.clone(),
        validation: args.validation,
    };
    let outcome = match crosscheck::crosscheck(&request) {
        Ok(r) => r,
        Err(Error::Shader(d)) => {
            report(&d, &files);
            return 1;
        }
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    report(&Diagnostics(outcome.notes.clone()), &files);
    for (path, image) in [
        (&args.output, &outcome.gl_image),
        (&args.heatmap, &outcome.heatmap),
    ] {
        if let Some(path) = path {
            if let Err(e) = image.save_png(path) {
                eprintln!("error: {e}");
                return 1;
            }
        }
    }
    let text = if args.json {
        match serde_json::to_string_pretty(&outcome) {
            Ok(t) => t + "\n",
            Err(e) => {
                eprintln!("error: cannot write JSON: {e}");
                return 1;
            }
        }
    } else {
        outcome.summary()
    };
    if let Err(code) = input::print(&text) {
        return code;
    }
    i32::from(!outcome.passed)
}
