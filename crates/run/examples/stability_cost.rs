//! The cost of the stable variants against the canonical program on lavapipe
//! (`halfway_run::stress::cost`): median of paired per-round GPU-time ratios, with quartiles, and
//! the fragment stage's SPIR-V instruction count after `spirv-opt -O`.
//!
//! ```sh
//! cargo run -p halfway-run --example stability_cost -- [--program blinn_phong|hlsl] [--size 1024] [--rounds 300] [--variants stable,fp16_safe]
//! ```
//!
//! The GPU times are lavapipe's, whatever halfway's build profile.

use halfway_run::program::program_by_name;
use halfway_run::stress::cost::{self, Options};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut options = Options::new();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or(format!("{arg} needs a value"));
        match arg.as_str() {
            "--program" => {
                let name = value()?;
                options.program =
                    program_by_name(&name).ok_or(format!("unknown program `{name}`"))?;
                if options.program == halfway_run::scene::Program::Hlsl {
                    options.variants.retain(|v| v.name() == "stable");
                }
            }
            "--size" => options.size = value()?.parse()?,
            "--rounds" => options.rounds = value()?.parse()?,
            "--variants" => options.variants = halfway::variant::parse_list(&value()?)?,
            other => return Err(format!("unknown argument `{other}`").into()),
        }
    }
    let report = cost::run(&options)?;
    print!("{}", cost::markdown(&report));
    Ok(())
}
