//! The ash runner: Vulkan 1.1, headless and offscreen, lavapipe by default.
//!
//! - [`instance`]: loader, instance, validation messenger, device selection ([`Gpu`]).
//! - `buffers`: buffers, images and their memory, and cleanup.
//! - [`draw`]: one offscreen draw described by data, with timestamps and readback.
//! - [`render`](mod@render): the scene with a program, and the capture of its fragment inputs.
//! - [`probe`](mod@probe): the fragment shader on chosen input records.

pub(crate) mod buffers;
pub mod draw;
pub mod instance;
pub mod probe;
pub mod render;

pub use instance::{Gpu, GpuOptions};
pub use probe::{probe, Probe};
pub use render::{capture, render, Capture, Frame};
