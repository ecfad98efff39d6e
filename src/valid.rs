//! naga's validator: every module passes it before any back end runs, since the back ends
//! assume a valid module and need the `ModuleInfo` it computes.

use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

use crate::diagnostic::Diagnostic;
use crate::guard;

/// Validates `module`. `map_span` turns a span in the text naga parsed into a span in the
/// user's file (identity for most inputs; the legacy lowering's source map for legacy GLSL).
pub fn validate(
    file: &str,
    module: &naga::Module,
    map_span: &(dyn Fn(std::ops::Range<usize>) -> Option<std::ops::Range<usize>> + Sync),
) -> Result<ModuleInfo, Diagnostic> {
    let result = guard::isolate(file, "naga's validator", || {
        Validator::new(ValidationFlags::all(), Capabilities::all()).validate(module)
    })?;
    result.map_err(|error| {
        let mut diag = Diagnostic::error(
            file,
            format!("invalid shader: {}", full_message(error.as_inner())),
        );
        // naga lists spans outermost first (the function, then the expression): point at the
        // innermost one that maps into the user's file.
        let spans: Vec<_> = error
            .spans()
            .filter_map(|(span, label)| Some((map_span(span.to_range()?)?, label)))
            .collect();
        if let Some((span, label)) = spans.last() {
            diag = diag.with_span(span.clone()).with_label(label.as_str());
        }
        diag
    })
}

/// An error's message followed by its sources' messages: naga nests the useful part.
pub fn full_message(error: &dyn std::error::Error) -> String {
    let mut message = error.to_string();
    let mut source = error.source();
    while let Some(inner) = source {
        let text = inner.to_string();
        if !message.contains(&text) {
            message.push_str(": ");
            message.push_str(&text);
        }
        source = inner.source();
    }
    message
}
