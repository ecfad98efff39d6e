//! `halfway translate INPUT [-o OUTPUT] [--to LANG] ...`

use halfway::{Diagnostic, Target};
use halfway::{EsslPrecision, GlslVersion, MslVersion, ShaderModel, SpirvVersion};

use crate::input::{self, FrontArgs};

#[derive(clap::Args)]
pub struct Args {
    /// Input shader (`-` for stdin). The language comes from the extension: .vert .frag .comp
    /// .glsl (dialect from #version), .hlsl, .wgsl, .spv.
    input: String,
    /// Output file (`-` for stdout). Its extension names the target unless --to does.
    #[arg(short, long)]
    output: Option<String>,
    /// Target language.
    #[arg(long, value_enum)]
    to: Option<TargetArg>,
    #[command(flatten)]
    front: FrontArgs,
    /// GLSL output version: 300es (default), 310es, 330, 450, or 100es (GLSL ES 1.00,
    /// WebGL1: the same as --to essl100).
    #[arg(long, value_parser = parse_glsl_version, default_value = "300es")]
    glsl_version: GlslOutput,
    /// GLSL ES 1.00's float precision: highp (default, what the other targets compute) or
    /// as-written (the source's own `precision` statement, e.g. `mediump`, back).
    #[arg(long, value_enum, default_value_t = EsslPrecisionArg::Highp)]
    essl_precision: EsslPrecisionArg,
    /// MSL version, MAJOR.MINOR (default 2.1).
    #[arg(long, value_parser = parse_msl_version, default_value = "2.1")]
    msl_version: MslVersion,
    /// SPIR-V version, 1.0 to 1.6 (default: the lowest that holds the module, 1.0 unless it
    /// uses what a later version added).
    #[arg(long, value_parser = parse_spirv_version)]
    spirv_version: Option<SpirvVersion>,
    /// HLSL shader model, e.g. 5.1 (default) or 6.0.
    #[arg(long, value_parser = parse_shader_model, default_value = "5.1")]
    shader_model: ShaderModel,
    /// Also check GLSL input with glslang, the reference front end, in its own dialect.
    #[arg(long)]
    reference: bool,
    /// Print the interface map (locations, bindings, uniform layout) as JSON on stdout.
    #[arg(long)]
    reflect: bool,
    /// Print the Vulkan GLSL 450 that halfway lowered a legacy shader to, on stdout.
    #[arg(long)]
    lowered: bool,
    /// A variant of the canonical shaders (`halfway variants` lists them): its `HALFWAY_*`
    /// defines are added to -D, and a canonical shader takes the forms they choose into its
    /// text.
    #[arg(long)]
    variant: Option<String>,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum TargetArg {
    Spv,
    Wgsl,
    Msl,
    Glsl,
    Hlsl,
    /// GLSL ES 1.00 (WebGL1).
    Essl100,
}

/// `--essl-precision`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum EsslPrecisionArg {
    Highp,
    AsWritten,
}

impl EsslPrecisionArg {
    fn precision(self) -> EsslPrecision {
        match self {
            EsslPrecisionArg::Highp => EsslPrecision::Highp,
            EsslPrecisionArg::AsWritten => EsslPrecision::AsWritten,
        }
    }
}

/// `--glsl-version`: one of naga's GLSL dialects, or ES 1.00, which is halfway's own writer.
#[derive(Clone, Copy, Debug)]
pub enum GlslOutput {
    Naga(GlslVersion),
    Es100,
}

impl Args {
    fn target(&self) -> Result<Option<Target>, String> {
        let with_versions = |t: Target| match t {
            Target::Msl(_) => Target::Msl(self.msl_version),
            Target::Glsl(_) => match self.glsl_version {
                GlslOutput::Naga(version) => Target::Glsl(version),
                GlslOutput::Es100 => Target::Essl100(self.essl_precision.precision()),
            },
            Target::Essl100(_) => Target::Essl100(self.essl_precision.precision()),
            Target::Hlsl(_) => Target::Hlsl(self.shader_model),
            other => other,
        };
        if let Some(to) = self.to {
            return Ok(Some(with_versions(to.target())));
        }
        match self.output.as_deref() {
            None => Ok(None),
            Some("-") => Err("writing to stdout needs --to".into()),
            Some(path) => match Target::from_file_name(path) {
                Some(t) => Ok(Some(with_versions(t))),
                None => Err(format!(
                    "cannot tell the target language from `{path}`: use --to"
                )),
            },
        }
    }
}

impl TargetArg {
    pub fn target(self) -> Target {
        match self {
            TargetArg::Spv => Target::SpirV,
            TargetArg::Wgsl => Target::Wgsl,
            TargetArg::Msl => Target::Msl(MslVersion::DEFAULT),
            TargetArg::Glsl => Target::Glsl(GlslVersion::DEFAULT),
            TargetArg::Hlsl => Target::Hlsl(ShaderModel::DEFAULT),
            TargetArg::Essl100 => Target::Essl100(EsslPrecision::DEFAULT),
        }
    }
}

pub fn run(mut args: Args) -> i32 {
    if let Some(name) = &args.variant {
        match input::variant_defines(name) {
            Ok(defines) => args.front.define.extend(defines),
            Err(code) => return code,
        }
    }
    let target = match args.target() {
        Ok(Some(target)) => Some(target),
        Ok(None) if args.reflect || args.lowered => None,
        Ok(None) => {
            eprintln!("error: choose a target with --to or an output file with -o (or ask for --reflect or --lowered)");
            return 2;
        }
        Err(message) => {
            eprintln!("error: {message}");
            return 2;
        }
    };
    let source = match input::read_source(&args.input) {
        Ok(source) => source,
        Err(code) => return code,
    };
    // A canonical shader takes the forms its `HALFWAY_*` defines choose into its text.
    let source = match halfway::shaders::with_defines(&source, &args.front.define) {
        Ok((written, defines)) => {
            args.front.define = defines;
            written
        }
        Err(diagnostic) => {
            input::report(&source, &diagnostic.into());
            return 1;
        }
    };
    let parsed = match halfway::parse(&source, &args.front.options(args.reference)) {
        Ok(parsed) => parsed,
        Err(diagnostics) => {
            input::report(&source, &diagnostics);
            return 1;
        }
    };
    if let Some(target) = target {
        let options = halfway::WriteOptions {
            spirv_version: args.spirv_version,
        };
        let output = match halfway::write_with(&parsed, target, &options) {
            Ok(output) => output,
            Err(diagnostics) => {
                input::report(&source, &diagnostics);
                return 1;
            }
        };
        let path = args.output.as_deref().unwrap_or("-");
        if let Err(code) = input::write_output(path, &output.to_bytes()) {
            return code;
        }
    }
    if args.lowered {
        match &parsed.lowered() {
            Some(glsl) => {
                if let Err(code) = input::print(glsl) {
                    return code;
                }
            }
            None => {
                input::report(
                    &source,
                    &Diagnostic::error(
                        &source.name,
                        "--lowered: only legacy GLSL is lowered; this input is read as it is",
                    )
                    .into(),
                );
                return 1;
            }
        }
    }
    if args.reflect {
        match serde_json::to_string_pretty(parsed.interface()) {
            Ok(json) => {
                if let Err(code) = input::print(&format!("{json}\n")) {
                    return code;
                }
            }
            Err(e) => {
                input::report(
                    &source,
                    &Diagnostic::error(
                        &source.name,
                        format!("cannot write the interface map: {e}"),
                    )
                    .into(),
                );
                return 1;
            }
        }
    }
    0
}

fn parse_glsl_version(text: &str) -> Result<GlslOutput, String> {
    if matches!(text, "100es" | "100-es" | "es100" | "100 es" | "100") {
        return Ok(GlslOutput::Es100);
    }
    GlslVersion::parse(text)
        .map(GlslOutput::Naga)
        .ok_or_else(|| "expected 300es, 310es, 330, 450 or 100es".into())
}

fn parse_spirv_version(text: &str) -> Result<SpirvVersion, String> {
    SpirvVersion::parse(text)
        .ok_or_else(|| "expected a SPIR-V version from 1.0 to 1.6, e.g. 1.3".into())
}

fn parse_msl_version(text: &str) -> Result<MslVersion, String> {
    let (major, minor) = text
        .split_once('.')
        .ok_or("expected MAJOR.MINOR, e.g. 2.1")?;
    let major: u8 = major
        .parse()
        .map_err(|_| "expected MAJOR.MINOR, e.g. 2.1")?;
    let minor: u8 = minor
        .parse()
        .map_err(|_| "expected MAJOR.MINOR, e.g. 2.1")?;
    if !(1..=3).contains(&major) || minor > 9 {
        return Err("MSL versions run from 1.0 to 3.x".into());
    }
    Ok(MslVersion(major, minor))
}

fn parse_shader_model(text: &str) -> Result<ShaderModel, String> {
    ShaderModel::parse(text)
        .ok_or_else(|| "expected a shader model from 5.0 to 6.9, e.g. 5.1".into())
}
