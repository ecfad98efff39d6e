//! The core's integration tests: one binary (one link) for the naga-only crate. Each module
//! tests one room; `cargo test -p halfway` runs them without building a runner. The tests
//! that draw are `halfway-run`'s, the ones that run the binary `halfway-cli`'s.

mod build;
mod essl100;
mod gamma_fit;
#[cfg(feature = "glslang")]
mod hlsl_corpus;
mod legacy;
#[path = "../support/tools.rs"]
#[allow(dead_code)] // each crate's suite uses its own part of the shared checkers
mod tools;
mod translate;
mod value;
mod variants;
mod vendored_naga;
