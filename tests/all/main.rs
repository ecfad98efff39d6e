//! One integration-test binary for the whole suite: one link, shared build artefacts.
//! Each module tests one room of the crate; rooms behind a feature are tested with it.

#[cfg(feature = "render")]
mod bench;
mod build;
#[cfg(feature = "cli")]
mod cli;
mod exponent;
#[cfg(all(feature = "cli", feature = "glslang"))]
mod fuzz;
#[cfg(feature = "render")]
mod gl;
#[cfg(feature = "glslang")]
mod glslang;
#[cfg(feature = "glslang")]
mod hlsl_corpus;
mod legacy;
#[cfg(feature = "render")]
mod precision;
#[cfg(feature = "render")]
mod reference;
#[cfg(feature = "render")]
mod render;
#[cfg(all(feature = "cli", feature = "glslang"))]
mod robustness;
#[cfg(feature = "render")]
mod smoke;
#[cfg(feature = "render")]
mod smoke_uniforms;
mod specialize;
#[cfg(feature = "render")]
mod stress;
mod tools;
mod translate;
