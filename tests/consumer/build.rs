//! The whole build-script use of halfway: one call.

use halfway::Target;

fn main() {
    halfway::build::Shaders::new()
        .glob("../../shaders/*.vert")
        .glob("../../shaders/*.frag")
        .targets([Target::SpirV, Target::Wgsl])
        .compile()
        // On failure every diagnostic is already logged for cargo, which fails the build.
        .ok();
}
