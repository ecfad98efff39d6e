//! WGSL out. The module is checked for textures WGSL lacks before writing and the text is
//! validated again after ([`super::wgsl_gaps`]): an invalid file is never returned.

use crate::back::wgsl_gaps;
use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

/// Writes WGSL, then reads it back with naga: WGSL naga cannot read is an error here, never a file.
pub fn write(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
) -> Result<String, Diagnostic> {
    wgsl_gaps::check_module(file, module)?;
    let text = naga::back::wgsl::write_string(module, info, naga::back::wgsl::WriterFlags::empty())
        .map_err(|e| Diagnostic::error(file, format!("WGSL back end: {}", full_message(&e))))?;
    wgsl_gaps::check_text(file, &text)?;
    Ok(text)
}
