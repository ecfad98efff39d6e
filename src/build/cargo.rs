//! The build-script protocol: what cargo reads from a build script's standard output.

use std::path::PathBuf;

/// `cargo::rerun-if-changed` for every watched file and folder.
pub(super) fn rerun_lines(watch: &[PathBuf]) -> String {
    watch
        .iter()
        .map(|path| format!("cargo::rerun-if-changed={}\n", path.display()))
        .collect()
}

/// Rendered diagnostics as `cargo::error=` lines: cargo takes one line per instruction, shows
/// them all and fails the build. Blank lines are left out.
pub(super) fn error_lines(errors: &[String]) -> String {
    errors
        .iter()
        .flat_map(|e| e.lines())
        .filter(|line| !line.trim().is_empty())
        .map(|line| format!("cargo::error={line}\n"))
        .collect()
}
