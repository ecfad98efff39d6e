//! Front ends: each turns one input language into a naga module, with errors located in the
//! user's file.
//!
//! - [`legacy`]: GLSL 1.10/1.20 and GLSL ES 1.00 → Vulkan GLSL 450 text (halfway's own
//!   lowering, since neither naga nor glslang takes these dialects to SPIR-V), which then goes
//!   through `glsl` or, with `--via glslang`, through glslang and `spirv`.
//! - `glsl`, `wgsl`, `spirv`: naga's readers, guarded against panics.
//! - [`glslang`] (feature `glslang`): Debian's glslang, the reference GLSL front end and the
//!   HLSL front end; without the feature, `no_glslang.rs` in its place refuses every request.
//!
//! Two are public, at the crate's root: `legacy`, for a port that wants the lowered text
//! itself with its interface map and source map (and for the tests of the lowering alone),
//! and `glslang`, for its reference check, its worker process and the CLI's worker entry.

#[cfg(feature = "glsl-in")]
pub(crate) mod glsl;
#[cfg(not(feature = "glsl-in"))]
pub(crate) use left_out::glsl;
#[cfg(feature = "glslang")]
pub mod glslang;
#[cfg(not(feature = "glslang"))]
#[path = "no_glslang.rs"]
pub mod glslang;
pub mod legacy;
pub(crate) mod locate;
pub(crate) mod macros;
pub(crate) mod spirv;
#[cfg(feature = "wgsl-in")]
pub(crate) mod wgsl;
#[cfg(not(feature = "wgsl-in"))]
pub(crate) use left_out::wgsl;

/// The stand-ins for the naga readers a build left out (features `glsl-in`, `wgsl-in`; the
/// SPIR-V reader's is in `spirv`): same signatures, each refusing with the feature's name, so
/// that the pipeline around them has no feature to test.
#[cfg(not(all(feature = "glsl-in", feature = "wgsl-in")))]
mod left_out {
    #[cfg(not(feature = "glsl-in"))]
    pub(crate) mod glsl {
        use crate::diagnostic::{Diagnostics, SpanMap};
        use crate::source::Stage;

        /// Refuses: the GLSL reader needs the `glsl-in` feature.
        pub fn parse(
            file: &str,
            _text: &str,
            _stage: Stage,
            _defines: &[(String, String)],
            _map_span: SpanMap<'_>,
        ) -> Result<naga::Module, Diagnostics> {
            Err(crate::features::left_out(file, "GLSL reader", "glsl-in").into())
        }
    }

    #[cfg(not(feature = "wgsl-in"))]
    pub(crate) mod wgsl {
        use crate::diagnostic::Diagnostics;

        /// Refuses: the WGSL reader needs the `wgsl-in` feature.
        pub fn parse(file: &str, _text: &str) -> Result<naga::Module, Diagnostics> {
            Err(crate::features::left_out(file, "WGSL reader", "wgsl-in").into())
        }
    }
}

use crate::diagnostic::Diagnostic;

/// Checks a `-D NAME=VALUE` definition before any preprocessor sees it: naga's GLSL lexer
/// panics on some values (upstream issue 5445), and glslang and pp-rs take the text as a
/// `#define` line. Accepted: an identifier not reserved to GL (`GL_`, `__`), and a value made
/// of identifiers, numbers, operators and spaces, what a `#define` line could hold.
pub fn check_define(file: &str, name: &str, value: &str) -> Result<(), Diagnostic> {
    let name_ok = name
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !name_ok {
        return Err(Diagnostic::error(
            file,
            format!(
                "invalid -D name `{}`: expected an identifier",
                name.escape_debug()
            ),
        ));
    }
    if name.starts_with("GL_") || name.contains("__") {
        return Err(Diagnostic::error(
            file,
            format!("invalid -D name `{name}`: names starting with `GL_` or containing `__` are reserved"),
        ));
    }
    let value_ok = value.chars().all(|c| {
        c.is_ascii_alphanumeric()
            || c == '_'
            || c == ' '
            || c == '\t'
            || "+-*/%().,<>=!&|^~?:[]".contains(c)
    });
    if !value_ok {
        return Err(Diagnostic::error(
            file,
            format!(
                "invalid -D value `{}` for `{name}`: only identifiers, numbers, operators and spaces are allowed",
                value.escape_debug()
            ),
        ));
    }
    Ok(())
}
