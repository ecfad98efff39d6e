//! `front::glslang` when halfway is built without the `glslang` feature: the functions
//! `translate` calls, each refusing with a located error that names the feature, so that
//! `translate` reads the same with or without it.

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::front::spirv::lines::Lines;
use crate::source::{Source, Stage};

#[path = "glslang/isolation.rs"]
mod isolation;

pub use isolation::Isolation;

/// glslang's reference check (`FrontOptions::reference_check`): refused.
pub(crate) fn validate(
    file: &str,
    _text: &str,
    _stage: Stage,
    _defines: &[(String, String)],
    _isolation: &Isolation,
) -> Result<(), Diagnostics> {
    Err(no_glslang(file, "the reference check").into())
}

/// GLSL through glslang (`--via glslang`): refused.
pub(crate) fn read_glsl(
    file: &str,
    _text: &str,
    _stage: Stage,
    _defines: &[(String, String)],
    _isolation: &Isolation,
) -> Result<(naga::Module, Lines), Diagnostics> {
    Err(no_glslang(file, "--via glslang").into())
}

/// HLSL, which only glslang reads: refused.
pub(crate) fn read_hlsl(
    source: &Source,
    _stage: Stage,
    _entry: Option<&str>,
    _defines: &[(String, String)],
    _isolation: &Isolation,
) -> Result<(naga::Module, Lines), Diagnostics> {
    Err(no_glslang(&source.name, "HLSL input").into())
}

fn no_glslang(file: &str, what: &str) -> Diagnostic {
    Diagnostic::error(
        file,
        format!("{what} needs glslang, and halfway was built without the `glslang` feature"),
    )
}
