//! Debian's glslang (feature `glslang`): the reference GLSL front end, the HLSL front end, and
//! the second compile path for GLSL (glslang → SPIR-V → naga). To be built by the glslang work.

use crate::diagnostic::Diagnostics;
use crate::source::Stage;

/// What glslang is asked to read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Input<'a> {
    /// GLSL in the dialect its `#version` says (legacy dialects included).
    Glsl,
    /// HLSL with this entry point.
    Hlsl { entry: &'a str },
}

/// Checks `text` with glslang as the reference front end, in its own dialect.
pub fn validate(
    _file: &str,
    _text: &str,
    _stage: Stage,
    _defines: &[(String, String)],
    _isolation: &Isolation,
) -> Result<(), Diagnostics> {
    todo!("glslang reference validation")
}

/// Compiles `text` to Vulkan SPIR-V with glslang.
pub fn compile(
    _file: &str,
    _text: &str,
    _stage: Stage,
    _input: Input<'_>,
    _defines: &[(String, String)],
    _isolation: &Isolation,
) -> Result<Vec<u32>, Diagnostics> {
    todo!("glslang compile")
}

/// Where glslang runs. It is C++: a crash inside it would take the calling process with it.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Isolation {
    /// In this process (fast; for trusted input and tests).
    #[default]
    InProcess,
    /// In a child process: this executable run with the worker argument.
    Worker(std::path::PathBuf),
}
