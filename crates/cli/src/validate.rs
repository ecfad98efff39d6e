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
    /// Also check that each input translates to this target (default versions), as
    /// `translate --to` would: what the target cannot hold is an error here too.
    #[arg(long, value_enum)]
    to: Option<crate::translate::TargetArg>,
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
        let written = halfway::parse(&source, &options).and_then(|parsed| match args.to {
            Some(to) => halfway::write(&parsed, to.target()).map(|_| ()),
            None => Ok(()),
        });
        if let Err(diagnostics) = written {
            input::report(&source, &diagnostics);
            failed = true;
        }
    }
    i32::from(failed)
}
