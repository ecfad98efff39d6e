//! GLSL 1.10 / 1.20 and GLSL ES 1.00 → Vulkan GLSL 450 (see the lowering helper's work).

use std::ops::Range;

use crate::diagnostic::Diagnostics;
use crate::interface::InterfaceMap;
use crate::source::Stage;

/// A legacy shader rewritten as Vulkan-flavoured GLSL 450 that naga's GLSL front end reads.
#[derive(Clone, Debug)]
pub struct Lowered {
    pub stage: Stage,
    /// The generated `#version 450` source.
    pub glsl: String,
    pub interface: InterfaceMap,
    pub source_map: SourceMap,
}

/// Maps byte ranges of [`Lowered::glsl`] back to the original source.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {}

impl SourceMap {
    /// The original span that produced the generated text at `lowered`, if any.
    pub fn original_span(&self, _lowered: Range<usize>) -> Option<Range<usize>> {
        None
    }
}

/// Lowers one legacy shader of one stage. `file` names the source in diagnostics.
pub fn lower(
    _file: &str,
    _text: &str,
    _stage: Stage,
    _defines: &[(String, String)],
) -> Result<Lowered, Diagnostics> {
    todo!("legacy lowering")
}

/// Lowers a vertex and a fragment shader together, so that they link: varyings get matching
/// locations and the loose uniforms of both stages share one block layout.
pub fn lower_pair(
    _vert: (&str, &str),
    _frag: (&str, &str),
    _defines: &[(String, String)],
) -> Result<(Lowered, Lowered), Diagnostics> {
    todo!("legacy lowering")
}
