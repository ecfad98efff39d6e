//! halfway-run: the proof half of halfway. The translated shaders drawn on a real driver
//! (Vulkan through ash, wgpu on its Vulkan back end, Mesa's GL ES as the oracle), headless
//! and offscreen, on lavapipe by default, and every picture compared with an f64 reference
//! of the same shading model. It is what a user's tests depend on; the translator itself
//! (naga only) is the `halfway` crate, and the CLI is `halfway-cli`.
//!
//! Data flows one way, on from the core's `parse` and `write`:
//! [`program`] (sources through `halfway::parse`) → [`uniforms`]/[`values`]/[`feed`]
//! (what each input gets) → runners ([`vulkan`], [`wgpu`], [`gl`]) → [`image`] →
//! [`reference`](mod@reference) and [`compare`] (the f64 truth and the error metrics). Above the runners sit
//! the instruments ([`bench`](mod@bench), [`stress`], [`tune`] on top of both) and the harnesses ([`smoke`], [`crosscheck`]).
//!
//! - [`program`]: a canonical program (or any vertex/fragment pair) through the translator to
//!   SPIR-V, with the interface maps that say how to feed it.
//! - [`uniforms`]: scene + interface map → uniform-buffer bytes and vertex streams.
//! - [`capture`]: the small GLSL 450 helpers (capture fragment shader, probe vertex shader),
//!   written from the interface map and compiled by halfway's own translator.
//! - [`vulkan`]: the ash runner: render, capture of the varyings, probe mode.
//! - [`wgpu`]: the wgpu runner for the translator's WGSL.
//! - [`gl`]: the GL runner (Mesa's GL ES through EGL, headless) for shaders as source text.
//! - [`values`]: the `--uniforms` file: uniform values by source name, checked against the
//!   program's interface map.
//! - [`feed`]: what attribute and uniform names mean, for runners fed by name.
//! - [`accuracy`]: GPU output against the f64 reference, on identical inputs.
//! - [`report`]: one render as `halfway render` asks for it.
//! - [`specialized`]: a program specialised to its scene ([`halfway::specialize`](mod@halfway::specialize)).
//! - [`texture`]: the generated textures every runner binds to a sampler of the same name.
//! - [`stats`] and [`report_files`]: what the instruments share (medians and quantiles; a
//!   report's JSON and its folder written all or nothing), so that none imports another.

// A `Diagnostic` (message, file, span, notes) is large, and it is the error type of nearly
// every function here. Errors are the cold path; boxing them all would only add noise.
#![allow(clippy::result_large_err)]
#![warn(missing_docs)]
#![warn(
    unsafe_op_in_unsafe_fn,
    clippy::undocumented_unsafe_blocks,
    clippy::missing_safety_doc
)]

pub mod accuracy;
pub mod bench;
pub mod capture;
pub mod compare;
pub mod crosscheck;
pub mod exponent_plot;
pub mod feed;
pub mod gl;
pub mod image;
mod locate;
mod plot_png;
pub mod program;
pub mod reference;
pub mod report;
pub mod report_files;
pub mod scene;
pub mod smoke;
pub mod specialized;
pub mod stats;
pub mod stress;
pub mod texture;
pub mod tune;
pub mod uniforms;
pub mod values;
pub mod variant_program;
pub mod vulkan;
pub mod wgpu;

pub use program::{CompiledProgram, CompiledStage};
pub use uniforms::ClipDepth;

/// What the driver spent on one render.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct RenderStats {
    /// From timestamp queries around the render pass: the GPU's own clock. `None` where the
    /// queue has no timestamps.
    pub gpu_ms: Option<f64>,
    /// Host wall time from submit to fence: what the GPU work cost the caller.
    pub submit_ms: f64,
    /// Host wall time of the whole call: resources, pipeline compile, draw, readback.
    pub wall_ms: f64,
}

/// Why a run failed. Every message says what to do about it.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// No Vulkan loader or no driver.
    #[error("{0}")]
    NoVulkan(String),
    /// The device asked for is not there.
    #[error("{0}")]
    NoDevice(String),
    #[error("the Vulkan validation layer VK_LAYER_KHRONOS_validation is missing: install vulkan-validationlayers (apt-get install vulkan-validationlayers)")]
    /// The validation layer was asked for and is not installed (`scripts/setup.sh` installs it).
    NoValidationLayer,
    /// A Vulkan call failed.
    #[error("Vulkan: {call} failed: {result}")]
    Vulkan {
        /// The function, as Vulkan names it.
        call: &'static str,
        /// What it returned.
        result: ash::vk::Result,
    },
    /// No EGL / GL ES library or no surfaceless platform: the message names the packages.
    #[error("{0}")]
    NoGl(String),
    /// A GL or EGL call failed.
    #[error("GL: {0}")]
    Gl(String),
    /// wgpu failed.
    #[error("wgpu: {0}")]
    Wgpu(String),
    /// The translator rejected a shader.
    #[error("{0}")]
    Shader(#[from] halfway::Diagnostics),
    /// The interface map and the scene do not fit together.
    #[error("interface: {0}")]
    Interface(String),
    /// The request cannot be run as asked (a variant, a size, a backend that does not fit);
    /// the message says what is allowed.
    #[error("{0}")]
    Request(String),
}

impl From<halfway::variant::Error> for Error {
    fn from(e: halfway::variant::Error) -> Self {
        Error::Request(e.0)
    }
}

impl From<halfway::Diagnostic> for Error {
    fn from(d: halfway::Diagnostic) -> Self {
        Error::Shader(d.into())
    }
}

/// Turns an ash result into [`Error::Vulkan`] naming the call.
pub(crate) fn vk_check<T>(
    call: &'static str,
    result: ash::prelude::VkResult<T>,
) -> Result<T, Error> {
    result.map_err(|result| Error::Vulkan { call, result })
}

/// The loader warns on stderr when `XDG_RUNTIME_DIR` is unset (NOTES): point it at the temp
/// folder first, so that tools and tests print only what matters.
pub(crate) fn quiet_loader() {
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        std::env::set_var("XDG_RUNTIME_DIR", std::env::temp_dir());
    }
}
