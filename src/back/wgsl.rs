//! WGSL out. What WGSL cannot hold is refused before writing ([`super::support`]); the text
//! is then parsed and validated again, as every WGSL consumer (wgpu, browsers by the same
//! rules) reads it, so a writer gap that list does not name becomes an error naming naga's
//! complaint instead of a file nobody can load.

use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

/// Writes WGSL, then reads it back with naga: WGSL naga cannot read is an error here, never a file.
pub fn write(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
) -> Result<String, Diagnostic> {
    let text = naga::back::wgsl::write_string(module, info, naga::back::wgsl::WriterFlags::empty())
        .map_err(|e| Diagnostic::error(file, format!("WGSL back end: {}", full_message(&e))))?;
    read_back(file, &text)?;
    Ok(text)
}

/// Parses and validates WGSL that naga wrote, as a consumer would read it.
fn read_back(file: &str, text: &str) -> Result<(), Diagnostic> {
    let invalid = |why: String| {
        Diagnostic::error(
            file,
            format!("naga's WGSL writer wrote WGSL that does not validate: {why}"),
        )
        .with_note("the input uses a construct WGSL (or naga's WGSL writer) cannot express")
    };
    let module = naga::front::wgsl::parse_str(text).map_err(|e| invalid(e.message().to_owned()))?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    )
    .validate(&module)
    .map_err(|e| invalid(full_message(&e.into_inner())))?;
    Ok(())
}
