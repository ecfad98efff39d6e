//! naga's GLSL front end: Vulkan-flavoured GLSL 440–460 (and the legacy lowering's output).

use naga::FastHashMap;

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::front::SpanMap;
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

/// naga's GLSL lexer panics on some define values (upstream issue 5445): accept only what a
/// `#define NAME VALUE` line could hold.
pub fn check_define(file: &str, name: &str, value: &str) -> Result<(), Diagnostic> {
    let name_ok = name
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !name_ok {
        return Err(Diagnostic::error(
            file,
            format!(
                "invalid -D name `{}`: expected an identifier",
                name.escape_debug()
            ),
        ));
    }
    let value_ok = value.chars().all(|c| {
        c.is_ascii_alphanumeric() || c == '_' || c == ' ' || "+-*/%().,<>=!&|^~?:[]".contains(c)
    });
    if !value_ok {
        return Err(Diagnostic::error(
            file,
            format!(
                "invalid -D value `{}` for `{name}`: only identifiers, numbers and operators are allowed",
                value.escape_debug()
            ),
        ));
    }
    Ok(())
}
