//! The GL runner: Mesa's own OpenGL ES (and desktop GL for GLSL 1.10/1.20) on llvmpipe,
//! headless through EGL's surfaceless platform. It draws shaders from their *source text*,
//! GL's compiler reading them, so that a legacy shader drawn here and halfway's translation
//! of it drawn on lavapipe (the same rasteriser and LLVM code generator) differ only by what
//! the translation changed: a second oracle for shaders the f64 reference has no model of.
//!
//! - [`context`]: libEGL loaded at run time, the surfaceless display, a no-config context.
//! - [`draw`](mod@draw): one draw from source: GL's own interface names what a
//!   [`Feed`](crate::feed::Feed) feeds, framebuffer objects per target, readback top row
//!   first.
//! - [`log`]: GL's compile log as located diagnostics.
//! - [`render`](mod@render): the scene (mesh, camera, light, material) drawn with a pair of sources.

pub mod canonical;
pub mod context;
pub mod draw;
pub mod log;
pub mod render;

pub use context::{Api, GlContext};
pub use draw::{draw, GlDraw, GlOutput, GlShader};
pub use render::{render, GlFrame};
