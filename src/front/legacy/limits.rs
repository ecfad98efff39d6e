//! The built-in constants of the legacy dialects (`gl_MaxVaryingVectors`, ...): `decl` reads
//! them in array sizes, and the rewrite writes their values, since Vulkan GLSL has none of
//! these names.

use super::tokens::Dialect;

/// The built-in constants (ESSL 1.00 §7.4, GLSL 1.20 §7.4) of `dialect`, with the values the
/// specifications give, which are the minimum every implementation provides: Vulkan GLSL has
/// none of these names, so the lowering writes the value (and array sizes may use them).
pub fn builtin_constants(dialect: Dialect) -> &'static [(&'static str, u32)] {
    const ES: [(&str, u32); 8] = [
        ("gl_MaxVertexAttribs", 8),
        ("gl_MaxVertexUniformVectors", 128),
        ("gl_MaxVaryingVectors", 8),
        ("gl_MaxVertexTextureImageUnits", 0),
        ("gl_MaxCombinedTextureImageUnits", 8),
        ("gl_MaxTextureImageUnits", 8),
        ("gl_MaxFragmentUniformVectors", 16),
        ("gl_MaxDrawBuffers", 1),
    ];
    const DESKTOP: [(&str, u32); 12] = [
        ("gl_MaxLights", 8),
        ("gl_MaxClipPlanes", 6),
        ("gl_MaxTextureUnits", 2),
        ("gl_MaxTextureCoords", 2),
        ("gl_MaxVertexAttribs", 16),
        ("gl_MaxVertexUniformComponents", 512),
        ("gl_MaxVaryingFloats", 32),
        ("gl_MaxVertexTextureImageUnits", 0),
        ("gl_MaxCombinedTextureImageUnits", 2),
        ("gl_MaxTextureImageUnits", 2),
        ("gl_MaxFragmentUniformComponents", 64),
        ("gl_MaxDrawBuffers", 1),
    ];
    if dialect == Dialect::Es100 {
        &ES
    } else {
        &DESKTOP
    }
}

/// The value of the built-in constant `word` in `dialect`, if it is one.
pub fn builtin_constant(dialect: Dialect, word: &str) -> Option<u32> {
    builtin_constants(dialect)
        .iter()
        .find(|(name, _)| *name == word)
        .map(|&(_, v)| v)
}
