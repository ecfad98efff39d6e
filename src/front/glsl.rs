//! naga's GLSL front end: Vulkan-flavoured GLSL 440–460 (and the legacy lowering's output).

use naga::FastHashMap;

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::front::{check_define, locate, SpanMap};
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
