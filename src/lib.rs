//! halfway: canonical Blinn–Phong shaders and a translator built on naga. This is the core
//! a build script depends on: naga and nothing that draws. The runners and the f64 reference
//! that prove the translated shaders right are `halfway-run`; the CLI is `halfway-cli`.
//!
//! The whole translator is four calls, with the types at this page's root:
//!
//! - [`parse`] / [`parse_pair`]: a [`Source`] (legacy GLSL, GLSL, HLSL, WGSL, SPIR-V) to a
//!   validated module, [`Parsed`], with its [`InterfaceMap`] (locations, bindings, std140
//!   layout); how to read it is [`FrontOptions`];
//! - [`specialize()`] / [`specialize_pair`]: a scene's fixed values ([`Specialization`]) folded
//!   into the module, and what then cannot run removed;
//! - [`write()`]: a module to a [`Target`] ([`GlslVersion`], [`MslVersion`], [`ShaderModel`]),
//!   after a located refusal of what the target cannot hold ([`write_with`]: with
//!   [`WriteOptions`], a [`SpirvVersion`]);
//! - every error is a [`Diagnostic`] located in the user's file.
//!
//! Data flows one way (see `ARCHITECTURE.md`): sources → front ends → a validated naga module
//! → passes on the module → back ends; `halfway-run` takes it on to the runners and the
//! comparison with the reference. The modules below serve the other two crates and users'
//! build scripts: [`build`] (halfway as a build-script dependency), [`shaders`] and
//! [`variant`] (the canonical shaders and their variant defines), [`specialize`](mod@specialize)
//! and [`precision`] (the passes' reports and the precision variants), [`interface`] (the
//! interface map's parts), [`value`] (the one reading of a value a user gives an input), [`legacy`] (the legacy lowering alone), [`glslang`] (the reference
//! front end and its worker process), [`emit`], [`exponent`] and [`guard`].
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
// A build with readers or writers left out (`features.rs`) keeps the helpers only they call;
// a `cfg` on each would cost more than the few unused functions. The full build is linted.
#![cfg_attr(
    not(all(
        feature = "wgsl",
        feature = "msl",
        feature = "glsl",
        feature = "hlsl",
        feature = "glsl-in",
        feature = "wgsl-in",
        feature = "spv-in"
    )),
    allow(dead_code)
)]
#![warn(missing_docs)]

mod back;
pub mod build;
mod diagnostic;
pub mod emit;
pub mod exponent;
mod features;
mod front;
pub mod guard;
pub mod interface;
mod parsed;
pub mod precision;
mod reflect;
pub mod shaders;
mod source;
pub mod specialize;
mod spirv_words;
mod translate;
mod valid;
pub mod value;
pub mod variant;
mod walk;

pub use back::{EsslPrecision, GlslVersion, MslVersion, ShaderModel, SpirvVersion, WriteOptions};
pub use diagnostic::{Diagnostic, Diagnostics, Severity};
pub use front::{glslang, legacy};
#[doc(inline)]
pub use interface::InterfaceMap;
pub use source::{InputLanguage, Language, Source, Stage, VersionDirective};
#[doc(inline)]
pub use specialize::{specialize, specialize_pair, Specialization};
pub use translate::{
    parse, parse_pair, write, write_with, FrontOptions, Output, Parsed, Target, Via,
};
