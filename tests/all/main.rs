//! One integration-test binary for the whole suite: one link, shared build artefacts.
//! Each module tests one room of the crate; rooms behind a feature are tested with it.

#[cfg(feature = "render")]
mod bench;
#[cfg(feature = "cli")]
mod cli;
mod exponent;
#[cfg(feature = "glslang")]
mod glslang;
mod legacy;
#[cfg(feature = "render")]
mod reference;
#[cfg(feature = "render")]
mod render;
#[cfg(feature = "render")]
mod stress;
mod tools;
mod translate;
