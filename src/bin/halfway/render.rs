//! `halfway render`: placeholder until the runners land (the runners' engineer replaces this file).

#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> i32 {
    eprintln!("error: render is not built yet");
    1
}
