//! One integration-test binary for the whole suite: one link, shared build artefacts.
//! Each module tests one room of the crate.

mod cli;
mod tools;
mod translate;
mod legacy;
mod glslang;
mod reference;
mod render;
