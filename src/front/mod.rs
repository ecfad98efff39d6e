//! Front ends: each turns one input language into a naga module, with errors located in the
//! user's file.
//!
//! - [`legacy`]: GLSL 1.10/1.20 and GLSL ES 1.00 → Vulkan GLSL 450 text (halfway's own
//!   lowering, since neither naga nor glslang takes these dialects to SPIR-V), which then goes
//!   through [`glsl`] or, with `--via glslang`, through glslang and [`spirv`].
//! - [`glsl`], [`wgsl`], [`spirv`]: naga's readers, guarded against panics.
//! - [`glslang`] (feature `glslang`): Debian's glslang, the reference GLSL front end and the
//!   HLSL front end.

pub mod glsl;
#[cfg(feature = "glslang")]
pub mod glslang;
pub mod legacy;
pub mod spirv;
pub mod wgsl;

use std::ops::Range;

/// Maps a span in the text a parser saw to a span in the user's file.
pub type SpanMap<'a> = &'a (dyn Fn(Range<usize>) -> Option<Range<usize>> + Sync);

/// The identity [`SpanMap`], for parsers that read the user's file as written.
pub fn same_span(span: Range<usize>) -> Option<Range<usize>> {
    Some(span)
}
