//! Links the `halfway` binary as a position-dependent executable on Linux.
//!
//! A translator's whole run is a few milliseconds, and a position-independent executable of
//! this size (naga, the runners, glslang) spends half of that in the dynamic loader: about
//! 33,000 relative relocations applied at every start, and the pages they touch. Without PIE
//! there are about 300, and `halfway translate` costs what naga's own CLI costs
//! (`scripts/bench-cli.sh` measures it). The price is that the executable's own code is not
//! address-randomised; shared libraries still are.

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    let linux = std::env::var("CARGO_CFG_TARGET_OS").is_ok_and(|os| os == "linux");
    if linux {
        println!("cargo::rustc-link-arg-bins=-no-pie");
    }
}
