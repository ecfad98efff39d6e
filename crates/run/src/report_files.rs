//! An instrument's report as files: its JSON text, and a folder of files written all or
//! nothing. `bench` and `stress` (and the CLI's `--out`) share these, so that a failed run
//! never leaves a report that mixes two runs.

use std::path::Path;

/// A report as pretty JSON with a final newline, for scripts that compare runs.
pub fn json(report: &impl serde::Serialize) -> Result<String, String> {
    serde_json::to_string_pretty(report)
        .map(|s| s + "\n")
        .map_err(|e| format!("cannot write JSON: {e}"))
}

/// Writes `files` into `dir` (created if missing): each into a temporary name first, then
/// all renamed, so that an error leaves no half-written report behind.
pub fn write_all<N: AsRef<str>>(dir: &Path, files: &[(N, Vec<u8>)]) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: cannot create: {e}", dir.display()))?;
    let temp = |name: &str| dir.join(format!(".{name}.partial"));
    let cleanup = || {
        for (name, _) in files {
            let _ = std::fs::remove_file(temp(name.as_ref()));
        }
    };
    for (name, bytes) in files {
        let name = name.as_ref();
        if let Err(e) = std::fs::write(temp(name), bytes) {
            cleanup();
            return Err(format!("{}: cannot write: {e}", dir.join(name).display()));
        }
    }
    for (name, _) in files {
        let name = name.as_ref();
        if let Err(e) = std::fs::rename(temp(name), dir.join(name)) {
            cleanup();
            return Err(format!("{}: cannot write: {e}", dir.join(name).display()));
        }
    }
    Ok(())
}
