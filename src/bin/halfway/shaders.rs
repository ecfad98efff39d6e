//! `halfway shaders [NAME]`: the embedded canonical shaders.

use halfway::shaders;

#[derive(clap::Args)]
pub struct Args {
    /// A shader's file name (e.g. blinn_phong.frag); without it, list them all.
    name: Option<String>,
}

pub fn run(args: Args) -> i32 {
    match args.name {
        None => {
            for shader in shaders::ALL {
                let what = shader
                    .text
                    .lines()
                    .nth(2)
                    .unwrap_or("")
                    .trim_start_matches("//")
                    .trim();
                println!("{:<28} {what}", shader.name);
            }
            0
        }
        Some(name) => match shaders::find(&name) {
            Some(shader) => {
                print!("{}", shader.text);
                0
            }
            None => {
                eprintln!(
                    "error: no canonical shader named `{name}`; `halfway shaders` lists them"
                );
                1
            }
        },
    }
}
