//! halfway-cli's integration tests: one binary for everything that runs the `halfway`
//! binary, end to end (translate to render, smoke, crosscheck, bench, stress, the fuzzer and
//! the robustness inputs). They sit here because only this package's tests see the binary.

mod bench;
mod cli;
mod feed;
mod fuzz;
mod fuzz_spirv;
mod glslang;
mod located_errors;
mod naga_panics;
mod outputs;
mod precision;
mod render;
mod robustness;
mod smoke;
mod smoke_uniforms;
mod specialize;
mod stress;
mod target_gaps;
#[path = "../../../../tests/support/tools.rs"]
#[allow(dead_code)] // each crate's suite uses its own part of the shared checkers
mod tools;
mod tune;
mod uniform_layout;
mod values;
mod variants;

/// The `halfway` binary, run from the workspace root so that the tests' paths
/// (`shaders/…`, `tests/scenes/…`) mean what they mean in the README.
pub fn halfway() -> assert_cmd::Command {
    let mut cmd = assert_cmd::Command::cargo_bin("halfway").expect("the halfway binary is built");
    cmd.current_dir(tools::workspace_root());
    cmd
}
