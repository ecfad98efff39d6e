//! Shader sources as the user gave them: a name, the bytes, and what language and stage they
//! are in.

use crate::diagnostic::Diagnostic;

/// A pipeline stage. Maps one to one onto naga's `ShaderStage`.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum Stage {
    /// Per vertex: attributes in, varyings and the position out.
    Vertex,
    /// Per pixel: varyings in, colours out.
    Fragment,
    /// Compute: read by the front ends, not drawn by the runners.
    Compute,
}

impl Stage {
    /// naga's name for the stage, for its front ends and entry points.
    pub fn to_naga(self) -> naga::ShaderStage {
        match self {
            Stage::Vertex => naga::ShaderStage::Vertex,
            Stage::Fragment => naga::ShaderStage::Fragment,
            Stage::Compute => naga::ShaderStage::Compute,
        }
    }

    /// halfway's stage for a naga entry point's; `None` for the mesh and task stages, which
    /// halfway does not handle.
    pub fn from_naga(stage: naga::ShaderStage) -> Option<Self> {
        match stage {
            naga::ShaderStage::Vertex => Some(Stage::Vertex),
            naga::ShaderStage::Fragment => Some(Stage::Fragment),
            naga::ShaderStage::Compute => Some(Stage::Compute),
            _ => None,
        }
    }

    /// The GLSL file extension for the stage (`vert`, `frag`, `comp`).
    pub fn extension(self) -> &'static str {
        match self {
            Stage::Vertex => "vert",
            Stage::Fragment => "frag",
            Stage::Compute => "comp",
        }
    }

    /// The stage a GLSL file extension names (`vert`, `frag`, `comp`), as glslang's tools
    /// read it.
    pub fn from_extension(ext: &str) -> Option<Self> {
        match ext {
            "vert" => Some(Stage::Vertex),
            "frag" => Some(Stage::Fragment),
            "comp" => Some(Stage::Compute),
            _ => None,
        }
    }
}

/// The input languages halfway reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Language {
    /// GLSL 1.10 / 1.20 and GLSL ES 1.00 (no `#version`, or 100, 110, 120): lowered by
    /// halfway to Vulkan GLSL 450 first.
    LegacyGlsl,
    /// GLSL with any other `#version` (naga reads 440–460).
    Glsl,
    /// HLSL as glslang reads it (naga has no HLSL front end).
    Hlsl,
    /// WGSL, read by naga.
    Wgsl,
    /// SPIR-V binary, read by naga.
    SpirV,
}

/// An input language as the user names it (`--lang`), where the file name does not tell it:
/// glslang's tests and many engines keep HLSL in `.frag`/`.vert` files, and stdin has no name.
/// GLSL's dialect (legacy or modern) still comes from `#version`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum InputLanguage {
    /// GLSL: legacy or modern by `#version`.
    Glsl,
    /// HLSL, through glslang.
    Hlsl,
    /// WGSL.
    Wgsl,
    /// SPIR-V binary.
    SpirV,
}

impl InputLanguage {
    /// The language `--lang` names: `glsl`, `hlsl`, `wgsl` or `spv`.
    pub fn parse(name: &str) -> Option<Self> {
        Some(match name {
            "glsl" => InputLanguage::Glsl,
            "hlsl" => InputLanguage::Hlsl,
            "wgsl" => InputLanguage::Wgsl,
            "spv" | "spirv" => InputLanguage::SpirV,
            _ => return None,
        })
    }

    fn hint(self) -> Language {
        match self {
            InputLanguage::Glsl => Language::Glsl,
            InputLanguage::Hlsl => Language::Hlsl,
            InputLanguage::Wgsl => Language::Wgsl,
            InputLanguage::SpirV => Language::SpirV,
        }
    }
}

/// One input file.
#[derive(Clone, Debug)]
pub struct Source {
    /// How diagnostics name the file: a path, `<stdin>`, or `shaders/NAME`.
    pub name: String,
    /// The file's contents as read: text for the source languages, a binary for SPIR-V, so
    /// that nothing is decoded before the language is known.
    pub bytes: Vec<u8>,
}

impl Source {
    /// A source named `name` (how diagnostics will call it) with these contents.
    pub fn new(name: impl Into<String>, bytes: impl Into<Vec<u8>>) -> Self {
        Source {
            name: name.into(),
            bytes: bytes.into(),
        }
    }

    /// The file's text, or a located error at the first byte that is not UTF-8.
    ///
    /// A NUL byte is refused wherever it stands, comments included: glslang reads C strings
    /// and would stop there, so every front end refuses it alike (`translate` and `validate`
    /// agree), at its place.
    pub fn text(&self) -> Result<&str, Diagnostic> {
        let text = std::str::from_utf8(&self.bytes).map_err(|e| {
            let at = e.valid_up_to();
            Diagnostic::error(&self.name, "the file is not valid UTF-8 text")
                .with_span(at..at + 1)
                .with_label("not UTF-8")
                .with_note(format!("the first invalid byte is at offset {at}"))
        })?;
        match text.find('\0') {
            Some(i) => Err(Diagnostic::error(&self.name, "the source holds a NUL byte")
                .with_span(i..i + 1)
                .with_label("NUL")),
            None => Ok(text),
        }
    }

    /// The text for rendering diagnostics against: lossy, so that even invalid UTF-8 shows.
    pub fn display_text(&self) -> String {
        if self.language_hint() == Some(Language::SpirV) {
            return String::new();
        }
        String::from_utf8_lossy(&self.bytes).into_owned()
    }

    fn extension(&self) -> Option<&str> {
        std::path::Path::new(&self.name).extension()?.to_str()
    }

    /// The language the file name promises, before looking inside (`.glsl`-family files
    /// answer [`Language::Glsl`]; [`Source::language`] tells legacy from modern).
    fn language_hint(&self) -> Option<Language> {
        match self.extension()? {
            "vert" | "frag" | "comp" | "glsl" => Some(Language::Glsl),
            "hlsl" => Some(Language::Hlsl),
            "wgsl" => Some(Language::Wgsl),
            "spv" => Some(Language::SpirV),
            _ => None,
        }
    }

    /// The input language: from the extension, and for GLSL from the `#version` directive.
    /// A nameless input (stdin) is sniffed: SPIR-V by its magic number, WGSL by `@`/`fn`,
    /// else GLSL.
    pub fn language(&self) -> Result<Language, Diagnostic> {
        self.language_as(None)
    }

    /// The input language, `named` by the user (`--lang`) or else as [`Source::language`]
    /// tells it.
    pub fn language_as(&self, named: Option<InputLanguage>) -> Result<Language, Diagnostic> {
        let hint = match named
            .map(InputLanguage::hint)
            .or_else(|| self.language_hint())
        {
            Some(hint) => hint,
            None if self.extension().is_some() => {
                return Err(Diagnostic::error(
                    &self.name,
                    format!(
                        "unknown shader extension `.{}`",
                        self.extension().unwrap_or_default()
                    ),
                )
                .with_note("expected .vert, .frag, .comp, .glsl, .hlsl, .wgsl or .spv"))
            }
            None => self.sniff(),
        };
        if hint != Language::Glsl {
            return Ok(hint);
        }
        Ok(match VersionDirective::find(self.text()?) {
            None
            | Some(VersionDirective {
                number: 100 | 110 | 120,
                ..
            }) => Language::LegacyGlsl,
            Some(_) => Language::Glsl,
        })
    }

    fn sniff(&self) -> Language {
        if self.bytes.len() >= 4 && self.bytes[..4] == [0x03, 0x02, 0x23, 0x07] {
            return Language::SpirV;
        }
        let text = String::from_utf8_lossy(&self.bytes);
        if text.contains("@vertex")
            || text.contains("@fragment")
            || text.contains("@compute")
            || text.contains("fn ")
        {
            Language::Wgsl
        } else {
            Language::Glsl
        }
    }

    /// The stage the extension names (`.vert`, `.frag`, `.comp`), if any.
    pub fn stage_from_extension(&self) -> Option<Stage> {
        Stage::from_extension(self.extension()?)
    }
}

/// A GLSL `#version` directive: what the runners read to pick a GL API for a source, and the
/// front ends to pick a dialect.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VersionDirective {
    /// The version number: 100, 110, 120, 300, 450, ...
    pub number: u16,
    /// `es` profile (`#version 300 es`, or 100, which is ES by definition).
    pub es: bool,
}

impl VersionDirective {
    /// The first `#version` directive of `text`, skipping comments and blank lines before it,
    /// as GLSL allows. `None` when there is none (GLSL 1.10 by the spec, ESSL 1.00 in WebGL).
    pub fn find(text: &str) -> Option<VersionDirective> {
        let mut rest = text;
        loop {
            rest = rest.trim_start();
            if let Some(after) = rest.strip_prefix("//") {
                rest = after.split_once('\n').map_or("", |(_, r)| r);
            } else if let Some(after) = rest.strip_prefix("/*") {
                rest = after.split_once("*/").map_or("", |(_, r)| r);
            } else {
                break;
            }
        }
        let directive = rest
            .strip_prefix('#')?
            .trim_start()
            .strip_prefix("version")?;
        let line = directive.lines().next().unwrap_or("");
        let mut words = line.split_whitespace();
        let number: u16 = words.next()?.parse().ok()?;
        let es = number == 100 || words.next() == Some("es");
        Some(VersionDirective { number, es })
    }
}
