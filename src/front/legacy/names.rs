//! Which user identifiers must be renamed in GLSL 450, and how.
//!
//! Legacy GLSL lets a shader call a variable `texture`, `sample` or `input`; in GLSL 4.50 these
//! are keywords, reserved words or built-in functions that the lowering itself calls (a local
//! `texture` would hide the `texture()` the rewritten `texture2D()` becomes). Such names get a
//! trailing underscore (more if that is taken), chosen against every identifier of the program
//! so that a rename never collides with a user's name and both stages of a pair agree.

use std::collections::{BTreeMap, BTreeSet};

use super::tokens::Dialect;

/// Words of GLSL 4.50 (keywords, Vulkan GLSL keywords, reserved words) and naga's GLSL lexer
/// that are not legacy syntax.
const RESERVED_450: &[&str] = &[
    // GLSL 4.50 keywords that legacy GLSL does not have (or has only as reserved words).
    "buffer",
    "shared",
    "coherent",
    "volatile",
    "restrict",
    "readonly",
    "writeonly",
    "atomic_uint",
    "layout",
    "flat",
    "smooth",
    "noperspective",
    "patch",
    "sample",
    "switch",
    "case",
    "default",
    "subroutine",
    "precise",
    "double",
    "uint",
    "dvec2",
    "dvec3",
    "dvec4",
    "uvec2",
    "uvec3",
    "uvec4",
    "dmat2",
    "dmat3",
    "dmat4",
    "dmat2x2",
    "dmat2x3",
    "dmat2x4",
    "dmat3x2",
    "dmat3x3",
    "dmat3x4",
    "dmat4x2",
    "dmat4x3",
    "dmat4x4",
    "isampler1D",
    "isampler2D",
    "isampler3D",
    "isamplerCube",
    "usampler1D",
    "usampler2D",
    "usampler3D",
    "usamplerCube",
    "samplerCubeShadow",
    "sampler1DArray",
    "sampler2DArray",
    "sampler1DArrayShadow",
    "sampler2DArrayShadow",
    "isampler1DArray",
    "isampler2DArray",
    "usampler1DArray",
    "usampler2DArray",
    "sampler2DRect",
    "sampler2DRectShadow",
    "isampler2DRect",
    "usampler2DRect",
    "samplerBuffer",
    "isamplerBuffer",
    "usamplerBuffer",
    "sampler2DMS",
    "isampler2DMS",
    "usampler2DMS",
    "sampler2DMSArray",
    "isampler2DMSArray",
    "usampler2DMSArray",
    "samplerCubeArray",
    "samplerCubeArrayShadow",
    "isamplerCubeArray",
    "usamplerCubeArray",
    "image1D",
    "iimage1D",
    "uimage1D",
    "image2D",
    "iimage2D",
    "uimage2D",
    "image3D",
    "iimage3D",
    "uimage3D",
    "image2DRect",
    "iimage2DRect",
    "uimage2DRect",
    "imageCube",
    "iimageCube",
    "uimageCube",
    "imageBuffer",
    "iimageBuffer",
    "uimageBuffer",
    "image1DArray",
    "iimage1DArray",
    "uimage1DArray",
    "image2DArray",
    "iimage2DArray",
    "uimage2DArray",
    "imageCubeArray",
    "iimageCubeArray",
    "uimageCubeArray",
    "image2DMS",
    "iimage2DMS",
    "uimage2DMS",
    "image2DMSArray",
    "iimage2DMSArray",
    "uimage2DMSArray",
    // Vulkan GLSL.
    "texture1D",
    "texture1DArray",
    "itexture1D",
    "itexture1DArray",
    "utexture1D",
    "utexture1DArray",
    "texture2D",
    "texture2DArray",
    "itexture2D",
    "itexture2DArray",
    "utexture2D",
    "utexture2DArray",
    "texture2DRect",
    "itexture2DRect",
    "utexture2DRect",
    "texture2DMS",
    "itexture2DMS",
    "utexture2DMS",
    "texture2DMSArray",
    "itexture2DMSArray",
    "utexture2DMSArray",
    "texture3D",
    "itexture3D",
    "utexture3D",
    "textureCube",
    "itextureCube",
    "utextureCube",
    "textureCubeArray",
    "itextureCubeArray",
    "utextureCubeArray",
    "textureBuffer",
    "itextureBuffer",
    "utextureBuffer",
    "sampler",
    "samplerShadow",
    "subpassInput",
    "isubpassInput",
    "usubpassInput",
    "subpassInputMS",
    "isubpassInputMS",
    "usubpassInputMS",
    // Reserved for future use in 4.50.
    "common",
    "partition",
    "active",
    "asm",
    "class",
    "union",
    "enum",
    "typedef",
    "template",
    "this",
    "resource",
    "goto",
    "inline",
    "noinline",
    "public",
    "static",
    "extern",
    "external",
    "interface",
    "long",
    "short",
    "half",
    "fixed",
    "unsigned",
    "superp",
    "input",
    "output",
    "hvec2",
    "hvec3",
    "hvec4",
    "fvec2",
    "fvec3",
    "fvec4",
    "sampler3DRect",
    "filter",
    "sizeof",
    "cast",
    "namespace",
    "using",
    // naga's lexer: type names it knows beyond GLSL's.
    "float16_t",
    "f16vec2",
    "f16vec3",
    "f16vec4",
    "f16mat2",
    "f16mat3",
    "f16mat4",
    // GLSL 4.50 built-in functions legacy GLSL lacks: a user function or variable of that name
    // would clash with (or hide) the built-in in 450.
    "texture",
    "textureProj",
    "textureLod",
    "textureProjLod",
    "textureGrad",
    "textureProjGrad",
    "textureOffset",
    "textureSize",
    "textureQueryLevels",
    "texelFetch",
    "texelFetchOffset",
    "textureLodOffset",
    "textureGradOffset",
    "textureProjOffset",
    "imageLoad",
    "imageStore",
    "imageSize",
    "round",
    "roundEven",
    "trunc",
    "modf",
    "isnan",
    "isinf",
    "floatBitsToInt",
    "floatBitsToUint",
    "intBitsToFloat",
    "uintBitsToFloat",
    "fma",
    "frexp",
    "ldexp",
    "packUnorm2x16",
    "packSnorm2x16",
    "packUnorm4x8",
    "packSnorm4x8",
    "unpackUnorm2x16",
    "unpackSnorm2x16",
    "unpackUnorm4x8",
    "unpackSnorm4x8",
    "packHalf2x16",
    "unpackHalf2x16",
    "packDouble2x32",
    "unpackDouble2x32",
    "determinant",
    "inverse",
    "sinh",
    "cosh",
    "tanh",
    "asinh",
    "acosh",
    "atanh",
    "bitfieldExtract",
    "bitfieldInsert",
    "bitfieldReverse",
    "bitCount",
    "findLSB",
    "findMSB",
    "uaddCarry",
    "usubBorrow",
    "umulExtended",
    "imulExtended",
    "barrier",
    "memoryBarrier",
    "dFdxFine",
    "dFdyFine",
    "dFdxCoarse",
    "dFdyCoarse",
    "interpolateAtCentroid",
    "interpolateAtSample",
    "interpolateAtOffset",
    "EmitVertex",
    "EndPrimitive",
];

/// Words that GLSL 1.20 (not 1.10 or ES 1.00) uses itself: its built-ins and qualifiers.
const ONLY_IN_120: &[&str] = &["transpose", "outerProduct"];

/// Whether `word`, used as an identifier in `dialect`, must be renamed.
pub fn needs_rename(word: &str, dialect: Dialect) -> bool {
    if word.starts_with("halfway_") {
        // The lowering's own names live there.
        return true;
    }
    if dialect != Dialect::Desktop120 && ONLY_IN_120.contains(&word) {
        return true;
    }
    is_reserved_450(word)
}

/// Every identifier of a shader is checked against the list: a set, not a scan of its
/// ~270 words each time.
fn is_reserved_450(word: &str) -> bool {
    static SET: std::sync::LazyLock<std::collections::HashSet<&'static str>> =
        std::sync::LazyLock::new(|| RESERVED_450.iter().copied().collect());
    SET.contains(word)
}

/// Picks renames for every identifier that needs one, avoiding all names in `used`, and
/// unique names for generated identifiers.
#[derive(Debug, Default)]
pub struct Namer {
    used: BTreeSet<String>,
    pub renames: BTreeMap<String, String>,
}

impl Namer {
    pub fn new<'a>(idents: impl IntoIterator<Item = &'a str>, dialects: &[Dialect]) -> Self {
        let mut namer = Namer::default();
        let idents: BTreeSet<&str> = idents.into_iter().collect();
        namer.used.extend(idents.iter().map(|s| s.to_string()));
        for word in idents {
            if dialects.iter().any(|&d| needs_rename(word, d)) {
                let new = namer.fresh(word);
                namer.renames.insert(word.to_owned(), new);
            }
        }
        namer
    }

    /// `base` with as many trailing underscores as make it unused; then marks it used.
    pub fn fresh(&mut self, base: &str) -> String {
        let mut candidate = format!("{base}_");
        while self.used.contains(&candidate) || needs_rename_any(&candidate) {
            candidate.push('_');
        }
        self.used.insert(candidate.clone());
        candidate
    }

    /// `wanted` if it is unused, else a fresh name from it; marks it used.
    pub fn claim(&mut self, wanted: &str) -> String {
        if self.used.contains(wanted) {
            return self.fresh(wanted);
        }
        self.used.insert(wanted.to_owned());
        wanted.to_owned()
    }

    pub fn get<'a>(&'a self, word: &'a str) -> &'a str {
        self.renames.get(word).map_or(word, String::as_str)
    }
}

fn needs_rename_any(word: &str) -> bool {
    is_reserved_450(word)
}
