//! `halfway render [--scene FILE] [--backend vulkan|wgpu|cpu] [--shader NAME] -o out.png ...`:
//! parses arguments, calls `halfway_run::report`, writes and prints what it returns.

use std::path::{Path, PathBuf};

use halfway::variant::Variant;
use halfway::Via;
use halfway_run::program::program_by_name;
use halfway_run::report::{self, Backend, Request};
use halfway_run::scene::Scene;

use crate::input::{self, ViaArg};

#[derive(clap::Args)]
pub struct Args {
    /// Scene file (TOML); absent fields keep the canonical defaults.
    #[arg(long)]
    scene: Option<PathBuf>,
    /// Where to draw: vulkan (ash, the translator's SPIR-V), wgpu (its WGSL), cpu (the f64
    /// reference's analytic render), gl (Mesa's GL: the original source and every GLSL
    /// output, against lavapipe and the reference).
    #[arg(long, value_enum, default_value_t = BackendArg::Vulkan)]
    backend: BackendArg,
    /// Which front end reads the GLSL shaders (HLSL always goes through glslang).
    #[arg(long, value_enum, default_value_t = ViaArg::Naga)]
    via: ViaArg,
    /// The program: blinn_phong, blinn_phong_gouraud or hlsl (default: the scene's, else
    /// blinn_phong).
    #[arg(long)]
    shader: Option<String>,
    /// Image size, WxH (default: the scene's, 256x256 for the canonical scene).
    #[arg(long, value_parser = parse_size)]
    size: Option<(u32, u32)>,
    /// Output PNG.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Print the error against the f64 reference (identical inputs and analytic).
    #[arg(long)]
    compare: bool,
    /// Print the comparison (or the render's facts) as JSON on stdout.
    #[arg(long)]
    json: bool,
    /// Write the error heatmap (implies --compare).
    #[arg(long)]
    heatmap: Option<PathBuf>,
    /// Vulkan device: an index or a name substring (default: lavapipe, `llvmpipe`).
    #[arg(long)]
    device: Option<String>,
    /// Turn on the Vulkan validation layer (needs vulkan-validationlayers).
    #[arg(long)]
    validation: bool,
    /// A variant of the program (`halfway variants` lists them), e.g. `schlick+gamma_sqrt`.
    #[arg(long, default_value = "canonical")]
    variant: String,
    /// Draw with the pair specialised to the scene (`halfway specialize`), not the generic
    /// one.
    #[arg(long)]
    specialize: bool,
    /// Draw your own pair instead of a canonical program: the vertex stage (uniform values
    /// come from --uniforms and the scene by name; Vulkan with validation on).
    #[arg(long, requires = "frag")]
    vert: Option<PathBuf>,
    /// The fragment stage that goes with --vert.
    #[arg(long, requires = "vert")]
    frag: Option<PathBuf>,
    /// With --vert/--frag: a golden PNG the image must match within 1 LSB on every channel
    /// (HALFWAY_BLESS=1 writes it and fails: blessing is a run of its own).
    #[arg(long, requires = "vert")]
    golden: Option<PathBuf>,
    /// With --vert/--frag: the feed file (TOML, as `crosscheck --feed` reads it): uniform
    /// values and roles, attribute streams.
    #[arg(long, visible_alias = "uniforms", requires = "vert")]
    feed: Option<PathBuf>,
    /// With --vert/--frag: a uniform the feed gives no value is an error, not GL's initial 0.
    #[arg(long, requires = "vert")]
    strict: bool,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
enum BackendArg {
    Vulkan,
    Wgpu,
    Cpu,
    Gl,
}

fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("expected WxH, e.g. 256x256, not `{text}`"))?;
    let n = |s: &str| {
        s.trim()
            .parse::<u32>()
            .map_err(|_| format!("`{s}` is not a whole number"))
    };
    Ok((n(w)?, n(h)?))
}

fn request(args: &Args) -> Result<Request, String> {
    let mut scene = match &args.scene {
        Some(path) => {
            let scene = input::scene_file(path)?;
            if args.specialize {
                // The scene's own mistakes (a `dynamic` name no shader has), located in it.
                let text = std::fs::read_to_string(path).map_err(|e| {
                    format!("{}: error: cannot read the scene: {e}", path.display())
                })?;
                let via = match args.via {
                    ViaArg::Naga => Via::Naga,
                    ViaArg::Glslang => Via::Glslang,
                };
                let name = path.display().to_string();
                halfway_run::specialized::program(&scene, &name, via).map_err(|e| match e {
                    halfway_run::Error::Shader(d) => d.render(&text, false),
                    other => format!("error: {other}"),
                })?;
            }
            scene
        }
        None => Scene::default(),
    };
    if let Some(name) = &args.shader {
        scene.program = program_by_name(name).ok_or_else(|| {
            format!(
                "error: unknown shader `{name}`: expected blinn_phong, blinn_phong_gouraud or hlsl"
            )
        })?;
    }
    if let Some((w, h)) = args.size {
        scene.width = w;
        scene.height = h;
    }
    scene.check("--size").map_err(|d| d.render("", false))?;
    // The GL backend is a comparison by nature: it always measures.
    let compare = args.compare || args.heatmap.is_some() || args.backend == BackendArg::Gl;
    if args.output.is_none() && !compare && !args.json && args.golden.is_none() {
        return Err("error: nothing to do: pass -o FILE.png, --compare or --json".into());
    }
    Ok(Request {
        scene,
        backend: match args.backend {
            BackendArg::Vulkan => Backend::Vulkan,
            BackendArg::Wgpu => Backend::Wgpu,
            BackendArg::Cpu => Backend::Cpu,
            BackendArg::Gl => Backend::Gl,
        },
        via: match args.via {
            ViaArg::Naga => Via::Naga,
            ViaArg::Glslang => Via::Glslang,
        },
        device: args.device.clone(),
        compare,
        validation: args.validation,
        variant: Variant::parse(&args.variant).map_err(|e| format!("error: {e}"))?,
        specialize: args.specialize,
    })
}

pub fn run(args: Args) -> i32 {
    let request = match request(&args) {
        Ok(r) => r,
        Err(message) => {
            eprintln!("{}", message.trim_end());
            return 1;
        }
    };
    if let (Some(vert), Some(frag)) = (&args.vert, &args.frag) {
        return render_pair(&args, request.scene, vert, frag);
    }
    let report = match report::render(&request) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    if let Some(path) = &args.output {
        if let Err(e) = report.image.save_png(path) {
            eprintln!("error: {e}");
            return 1;
        }
    }
    if let (Some(path), Some(map)) = (&args.heatmap, &report.heatmap) {
        if let Err(e) = map.save_png(path) {
            eprintln!("error: {e}");
            return 1;
        }
    }
    let text = if args.json {
        match serde_json::to_string_pretty(&report) {
            Ok(text) => text + "\n",
            Err(e) => {
                eprintln!("error: cannot write JSON: {e}");
                return 1;
            }
        }
    } else if request.compare {
        report.summary()
    } else {
        return 0;
    };
    input::print(&text).err().unwrap_or(0)
}

/// `--vert`/`--frag`: a user's pair through `halfway_run::smoke` (ash on lavapipe, validation on).
fn render_pair(args: &Args, scene: Scene, vert: &Path, frag: &Path) -> i32 {
    if args.compare || args.heatmap.is_some() || args.json || args.shader.is_some() {
        eprintln!("error: --vert/--frag draw a pair that has no f64 model: --compare, --heatmap, --json and --shader do not apply (`halfway smoke` checks a pair)");
        return 1;
    }
    if args.specialize || args.variant != "canonical" || args.backend != BackendArg::Vulkan {
        eprintln!("error: --vert/--frag draw your own pair as written, on Vulkan: --specialize, --variant and --backend apply to the canonical programs only");
        return 2;
    }
    if args.backend != BackendArg::Vulkan {
        eprintln!("error: --vert/--frag draw on Vulkan (ash); `halfway smoke` also checks wgpu");
        return 2;
    }
    let rendered = match crate::smoke::render(vert, frag, args.feed.as_deref(), args.strict, scene)
    {
        Ok(r) => r,
        Err(code) => return code,
    };
    if let Err(why) = rendered.check_no_validation_messages() {
        eprintln!("error: {}: {why}", rendered.name());
        return 1;
    }
    if let Some(path) = &args.output {
        if let Err(e) = rendered.image().save_png(path) {
            eprintln!("error: {e}");
            return 1;
        }
    }
    if let Some(golden) = &args.golden {
        if let Err(why) = rendered.check_matches_png(golden, 1) {
            eprintln!("error: {}: {why}", rendered.name());
            return 1;
        }
    }
    0
}
