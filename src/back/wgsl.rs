//! WGSL out.

use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

pub fn write(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
) -> Result<String, Diagnostic> {
    naga::back::wgsl::write_string(module, info, naga::back::wgsl::WriterFlags::empty())
        .map_err(|e| Diagnostic::error(file, format!("WGSL back end: {}", full_message(&e))))
}
