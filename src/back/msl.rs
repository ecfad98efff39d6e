//! Metal Shading Language out.

use naga::back::msl;

use crate::back::MslVersion;
use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

/// Writes MSL for `entry` (`None`: every entry point).
pub fn write(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    version: MslVersion,
    entry: Option<&naga::EntryPoint>,
) -> Result<String, Diagnostic> {
    let options = msl::Options {
        lang_version: (version.0, version.1),
        ..msl::Options::default()
    };
    let pipeline = msl::PipelineOptions {
        entry_point: entry.map(|ep| (ep.stage, ep.name.clone())),
        ..msl::PipelineOptions::default()
    };
    msl::write_string(module, info, &options, &pipeline)
        .map(|(text, _)| text)
        .map_err(|e| Diagnostic::error(file, format!("MSL back end: {}", full_message(&e))))
}
