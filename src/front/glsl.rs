//! naga's GLSL front end: Vulkan-flavoured GLSL 440–460 (and the legacy lowering's output).

use naga::FastHashMap;

use crate::diagnostic::{Diagnostic, Diagnostics, SpanMap};
use crate::front::macros::{Expansion, Stop};
use crate::front::{check_define, locate};
use crate::guard;
use crate::source::Stage;

/// Parses `text` (GLSL 450-style) as one `stage`. Spans in errors go through `map_span`.
pub fn parse(
    file: &str,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
    map_span: SpanMap<'_>,
) -> Result<naga::Module, Diagnostics> {
    guard::check_nesting(file, text)?;
    for (name, value) in defines {
        check_define(file, name, value)?;
    }
    check_expanded_nesting(file, text, defines)?;
    let options = naga::front::glsl::Options {
        stage: stage.to_naga(),
        defines: defines.iter().cloned().collect::<FastHashMap<_, _>>(),
    };
    let run =
        |text: &str| guard::catch(|| naga::front::glsl::Frontend::default().parse(&options, text));
    let result = match run(text) {
        Ok(result) => result,
        // A panic inside naga: find the token that triggers it.
        Err(panic) => {
            let span = locate::by_shortest_prefix(text, |prefix| run(prefix).is_err());
            return Err(match span.and_then(map_span) {
                Some(span) => Diagnostic::error(file, "naga's GLSL front end cannot read the code here")
                    .with_span(span)
                    .with_label("naga fails at this token")
                    .with_note(format!("naga stopped with a panic: {panic}"))
                    .with_note("the input was rejected instead of crashing; rewriting this declaration or expression usually avoids it"),
                None => Diagnostic::error(file, format!("naga's GLSL front end failed on this input (internal error: {panic})")),
            }
            .into());
        }
    };
    result.map_err(|errors| {
        Diagnostics(
            errors
                .errors
                .iter()
                .map(|e| {
                    let diag = Diagnostic::error(file, e.kind.to_string());
                    let span = e.meta.to_range().or_else(|| {
                        // naga's lexer errors carry no span: find the token that gives the
                        // same error in the shortest prefix.
                        let kind = e.kind.to_string();
                        locate::by_shortest_prefix(text, |prefix| {
                            matches!(run(prefix), Ok(Err(errors)) if errors.errors.iter().any(|e| e.meta.to_range().is_none() && e.kind.to_string() == kind))
                        })
                    });
                    match span.and_then(map_span) {
                        Some(span) => diag.with_span(span),
                        None => diag,
                    }
                })
                .collect(),
        )
    })
}

/// naga expands macros before it parses, and a `#define` can hide any depth
/// (`#define X while (false)` used 5,000 times): a text with one is checked again after
/// expansion by pp-rs, the preprocessor naga uses, under the expansion budget of
/// `front::macros` (which refuses macro bombs at their use). The error points at the token's origin
/// (for an expanded token, the macro's body). Preprocessor errors are left to naga to report,
/// after the whole text is counted: naga parses on past them.
/// glslang's inputs (HLSL, `--via glslang`) are checked with it too: HLSL's preprocessor
/// expands the same C-like macros, and glslang writes SPIR-V as deep as the expansion.
pub(crate) fn check_expanded_nesting(
    file: &str,
    text: &str,
    defines: &[(String, String)],
) -> Result<(), Diagnostic> {
    use pp_rs::token::TokenValue;
    if !text.contains("#define") && defines.is_empty() {
        return Ok(());
    }
    let Ok(pp) = Expansion::new(file, text, defines) else {
        return Ok(());
    };
    let mut expanded = String::new();
    let mut origins: Vec<(usize, std::ops::Range<usize>)> = Vec::new();
    for item in pp {
        let token = match item {
            Ok(token) => token,
            Err(Stop::Budget(diag)) => return Err(diag),
            // naga reports it, and reads on past it: so does the count.
            Err(Stop::Preprocessor(..)) => continue,
        };
        let piece = match &token.value {
            TokenValue::Ident(name) => name.as_str(),
            TokenValue::Integer(_) | TokenValue::Float(_) => "0",
            TokenValue::Punct(p) => crate::front::legacy::tokens::punct_str(*p),
            _ => continue,
        };
        let start = crate::diagnostic::floor_char_boundary(text, token.location.start as usize);
        let end = crate::diagnostic::floor_char_boundary(text, token.location.end as usize);
        origins.push((expanded.len(), start..end.max(start)));
        expanded.push_str(piece);
        expanded.push(' ');
    }
    guard::check_nesting(file, &expanded).map_err(|mut diag| {
        let at = diag.span.as_ref().map_or(0, |s| s.start);
        let i = origins.partition_point(|(offset, _)| *offset <= at);
        diag.span = i.checked_sub(1).map(|i| origins[i].1.clone());
        diag.with_note("counted after macro expansion: the place is where the token came from")
    })
}
