//! naga's GLSL front end: Vulkan-flavoured GLSL 440–460 (and the legacy lowering's output).

use naga::FastHashMap;

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::front::{check_define, SpanMap};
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
    let result = guard::isolate(file, "naga's GLSL front end", || {
        naga::front::glsl::Frontend::default().parse(&options, text)
    })?;
    result.map_err(|errors| {
        Diagnostics(
            errors
                .errors
                .iter()
                .map(|e| {
                    let diag = Diagnostic::error(file, e.kind.to_string());
                    match e.meta.to_range().and_then(map_span) {
                        Some(span) => diag.with_span(span),
                        None => diag,
                    }
                })
                .collect(),
        )
    })
}
