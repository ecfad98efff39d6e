//! halfway: canonical Blinn–Phong shaders and a translator built on naga. This is the core
//! a build script depends on: naga and nothing that draws. The runners and the f64 reference
//! that prove the translated shaders right are `halfway-run`; the CLI is `halfway-cli`.
//!
//! Data flows one way (see `ARCHITECTURE.md`):
//! sources ([`source`], [`shaders`]) → front ends ([`front`]: legacy lowering, naga's GLSL,
//! WGSL and SPIR-V readers, glslang) → a validated naga module (`valid`) → back ends
//! ([`back`]); `halfway-run` takes it on to the runners and the comparison with the reference.
//! [`translate`] is the one entry point that walks the front half of that path.
//!
//! [`build`] sits on top, for users' build scripts; `halfway_run::smoke` is its counterpart
//! for users' tests (Vulkan smoke tests on lavapipe).
//!
//! ```no_run
//! // build.rs
//! halfway::build::Shaders::new()
//!     .glob("shaders/*.vert")
//!     .glob("shaders/*.frag")
//!     .targets([halfway::Target::SpirV, halfway::Target::Wgsl])
//!     .compile()
//!     .ok(); // every error is already logged for cargo, which fails the build
//! ```
//!
// A `Diagnostic` (message, file, span, notes) is large, and it is the error type of nearly
// every function here. Errors are the cold path of a translator; boxing them all would only
// add noise.
#![allow(clippy::result_large_err)]
#![warn(missing_docs)]

pub mod back;
pub mod build;
pub mod diagnostic;
pub mod emit;
pub mod exponent;
pub mod front;
pub mod guard;
pub mod interface;
pub mod precision;
pub(crate) mod reflect;
pub mod shaders;
pub mod source;
pub mod specialize;
pub mod spirv_words;
pub mod translate;
pub(crate) mod valid;
pub mod variant;
pub(crate) mod walk;

pub use diagnostic::{Diagnostic, Diagnostics};
pub use interface::InterfaceMap;
pub use source::{InputLanguage, Language, Source, Stage};
pub use specialize::{specialize, specialize_pair, Specialization};
pub use translate::{parse, parse_pair, write, FrontOptions, Output, Parsed, Target, Via};
