//! naga's WGSL front end.

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::guard;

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
        }
        for note in error.notes() {
            diag = diag.with_note(note);
        }
        diag.into()
    })
}
