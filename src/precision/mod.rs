//! The precision axis of the variants, as passes rather than source defines: naga's IR has
//! no `precision` qualifier (its GLSL front end drops `mediump`), so the canonical shaders
//! cannot choose their float width with a macro.
//!
//! - [`f16`](mod@f16): explicit 16-bit arithmetic, a module transform on the validated module (between
//!   `valid` and `back`): the fragment stage's arithmetic in `f16`, its interface in `f32`.
//! - [`relaxed`]: `mediump`, a SPIR-V post-pass after `back::spv`: the fragment stage's float
//!   results decorated `RelaxedPrecision`, as glslang writes `mediump` code.
//!
//! - `spirv.rs`: whether SPIR-V words declare a capability ([`declares`]: the Vulkan runner
//!   asks whether a shader declares `Float16`).
//!
//! `halfway_run::variant_program` applies them to a variant's program.
pub mod f16;
pub mod relaxed;
mod spirv;

pub use spirv::{declares, FLOAT16};
