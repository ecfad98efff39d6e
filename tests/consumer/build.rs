//! The whole build-script use of halfway: one call.

use halfway::{FrontOptions, MslVersion, Source, Target};

fn main() {
    halfway::build::Shaders::new()
        .glob("../../shaders/*.vert")
        .glob("../../shaders/*.frag")
        .targets([Target::SpirV, Target::Wgsl])
        .compile()
        // On failure every diagnostic is already logged for cargo, which fails the build.
        .ok();
    refusals_of_what_was_left_out();
}

/// Not part of the use above: halfway's CI check of a build with features left out. The MSL
/// writer and the WGSL reader are not in this build script's halfway (`Cargo.toml`); what
/// asking for them says is written for `tests/left_out.rs`, the build's only witness.
fn refusals_of_what_was_left_out() {
    let frag = Source::new(
        "blinn_phong.frag",
        include_bytes!("../../shaders/blinn_phong.frag"),
    );
    let msl = halfway::parse(&frag, &FrontOptions::new())
        .and_then(|parsed| halfway::write(&parsed, Target::Msl(MslVersion::DEFAULT)))
        .map(drop);
    let wgsl = halfway::parse(
        &Source::new("in.wgsl", "@fragment fn main() {}"),
        &FrontOptions::new(),
    )
    .map(drop);
    let said = |result: Result<(), halfway::Diagnostics>| match result {
        Ok(_) => "written".to_owned(),
        Err(diagnostics) => diagnostics.render("", false),
    };
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR for build scripts");
    let text = format!("{}\n---\n{}", said(msl), said(wgsl));
    std::fs::write(format!("{out}/left_out.txt"), text).expect("OUT_DIR is writable");
}
