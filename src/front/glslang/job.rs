//! One request to glslang and its answer, as plain data: what `ffi::run` takes and
//! gives, and what travels between halfway and its worker process as JSON.

use serde::{Deserialize, Serialize};

use crate::source::Stage;

/// The language glslang reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Dialect {
    /// GLSL of any version glslang reads.
    Glsl,
    /// HLSL, as glslang's HLSL front end reads it.
    Hlsl,
}

/// Which API's rules glslang applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Client {
    /// No client: GLSL / GLSL ES as the language specification has it (what
    /// `glslangValidator` without `-V` checks). The only reading of the legacy dialects.
    None,
    /// Vulkan GLSL (`GL_KHR_vulkan_glsl`) or HLSL for Vulkan, ready for SPIR-V.
    Vulkan,
}

/// One compile.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Job {
    /// The source language.
    pub dialect: Dialect,
    /// The client semantics (Vulkan for SPIR-V, none to only validate).
    pub client: Client,
    /// The shader stage, which glslang needs up front.
    pub stage: Stage,
    /// The source as the user wrote it. No NUL byte (checked before a job is made).
    pub text: String,
    /// Text glslang reads before `text` without counting its lines (the `-D` defines).
    pub preamble: String,
    /// The HLSL entry point function; `None` for GLSL (`main`).
    pub entry: Option<String>,
    /// The version assumed when `text` has no `#version` (glslang's `default_version`), and
    /// whether that default is the ES profile.
    pub default_version: i32,
    /// Whether a source without `#version` is ES (ESSL 1.00) rather than desktop GLSL 1.10.
    pub default_es: bool,
    /// Enforce ESSL 1.00's Appendix A minimum (WebGL 1's rules): `for` loops only in the
    /// constant-bounded form, no `while`/`do`, array indexing only with constant-index
    /// expressions where the appendix says so. glslang's default resource limits waive them.
    pub appendix_a: bool,
    /// Generate SPIR-V after a successful link (else only parse and link).
    pub spirv: bool,
}

/// What glslang said.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Outcome {
    /// Whether preprocessing, parsing, linking and (if asked) SPIR-V generation all succeeded.
    pub ok: bool,
    /// The info logs of every step that ran, in order (glslang's `ERROR: 0:LINE: ...` lines).
    pub log: String,
    /// The SPIR-V, when asked for and `ok`.
    pub words: Vec<u32>,
}
