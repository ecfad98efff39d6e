//! naga's WGSL front end.

use std::ops::Range;

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::front::locate;
use crate::guard;

/// Reads WGSL with naga (guarded), with errors located in `text`.
pub fn parse(file: &str, text: &str) -> Result<naga::Module, Diagnostics> {
    guard::check_nesting(file, text)?;
    let result = guard::isolate(file, "naga's WGSL front end", || {
        naga::front::wgsl::parse_str(text)
    })?;
    result.map_err(|error| {
        let mut diag = Diagnostic::error(file, error.message().to_owned());
        if let Some((span, label)) = error
            .labels()
            .find_map(|(span, label)| Some((span.to_range()?, label)))
        {
            diag = diag.with_span(span).with_label(label);
        } else if let Some(span) = unlabelled(text, error.message()) {
            diag = diag.with_span(span);
        }
        for note in error.notes() {
            diag = diag.with_note(note);
        }
        diag.into()
    })
}

/// Where an error naga gave without a span is: the token its message names, else the
/// shortest prefix of the text that fails with the same message.
fn unlabelled(text: &str, message: &str) -> Option<Range<usize>> {
    if let Some(index) = message
        .strip_prefix("Index ")
        .and_then(|rest| rest.split_once(' '))
        .map(|(index, _)| index)
    {
        return locate::number(text, index);
    }
    if message.starts_with("type is too large") {
        return locate::largest_integer(text);
    }
    if message.starts_with("internal WGSL front end error") {
        if let Some(span) = resource_attribute_without_var(text) {
            return Some(span);
        }
    }
    locate::by_shortest_prefix(text, |prefix| {
        guard::catch(|| naga::front::wgsl::parse_str(prefix))
            .is_ok_and(|r| r.is_err_and(|e| e.message() == message))
    })
}

/// The first `@group`/`@binding` attribute that is not on a `var` (naga's "we had the
/// attribute but no var?").
fn resource_attribute_without_var(text: &str) -> Option<Range<usize>> {
    let attribute = |at: usize| {
        ["@group", "@binding"]
            .iter()
            .find(|a| text[at..].starts_with(*a))
            .map(|a| at..at + a.len())
    };
    text.match_indices('@').find_map(|(at, _)| {
        let span = attribute(at)?;
        // Skip this and the following attributes with their arguments.
        let mut rest = &text[at..];
        loop {
            rest = rest.trim_start();
            let Some(after) = rest.strip_prefix('@') else {
                break;
            };
            let name_end = after
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(after.len());
            rest = after[name_end..].trim_start();
            if let Some(args) = rest.strip_prefix('(') {
                rest = &args[args.find(')')? + 1..];
            }
        }
        (!rest.starts_with("var")).then_some(span)
    })
}
