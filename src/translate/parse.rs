//! The front half: a [`Source`] through its front end to a validated module ([`parse`],
//! [`parse_pair`]). Which front end reads it follows from the language and [`FrontOptions`];
//! glslang's front end is `front::glslang`, a stub that refuses every request when the
//! `glslang` feature is off.

use super::options::{FrontOptions, Via};
use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::front::{self, legacy};
use crate::parsed::{Parsed, Unvalidated};
use crate::source::{Language, Source, Stage};
use crate::{back, guard, reflect};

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

/// Runs one pipeline step under one guard ([`guard::isolate`]): the naga calls inside it then
/// find the large stack already there and run in place.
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
                    let (module, lines) = front::glslang::read_glsl(
                        &source.name,
                        text,
                        stage,
                        &options.defines,
                        &options.glslang_isolation,
                    )?;
                    (module, Some(lines))
                }
            };
            finish(source, language, Some(stage), module, options, None, lines)
        }
        Language::Hlsl => {
            let stage = stage_of(source, options)?;
            let (module, lines) = front::glslang::read_hlsl(
                source,
                stage,
                options.entry.as_deref(),
                &options.defines,
                &options.glslang_isolation,
            )?;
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

/// naga reads GLSL 440–460 only; a user with another `#version` should hear what does read it.
fn with_version_hint(mut diagnostics: Diagnostics, text: &str) -> Diagnostics {
    let Some(version) = crate::source::VersionDirective::find(text) else {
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
            let (module, lines) = front::glslang::read_glsl(
                &source.name,
                &lowered.glsl,
                lowered.stage,
                &options.defines,
                &options.glslang_isolation,
            )
            // glslang read the lowered text: its places go back to the user's file.
            .map_err(|errors| {
                Diagnostics(
                    errors
                        .0
                        .into_iter()
                        .map(|mut d| {
                            d.span = d.span.and_then(map);
                            d
                        })
                        .collect(),
                )
            })?;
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
fn finish(
    source: &Source,
    language: Language,
    stage: Option<Stage>,
    module: naga::Module,
    options: &FrontOptions,
    lowered: Option<legacy::Lowered>,
    spirv_lines: Option<front::spirv::lines::Lines>,
) -> Result<Parsed, Diagnostics> {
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
    let from_lowering = lowered.is_some();
    let (interface, lowered, source_map) = match lowered {
        Some(l) => (l.interface, Some(l.glsl), Some(l.source_map)),
        None => (Default::default(), None, None),
    };
    let unvalidated = Unvalidated {
        file: source.name.clone(),
        language,
        stage,
        entry,
        module,
        interface,
        lowered,
        source_map,
        spirv_lines,
    };
    let parsed = unvalidated
        .validate_then(|module, interface| {
            if !from_lowering {
                *interface = reflect::interface(module);
            }
            interface.msl = back::msl_slots(module);
        })
        .map_err(|d| match source.text() {
            Ok(text) if d.span.is_none() => {
                let d = place_entry_point(place_built_in(d, text, language), text);
                place_type_field(place_infinite_literal(d, text), text)
            }
            _ => d,
        })?;
    Ok(parsed)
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

/// glslang folds `1.0/0.0` into an infinite constant (it accepts the division), which naga's
/// IR cannot hold and its validator refuses without a span: the place is the division.
fn place_infinite_literal(diag: Diagnostic, text: &str) -> Diagnostic {
    if diag.span.is_some() || !diag.message.contains("Float literal is infinite") {
        return diag;
    }
    match front::locate::division_by_zero(text) {
        Some(span) => diag
            .with_span(span)
            .with_label("an infinite value")
            .with_note("the constant is infinite: no target's literals can spell infinity, so compute it at run time or use a large finite value"),
        None => diag,
    }
}

/// naga's GLSL front end gives types no span, so the validator's type errors (`Type [2] 'B'
/// is invalid: Field 'a' can't be dynamically-sized`: two runtime-sized arrays in a block)
/// have none: the place is the field named in the message, in the first declaration of the
/// type's name, else that name.
fn place_type_field(diag: Diagnostic, text: &str) -> Diagnostic {
    let quoted = |s: &str| -> Option<String> {
        let (_, rest) = s.split_once('\'')?;
        Some(rest.split_once('\'')?.0.to_owned())
    };
    let Some(ty) = diag
        .message
        .split_once("Type [")
        .and_then(|(_, rest)| rest.split_once("] ").map(|(_, r)| r))
        .filter(|rest| rest.starts_with('\''))
        .and_then(quoted)
    else {
        return diag;
    };
    let Some(ty_span) = front::locate::word(text, &ty) else {
        return diag;
    };
    let field = diag
        .message
        .split_once("Field ")
        .and_then(|(_, rest)| quoted(rest));
    let field_span = field.and_then(|f| {
        front::locate::word(&text[ty_span.end..], &f)
            .map(|s| ty_span.end + s.start..ty_span.end + s.end)
    });
    match (diag.span.is_none(), field_span) {
        (true, Some(span)) => diag.with_span(span),
        (true, None) => diag.with_span(ty_span),
        _ => diag,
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

/// glslang's check of a GLSL source in its own dialect, when asked for (`--reference`).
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
