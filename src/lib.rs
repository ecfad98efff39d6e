//! halfway: canonical Blinn–Phong shaders, a translator built on naga, and the runners and
//! f64 reference that prove the translated shaders right.
//!
//! Data flows one way (see `ARCHITECTURE.md`):
//! sources ([`source`], [`shaders`]) → front ends ([`front`]: legacy lowering, naga's GLSL,
//! WGSL and SPIR-V readers, glslang) → a validated naga module (`valid`) → back ends
//! ([`back`]) → runners (`run`) → comparison with the reference (`reference`, `compare`).
//! [`translate`] is the one entry point that walks the front half of that path.
//!
//! Two rooms sit on top, for users' crates: [`build`] (a build-script dependency, naga only)
//! and `smoke` (feature `render`: Vulkan smoke tests on lavapipe).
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
#![cfg_attr(
    feature = "render",
    doc = r#"
```no_run
// a test
# fn main() -> Result<(), halfway::run::Error> {
halfway::smoke::Program::from_files("shaders/blinn_phong.vert", "shaders/blinn_phong.frag")?
    .render()?
    .assert_no_validation_messages()
    .assert_finite()
    .assert_paths_agree();
# Ok(())
# }
```
"#
)]
// A `Diagnostic` (message, file, span, notes) is large, and it is the error type of nearly
// every function here. Errors are the cold path of a translator; boxing them all would only
// add noise.
#![allow(clippy::result_large_err)]
#![warn(missing_docs)]

pub mod back;
#[cfg(feature = "render")]
pub mod bench;
pub mod build;
#[cfg(feature = "render")]
pub mod compare;
#[cfg(feature = "render")]
pub mod crosscheck;
pub mod diagnostic;
pub mod emit;
pub mod exponent;
pub mod front;
pub mod guard;
#[cfg(feature = "render")]
pub mod image;
pub mod interface;
#[cfg(feature = "render")]
pub mod precision;
#[cfg(feature = "render")]
pub mod reference;
pub(crate) mod reflect;
#[cfg(feature = "render")]
pub mod run;
#[cfg(feature = "render")]
pub mod scene;
pub mod shaders;
#[cfg(feature = "render")]
pub mod smoke;
pub mod source;
pub mod specialize;
#[cfg(feature = "render")]
pub mod stress;
pub mod translate;
pub(crate) mod valid;
pub mod variant;
pub(crate) mod walk;

pub use diagnostic::{Diagnostic, Diagnostics};
pub use interface::InterfaceMap;
pub use source::{InputLanguage, Language, Source, Stage};
pub use specialize::{specialize, specialize_pair, Specialization};
pub use translate::{parse, parse_pair, write, FrontOptions, Output, Parsed, Target, Via};
