//! halfway: canonical Blinn–Phong shaders, a translator built on naga, and the runners and
//! f64 reference that prove the translated shaders right.
//!
//! Data flows one way (see `ARCHITECTURE.md`):
//! sources ([`source`], [`shaders`]) → front ends ([`front`]: legacy lowering, naga's GLSL,
//! WGSL and SPIR-V readers, glslang) → a validated naga module ([`valid`]) → back ends
//! ([`back`]) → runners (`run`) → comparison with the reference (`reference`, `compare`).
//! [`translate`] is the one entry point that walks the front half of that path.

// A `Diagnostic` (message, file, span, notes) is large, and it is the error type of nearly
// every function here. Errors are the cold path of a translator; boxing them all would only
// add noise.
#![allow(clippy::result_large_err)]

pub mod back;
#[cfg(feature = "render")]
pub mod bench;
#[cfg(feature = "render")]
pub mod compare;
pub mod diagnostic;
pub mod emit;
pub mod exponent;
pub mod front;
pub mod guard;
#[cfg(feature = "render")]
pub mod image;
pub mod interface;
#[cfg(feature = "render")]
pub mod reference;
pub mod reflect;
#[cfg(feature = "render")]
pub mod run;
#[cfg(feature = "render")]
pub mod scene;
pub mod shaders;
pub mod source;
#[cfg(feature = "render")]
pub mod stress;
pub mod translate;
pub mod valid;
pub mod variant;

pub use diagnostic::{Diagnostic, Diagnostics};
pub use interface::InterfaceMap;
pub use source::{Language, Source, Stage};
pub use translate::{parse, parse_pair, write, FrontOptions, Output, Parsed, Target, Via};
