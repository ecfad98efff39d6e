//! The translation pipeline: a [`Source`] through its front end to a validated naga module
//! ([`parse`], [`parse_pair`]), and a module out to a [`Target`] ([`write()`]). The CLI, the
//! runners, the tests and the benchmarks all translate through these three functions.

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::front::{self, legacy};
use crate::interface::InterfaceMap;
use crate::source::{InputLanguage, Language, Source, Stage};
use crate::{back, guard, reflect, valid};

pub use crate::back::{Output, Target};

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
/// builder methods, so that no code depends on which fields a feature adds.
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
    #[cfg(feature = "glslang")]
    pub(crate) glslang_isolation: front::glslang::Isolation,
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
    /// glslang's crashes.
    #[cfg(feature = "glslang")]
    pub fn glslang_isolation(mut self, isolation: front::glslang::Isolation) -> Self {
        self.glslang_isolation = isolation;
        self
    }
}

/// A validated naga module and what the host needs to know about it.
#[derive(Debug)]
pub struct Parsed {
    /// The input's name, for diagnostics from the back ends.
    pub file: String,
    /// The input language, as the name and `#version` told it.
    pub language: Language,
    /// The stage, for single-stage inputs (all but WGSL and SPIR-V, which may hold several).
    pub stage: Option<Stage>,
    /// The entry point the back ends write: `--entry`, else the module's only one.
    pub entry: Option<String>,
    /// The module, validated.
    pub module: naga::Module,
    /// The validator's facts about `module`, which every back end needs.
    pub info: naga::valid::ModuleInfo,
    /// Locations, bindings and uniform layout: the legacy lowering's choices for legacy GLSL,
    /// read back from the module for everything else.
    pub interface: InterfaceMap,
    /// For legacy GLSL: the Vulkan GLSL 450 the lowering wrote.
    pub lowered: Option<String>,
    /// For legacy GLSL: from spans in [`Parsed::lowered`] (the module's) to the user's file,
    /// for errors the back ends find in the module.
    pub source_map: Option<legacy::SourceMap>,
    /// Whether the module's spans are byte ranges of the text naga parsed; not for modules
    /// read from glslang's SPIR-V (HLSL, `--via glslang`), whose spans are SPIR-V offsets.
    pub spans_in_text: bool,
    /// For modules read from glslang's SPIR-V: the source lines its `OpLine`s gave, which
    /// take those offsets back to the text glslang compiled.
    pub spirv_lines: Option<front::spirv::lines::Lines>,
}

impl Parsed {
    /// The same input with `module` (and its `info`) in place of this one's: what a pass on the
    /// validated module returns. Spans the pass kept still point into the user's file.
    pub fn with_module(&self, module: naga::Module, info: naga::valid::ModuleInfo) -> Parsed {
        Parsed {
            file: self.file.clone(),
            language: self.language,
            stage: self.stage,
            entry: self.entry.clone(),
            module,
            info,
            interface: self.interface.clone(),
            lowered: self.lowered.clone(),
            source_map: self.source_map.clone(),
            spans_in_text: self.spans_in_text,
            spirv_lines: self.spirv_lines.clone(),
        }
    }

    /// A span of the module (in the text naga parsed) as a span in the user's file.
    pub fn original_span(&self, span: std::ops::Range<usize>) -> Option<std::ops::Range<usize>> {
        let span = match &self.spirv_lines {
            _ if self.spans_in_text => span,
            Some(lines) => lines.text_span(span)?,
            None => return None,
        };
        match &self.source_map {
            Some(map) => map.original_span(span),
            None => Some(span),
        }
    }
}

/// Reads one source to a validated naga module.
pub fn parse(source: &Source, options: &FrontOptions) -> Result<Parsed, Diagnostics> {
    guarded(&source.name, || parse_unguarded(source, options))
        .map_err(|d| d.located(&source.name, &source.display_text()))
}

/// Reads a legacy vertex/fragment pair together, so that they link: matching varying
/// locations and one uniform block layout shared by both stages. Inputs in other languages
/// are read one by one with [`parse`] (their bindings are already explicit).
pub fn parse_pair(
    vert: &Source,
    frag: &Source,
    options: &FrontOptions,
) -> Result<(Parsed, Parsed), Diagnostics> {
    guarded(&vert.name, || parse_pair_unguarded(vert, frag, options)).map_err(|d| {
        d.located(&vert.name, &vert.display_text())
            .located(&frag.name, &frag.display_text())
    })
}

/// Writes a parsed module to `target`.
pub fn write(parsed: &Parsed, target: Target) -> Result<Output, Diagnostics> {
    guarded(&parsed.file, || write_unguarded(parsed, target))
}

/// Runs one pipeline step on a guarded thread ([`guard::isolate`]): the naga calls inside it
/// then share that thread instead of starting one each.
fn guarded<T: Send>(
    file: &str,
    step: impl FnOnce() -> Result<T, Diagnostics> + Send,
) -> Result<T, Diagnostics> {
    guard::isolate(file, "the translator", step)?
}

fn parse_unguarded(source: &Source, options: &FrontOptions) -> Result<Parsed, Diagnostics> {
    let language = source.language_as(options.language)?;
    match language {
        Language::LegacyGlsl => {
            let text = source.text()?;
            let stage = stage_of(source, options)?;
            reference_check(source, stage, options)?;
            let lowered = legacy::lower(&source.name, text, stage, &options.defines)?;
            from_lowered(source, lowered, options).or_else(|first| {
                // Scalar `dot`, `matrixCompMult`, ...: naga lacks them; lower with stand-ins
                // (only now, so that other shaders keep their plain built-in calls).
                legacy::lower_with_stand_ins(&source.name, text, stage, &options.defines)
                    .and_then(|again| from_lowered(source, again, options))
                    .map_err(|_| first)
            })
        }
        Language::Glsl => {
            let text = source.text()?;
            let stage = stage_of(source, options)?;
            reference_check(source, stage, options)?;
            let (module, lines) = match options.via {
                Via::Naga => (
                    front::glsl::parse(
                        &source.name,
                        text,
                        stage,
                        &options.defines,
                        &crate::diagnostic::same_span,
                    )
                    .map_err(|d| with_version_hint(d, text))?,
                    None,
                ),
                Via::Glslang => {
                    let (module, lines) = glslang_glsl(source, text, stage, options)?;
                    (module, Some(lines))
                }
            };
            finish(source, language, Some(stage), module, options, None, lines)
        }
        Language::Hlsl => {
            let stage = stage_of(source, options)?;
            let (module, lines) = hlsl(source, stage, options)?;
            finish(
                source,
                language,
                Some(stage),
                module,
                options,
                None,
                Some(lines),
            )
        }
        Language::Wgsl => {
            let module = front::wgsl::parse(&source.name, source.text()?)?;
            finish(source, language, options.stage, module, options, None, None)
        }
        Language::SpirV => {
            let module =
                front::spirv::parse(&source.name, &source.bytes, front::spirv::ClipSpace::Vulkan)?;
            finish(source, language, options.stage, module, options, None, None)
        }
    }
}

fn parse_pair_unguarded(
    vert: &Source,
    frag: &Source,
    options: &FrontOptions,
) -> Result<(Parsed, Parsed), Diagnostics> {
    let legacy_pair = vert.language_as(options.language)? == Language::LegacyGlsl
        && frag.language_as(options.language)? == Language::LegacyGlsl;
    if !legacy_pair {
        let vert_options = FrontOptions {
            stage: Some(Stage::Vertex),
            ..options.clone()
        };
        let frag_options = FrontOptions {
            stage: Some(Stage::Fragment),
            ..options.clone()
        };
        return Ok((parse(vert, &vert_options)?, parse(frag, &frag_options)?));
    }
    reference_check(vert, Stage::Vertex, options)?;
    reference_check(frag, Stage::Fragment, options)?;
    let pair = (
        (vert.name.as_str(), vert.text()?),
        (frag.name.as_str(), frag.text()?),
    );
    let read = |(v, f): (legacy::Lowered, legacy::Lowered)| {
        Ok((
            from_lowered(vert, v, options)?,
            from_lowered(frag, f, options)?,
        ))
    };
    read(legacy::lower_pair(pair.0, pair.1, &options.defines)?).or_else(|first: Diagnostics| {
        // As in `parse`: stand-ins for built-ins naga lacks, only when naga refused.
        legacy::lower_pair_with_stand_ins(pair.0, pair.1, &options.defines)
            .and_then(read)
            .map_err(|_| first)
    })
}

fn write_unguarded(parsed: &Parsed, target: Target) -> Result<Output, Diagnostics> {
    let Parsed {
        file, module, info, ..
    } = parsed;
    let single = || back::pick_entry_point(file, module, parsed.stage, parsed.entry.as_deref());
    // SPIR-V, MSL and HLSL hold several entry points in one file; write them all when the
    // input had several and none was chosen.
    let chosen = || -> Result<Option<&naga::EntryPoint>, Diagnostic> {
        if parsed.entry.is_none() && parsed.stage.is_none() && module.entry_points.len() > 1 {
            Ok(None)
        } else {
            single().map(Some)
        }
    };
    if module.entry_points.is_empty() && target != Target::Wgsl {
        return Err(no_entry_point(parsed, target).into());
    }
    back::support::check(file, module, info, target, &|span| {
        parsed.original_span(span)
    })?;
    let output = match target {
        Target::SpirV => Output::SpirV(back::spv::write(file, module, info, chosen()?)?),
        Target::Wgsl => Output::Text(back::wgsl::write(file, module, info)?),
        Target::Msl(version) => {
            let slots = &parsed.interface.msl;
            Output::Text(back::msl::write(
                file,
                module,
                info,
                version,
                chosen()?,
                slots,
            )?)
        }
        Target::Glsl(version) => {
            let from_hlsl = parsed.language == Language::Hlsl;
            Output::Text(back::glsl::write(
                file,
                module,
                info,
                version,
                single()?,
                from_hlsl,
            )?)
        }
        Target::Hlsl(model) => {
            let from_hlsl = parsed.language == Language::Hlsl;
            Output::Text(back::hlsl::write(
                file,
                module,
                info,
                model,
                chosen()?,
                from_hlsl,
            )?)
        }
    };
    Ok(output)
}

/// naga reads GLSL 440–460 only; a user with another `#version` should hear what does read it.
/// A module without an entry point (a WGSL library file, say) is valid WGSL but no shader
/// for the other targets. The error points at the file's first declaration: the fact is
/// about the whole file, and that is where a reader starts looking.
fn no_entry_point(parsed: &Parsed, target: Target) -> Diagnostic {
    let module = &parsed.module;
    let first = module
        .overrides
        .iter()
        .map(|(h, _)| module.overrides.get_span(h))
        .chain(
            module
                .constants
                .iter()
                .map(|(h, _)| module.constants.get_span(h)),
        )
        .chain(
            module
                .global_variables
                .iter()
                .map(|(h, _)| module.global_variables.get_span(h)),
        )
        .chain(
            module
                .functions
                .iter()
                .map(|(h, _)| module.functions.get_span(h)),
        )
        .filter_map(|span| parsed.original_span(span.to_range()?))
        .min_by_key(|span| span.start);
    let diag = Diagnostic::error(
        &parsed.file,
        format!(
            "the file declares no entry point, and {} output needs one",
            match target {
                Target::SpirV => "SPIR-V",
                Target::Msl(_) => "MSL",
                Target::Glsl(_) => "GLSL",
                Target::Hlsl(_) => "HLSL",
                Target::Wgsl => "WGSL",
            }
        ),
    )
    .with_note("mark the shader's function `@vertex`, `@fragment` or `@compute` (WGSL output can hold a module without one)");
    match first {
        Some(span) => diag.with_span(span),
        None => diag,
    }
}

fn with_version_hint(mut diagnostics: Diagnostics, text: &str) -> Diagnostics {
    let Some(version) = crate::source::glsl_version(text) else {
        return diagnostics;
    };
    if matches!(version.number, 440 | 450 | 460) {
        return diagnostics;
    }
    let hint = if version.es && version.number < 310 {
        "naga reads GLSL 440-460 and halfway lowers GLSL ES 1.00 and GLSL 1.10/1.20; GLSL ES 3.00 (WebGL2) is read by neither yet"
    } else {
        "naga reads GLSL 440-460 and halfway lowers GLSL ES 1.00 and GLSL 1.10/1.20; --via glslang reads GLSL 140 and later and GLSL ES 3.10 and later (with explicit locations)"
    };
    if let Some(first) = diagnostics.0.first_mut() {
        first.notes.push(hint.to_owned());
    }
    diagnostics
}

fn stage_of(source: &Source, options: &FrontOptions) -> Result<Stage, Diagnostic> {
    options
        .stage
        .or_else(|| source.stage_from_extension())
        .ok_or_else(|| {
            Diagnostic::error(
                &source.name,
                "cannot tell the shader stage from the file name",
            )
            .with_note("name the file .vert, .frag or .comp, or pass --stage vert|frag|comp")
        })
}

fn from_lowered(
    source: &Source,
    lowered: legacy::Lowered,
    options: &FrontOptions,
) -> Result<Parsed, Diagnostics> {
    let map = |span: std::ops::Range<usize>| lowered.source_map.original_span(span);
    let (module, lines) = match options.via {
        Via::Naga => (
            front::glsl::parse(&source.name, &lowered.glsl, lowered.stage, &[], &map)?,
            None,
        ),
        Via::Glslang => {
            let (module, lines) = glslang_glsl(source, &lowered.glsl, lowered.stage, options)?;
            (module, Some(lines))
        }
    };
    let stage = lowered.stage;
    finish(
        source,
        Language::LegacyGlsl,
        Some(stage),
        module,
        options,
        Some(lowered),
        lines,
    )
}

/// Validates `module` and gathers what the host needs. For legacy GLSL, `lowered` maps the
/// validator's spans back to the user's file and brings the lowering's interface map. For a
/// module read from glslang's SPIR-V, `lines` takes its spans (SPIR-V offsets) to the lines of
/// the text glslang compiled.
#[allow(clippy::too_many_arguments)]
fn finish(
    source: &Source,
    language: Language,
    stage: Option<Stage>,
    module: naga::Module,
    options: &FrontOptions,
    lowered: Option<legacy::Lowered>,
    lines: Option<front::spirv::lines::Lines>,
) -> Result<Parsed, Diagnostics> {
    // glslang's SPIR-V gives spans in the SPIR-V, not in the user's text.
    let spans_in_text = language != Language::Hlsl && options.via != Via::Glslang;
    let in_compiled_text = |span: std::ops::Range<usize>| match &lines {
        Some(lines) if !spans_in_text => lines.text_span(span),
        _ => Some(span),
    };
    let info = match &lowered {
        Some(l) => valid::validate(&source.name, &module, &|span| {
            in_compiled_text(span).and_then(|s| l.source_map.original_span(s))
        }),
        None if !spans_in_text => valid::validate(&source.name, &module, &|span| {
            lines.as_ref().and_then(|l| l.text_span(span))
        }),
        None => valid::validate(&source.name, &module, &crate::diagnostic::same_span),
    }
    .map_err(|d| match source.text() {
        Ok(text) if d.span.is_none() => place_entry_point(place_built_in(d, text, language), text),
        _ => d,
    })?;
    let (mut interface, lowered, source_map) = match lowered {
        Some(l) => (l.interface, Some(l.glsl), Some(l.source_map)),
        None => (reflect::interface(&module), None, None),
    };
    interface.msl = back::msl::slots::slots(&module);
    let entry = match &options.entry {
        Some(entry) => Some(entry.clone()),
        None => module
            .entry_points
            .iter()
            .filter(|ep| stage.is_none_or(|s| ep.stage == s.to_naga()))
            .map(|ep| ep.name.clone())
            .next()
            .filter(|_| stage.is_some() || module.entry_points.len() == 1),
    };
    Ok(Parsed {
        file: source.name.clone(),
        language,
        stage,
        entry,
        module,
        info,
        interface,
        lowered,
        source_map,
        spans_in_text,
        spirv_lines: lines.filter(|_| !spans_in_text),
    })
}

/// The validator's entry-point interface errors carry no span; "Built-in type for ViewIndex
/// is invalid" is about the place the built-in is declared, found by its name.
fn place_built_in(diag: Diagnostic, text: &str, language: Language) -> Diagnostic {
    let Some(name) = diag
        .message
        .split_once("Built-in type for ")
        .and_then(|(_, rest)| rest.split_whitespace().next())
    else {
        return diag;
    };
    let spelled = match language {
        Language::Wgsl => front::locate::snake_case(name),
        _ => format!("gl_{name}"),
    };
    match front::locate::word(text, &spelled) {
        Some(span) => diag.with_span(span),
        None => diag,
    }
}

/// The validator's other entry-point errors (an input or output type no stage can pass, a
/// missing binding) carry no span either; they are about the entry point's declaration,
/// found as its name before a `(`.
fn place_entry_point(diag: Diagnostic, text: &str) -> Diagnostic {
    let name = diag
        .message
        .split_once("Entry point ")
        .and_then(|(_, rest)| rest.split_whitespace().next());
    let is_word = |c: char| c.is_alphanumeric() || c == '_';
    let declaration = name.and_then(|name| {
        text.match_indices(name)
            .map(|(at, _)| at..at + name.len())
            .find(|span| {
                !text[..span.start].chars().next_back().is_some_and(is_word)
                    && text[span.end..].trim_start().starts_with('(')
            })
    });
    match declaration {
        Some(span) if diag.span.is_none() => diag.with_span(span),
        _ => diag,
    }
}

#[cfg(feature = "glslang")]
fn reference_check(
    source: &Source,
    stage: Stage,
    options: &FrontOptions,
) -> Result<(), Diagnostics> {
    if !options.reference_check {
        return Ok(());
    }
    front::glslang::validate(
        &source.name,
        source.text()?,
        stage,
        &options.defines,
        &options.glslang_isolation,
    )
}

#[cfg(not(feature = "glslang"))]
fn reference_check(
    source: &Source,
    _stage: Stage,
    options: &FrontOptions,
) -> Result<(), Diagnostics> {
    if options.reference_check {
        return Err(no_glslang(source, "the reference check").into());
    }
    Ok(())
}

#[cfg(feature = "glslang")]
fn glslang_glsl(
    source: &Source,
    text: &str,
    stage: Stage,
    options: &FrontOptions,
) -> Result<(naga::Module, front::spirv::lines::Lines), Diagnostics> {
    let (mut module, lines) =
        glslang_module(source, text, stage, front::glslang::Input::Glsl, options)?;
    front::glslang::hlsl::unname_empty_globals(&mut module);
    Ok((module, lines))
}

#[cfg(feature = "glslang")]
fn hlsl(
    source: &Source,
    stage: Stage,
    options: &FrontOptions,
) -> Result<(naga::Module, front::spirv::lines::Lines), Diagnostics> {
    let entry = options.entry.as_deref().ok_or_else(|| {
        Diagnostic::error(&source.name, "HLSL needs an entry point")
            .with_note("pass --entry NAME, e.g. --entry PSMain")
    })?;
    let input = front::glslang::Input::Hlsl { entry };
    let (mut module, lines) = glslang_module(source, source.text()?, stage, input, options)?;
    // glslang puts `u` buffers in the `t` range and every append/consume counter on 0/0.
    front::glslang::buffers::assign_buffer_bindings(&mut module);
    // glslang names HLSL functions and entry-point IO after HLSL's overload mangling.
    front::glslang::hlsl::readable_names(&mut module);
    Ok((module, lines))
}

/// glslang → SPIR-V → naga. The SPIR-V is read in naga's clip space (no y flip): halfway's
/// GLSL already is in it (both GLSL paths must agree), and so is D3D's, for HLSL. glslang
/// writes `OpLine`s, which become the module's lines in `text`.
#[cfg(feature = "glslang")]
fn glslang_module(
    source: &Source,
    text: &str,
    stage: Stage,
    input: front::glslang::Input<'_>,
    options: &FrontOptions,
) -> Result<(naga::Module, front::spirv::lines::Lines), Diagnostics> {
    let words = front::glslang::compile(
        &source.name,
        text,
        stage,
        input,
        &options.defines,
        &options.glslang_isolation,
    )?;
    let (module, lines) = front::spirv::parse_with_lines(
        &source.name,
        &crate::spirv_words::words_to_bytes(&words),
        front::spirv::ClipSpace::Naga,
    )?;
    Ok((module, lines.in_text(text)))
}

#[cfg(not(feature = "glslang"))]
fn glslang_glsl(
    source: &Source,
    _: &str,
    _: Stage,
    _: &FrontOptions,
) -> Result<(naga::Module, front::spirv::lines::Lines), Diagnostics> {
    Err(no_glslang(source, "--via glslang").into())
}

#[cfg(not(feature = "glslang"))]
fn hlsl(
    source: &Source,
    _: Stage,
    _: &FrontOptions,
) -> Result<(naga::Module, front::spirv::lines::Lines), Diagnostics> {
    Err(no_glslang(source, "HLSL input").into())
}

#[cfg(not(feature = "glslang"))]
fn no_glslang(source: &Source, what: &str) -> Diagnostic {
    Diagnostic::error(
        &source.name,
        format!("{what} needs glslang, and halfway was built without the `glslang` feature"),
    )
}
