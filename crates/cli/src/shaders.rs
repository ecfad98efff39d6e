//! `halfway shaders [NAME]`: the embedded canonical shaders.

use halfway::shaders;

use crate::input;

#[derive(clap::Args)]
pub struct Args {
    /// A shader's file name (e.g. blinn_phong.frag); without it, list them all.
    name: Option<String>,
}

pub fn run(args: Args) -> i32 {
    let text = match args.name {
        None => shaders::ALL
            .iter()
            .map(|shader| {
                // The third header line of each file says what it is.
                let what = shader.text.lines().nth(2).unwrap_or("");
                format!(
                    "{:<28} {}\n",
                    shader.name,
                    what.trim_start_matches("//").trim()
                )
            })
            .collect(),
        Some(name) => match shaders::find(&name) {
            Some(shader) => shader.text.to_owned(),
            None => {
                eprintln!(
                    "error: no canonical shader named `{name}`; `halfway shaders` lists them"
                );
                return 1;
            }
        },
    };
    input::print(&text).err().unwrap_or(0)
}
