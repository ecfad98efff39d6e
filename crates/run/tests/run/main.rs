//! halfway-run's integration tests: one binary for the runners, the reference and the GL
//! oracle, driven as a user's tests drive them (no CLI).

mod bounds;
mod essl100;
mod exponent;
mod gl;
mod pairs;
mod reference;
#[path = "../../../../tests/support/tools.rs"]
#[allow(dead_code)] // each crate's suite uses its own part of the shared checkers
mod tools;
mod tune;
