//! The `halfway` command line: parses arguments and calls the library. Every subcommand
//! lives in its own module; none does translation work itself.
//!
//! Exit status: 0 success, 1 invalid input (diagnostics on stderr), 2 usage error.

mod bench;
mod crosscheck;
mod emit;
mod input;
mod render;
mod shaders;
mod smoke;
mod specialize;
mod stress;
mod translate;
mod tune;
mod validate;
mod variants;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "halfway",
    version,
    about = "Blinn–Phong shaders and a shader translator: legacy GLSL, GLSL, HLSL, WGSL and SPIR-V in; SPIR-V, WGSL, MSL, GLSL and HLSL out, validated"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Largest input file (or standard input) read, in bytes, with an optional K, M or G
    /// suffix (powers of 1024): reading stops there with an error, so that an endless input
    /// (a pipe, a device) cannot fill the memory.
    #[arg(long, global = true, value_name = "SIZE", default_value_t = input::DEFAULT_MAX_INPUT_SIZE, value_parser = input::parse_size)]
    max_input_size: u64,
}

/// `defer`: clap builds the arguments of the one subcommand that runs, not of all twelve
/// (building them all took 6.5% of `translate`'s process CPU time, now 1.5%, perf).
#[derive(Subcommand)]
#[command(defer = true)]
enum Command {
    /// Translate one shader to another language.
    Translate(translate::Args),
    /// Check shaders; exit 0 when all are valid.
    Validate(validate::Args),
    /// List the embedded canonical shaders, or print one.
    Shaders(shaders::Args),
    /// Write every canonical shader in every (or the chosen) target language.
    Emit(emit::Args),
    /// Render the canonical scene on Vulkan (lavapipe), wgpu or the CPU reference.
    Render(render::Args),
    /// Draw a legacy shader pair in GL from its source and on lavapipe from halfway's
    /// translation; exit 1 when the images differ past the tolerance.
    Crosscheck(crosscheck::Args),
    /// List the variants (`--variant NAME` in render, bench, translate, emit).
    Variants(variants::Args),
    /// Run time against error for every variant, with the flat-colour floor.
    Bench(bench::Args),
    /// The fastest program within an error budget of the canonical image: searches the variants, checks them on the scene and the stress domain, times the survivors, writes the winner in every target.
    Tune(tune::Args),
    /// Specialise shaders to a scene: fixed uniforms and overrides folded, dead code removed.
    Specialize(specialize::Args),
    /// Draw a vertex/fragment pair on lavapipe with validation on and check it (validation
    /// messages, finite output, the compile and draw paths agree, a golden PNG).
    Smoke(smoke::Args),
    /// Where each variant's arithmetic breaks: NaN, Inf and error on a stress domain.
    Stress(stress::Args),
}

fn main() -> ExitCode {
    if std::env::args().nth(1).as_deref() == Some(halfway::glslang::WORKER_ARG) {
        return ExitCode::from(halfway::glslang::worker_main() as u8);
    }
    let cli = Cli::parse();
    input::set_max_input_size(cli.max_input_size);
    // Last line of defence: the library turns every known failure into a diagnostic, but a
    // bug must still end as an error message and status 1, not a panic trace.
    let outcome = halfway::guard::isolate("halfway", "halfway", || match cli.command {
        Command::Translate(args) => translate::run(args),
        Command::Validate(args) => validate::run(args),
        Command::Shaders(args) => shaders::run(args),
        Command::Emit(args) => emit::run(args),
        Command::Render(args) => render::run(args),
        Command::Crosscheck(args) => crosscheck::run(args),
        Command::Variants(args) => variants::run(args),
        Command::Bench(args) => bench::run(args),
        Command::Tune(args) => tune::run(args),
        Command::Specialize(args) => specialize::run(args),
        Command::Smoke(args) => smoke::run(args),
        Command::Stress(args) => stress::run(args),
    });
    match outcome {
        Ok(code) => ExitCode::from(code as u8),
        Err(diagnostic) => {
            eprintln!("halfway: internal error: {} (this is a bug in halfway; please report it with the input)", diagnostic.message);
            ExitCode::from(1)
        }
    }
}
