//! What the lowering returns, and the names it gives what it adds (the uniform block, the
//! viewport height for `gl_FragCoord`, the `gl_DepthRange` uniforms): a module of its own, so
//! that the passes that make them and the driver that returns them both depend on it.

use std::ops::Range;

use super::text_out;
use crate::interface::InterfaceMap;
use crate::source::Stage;

/// Name of the uniform block the loose uniforms are gathered into.
pub const BLOCK_NAME: &str = "halfway_Uniforms";
/// Name of the block member the host sets to the framebuffer height (for `gl_FragCoord`).
pub const VIEWPORT_HEIGHT: &str = "halfway_viewportHeight";

/// The prefix of the uniforms `gl_DepthRange.near`, `.far` and `.diff` become (ESSL 1.00
/// §7.5: a uniform struct GL sets from `glDepthRange`; Vulkan has none).
pub const DEPTH_RANGE: &str = "halfway_DepthRange";

/// A legacy shader rewritten as Vulkan-flavoured GLSL 450 that naga's GLSL front end reads.
#[derive(Clone, Debug)]
pub struct Lowered {
    /// The stage the text is for (from the file name or the caller).
    pub stage: Stage,
    /// The generated `#version 450` source.
    pub glsl: String,
    /// The lowering's choices: locations, bindings, the uniform block's std140 layout, and
    /// what the host must set that the source did not (e.g. `gl_DepthRange`).
    pub interface: InterfaceMap,
    /// From byte ranges of [`Lowered::glsl`] back to the user's file, for located errors.
    pub source_map: SourceMap,
}

/// Maps byte ranges of [`Lowered::glsl`] back to the original source.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    pub(super) map: text_out::Map,
}

impl SourceMap {
    /// The original span that produced the generated text at `lowered`, if any.
    pub fn original_span(&self, lowered: Range<usize>) -> Option<Range<usize>> {
        self.map.original_span(lowered)
    }
}
