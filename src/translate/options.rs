//! How to read an input: [`FrontOptions`] and the GLSL front end it picks ([`Via`]).

use crate::front::glslang::Isolation;
use crate::source::{InputLanguage, Stage};

/// Which front end reads GLSL (legacy GLSL after lowering, and GLSL 440–460).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Via {
    /// naga's GLSL front end: fast, in-process, the default.
    #[default]
    Naga,
    /// glslang → SPIR-V → naga's SPIR-V front end (feature `glslang`).
    Glslang,
}

/// How to read an input.
///
/// `#[non_exhaustive]`: outside this crate, build one with [`FrontOptions::new`] and the
/// builder methods, so that a new option breaks no caller. The glslang options exist with or
/// without the `glslang` feature; without it, a request that needs glslang is refused.
#[derive(Clone, Debug, Default)]
#[non_exhaustive]
pub struct FrontOptions {
    /// The stage, where the file name does not tell it (`.glsl`, `.hlsl`, stdin).
    pub stage: Option<Stage>,
    /// The entry point: needed for HLSL; picks one of several for the back ends.
    pub entry: Option<String>,
    /// `-D NAME=VALUE` preprocessor definitions (GLSL and HLSL).
    pub defines: Vec<(String, String)>,
    /// Which front end reads GLSL.
    pub via: Via,
    /// Also check GLSL sources with glslang, the reference front end, in their own dialect
    /// (feature `glslang`). Off by default: glslang costs tens of milliseconds a process.
    pub reference_check: bool,
    /// The input language, where the file name does not tell it (`--lang`); `None`: from the
    /// extension (and for GLSL from `#version`), or sniffed for a nameless input.
    pub language: Option<InputLanguage>,
    /// Where glslang runs (feature `glslang`; set with [`FrontOptions::glslang_isolation`]).
    pub(crate) glslang_isolation: Isolation,
}

impl FrontOptions {
    /// The defaults: stage from the file name, no defines, naga's GLSL front end.
    pub fn new() -> Self {
        FrontOptions::default()
    }

    /// Sets the stage (for `.glsl`, `.hlsl` and stdin, whose name does not tell it).
    pub fn stage(mut self, stage: Stage) -> Self {
        self.stage = Some(stage);
        self
    }

    /// Names the input language where the file name does not tell it (`--lang`).
    pub fn language(mut self, language: InputLanguage) -> Self {
        self.language = Some(language);
        self
    }

    /// Sets the entry point (needed for HLSL).
    pub fn entry(mut self, entry: impl Into<String>) -> Self {
        self.entry = Some(entry.into());
        self
    }

    /// Adds a `-D NAME=VALUE` preprocessor definition.
    pub fn define(mut self, name: impl Into<String>, value: impl Into<String>) -> Self {
        self.defines.push((name.into(), value.into()));
        self
    }

    /// Adds `NAME=VALUE` defines, in order (a variant's defines).
    pub fn defines(mut self, defines: &[(String, String)]) -> Self {
        self.defines.extend_from_slice(defines);
        self
    }

    /// Chooses the GLSL front end.
    pub fn via(mut self, via: Via) -> Self {
        self.via = via;
        self
    }

    /// Turns glslang's reference check of GLSL sources on or off (feature `glslang`).
    pub fn reference_check(mut self, on: bool) -> Self {
        self.reference_check = on;
        self
    }

    /// Chooses where glslang runs: in this process, or in a worker process that survives
    /// glslang's crashes (feature `glslang`; without it every glslang request is refused).
    pub fn glslang_isolation(mut self, isolation: Isolation) -> Self {
        self.glslang_isolation = isolation;
        self
    }
}
