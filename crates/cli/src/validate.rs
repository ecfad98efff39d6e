//! `halfway validate INPUT...`: exit 0 when every input is valid.

use crate::input::{self, FrontArgs};

#[derive(clap::Args)]
pub struct Args {
    /// Shaders to check (`-` for stdin).
    #[arg(required = true)]
    inputs: Vec<String>,
    #[command(flatten)]
    front: FrontArgs,
    /// Skip glslang's reference check of GLSL sources (on by default where halfway was built
    /// with glslang): only halfway's own front ends and naga's validator run.
    #[arg(long)]
    fast: bool,
}

pub fn run(args: Args) -> i32 {
    let reference = !args.fast;
    let options = args.front.options(reference);
    let mut failed = false;
    for path in &args.inputs {
        let source = match input::read_source(path) {
            Ok(source) => source,
            Err(_) => {
                failed = true;
                continue;
            }
        };
        if let Err(diagnostics) = halfway::parse(&source, &options) {
            input::report(&source, &diagnostics);
            failed = true;
        }
    }
    i32::from(failed)
}
