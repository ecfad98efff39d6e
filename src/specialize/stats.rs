//! What a module costs, counted the same way before and after specialisation: SPIR-V
//! instructions, naga expressions and statements, uniform-block bytes, varyings, attributes.

use std::process::Command;

use serde::Serialize;

use crate::back::{self, Output, Target};
use crate::diagnostic::Diagnostics;
use crate::parsed::Parsed;
use crate::spirv_words;

/// The sizes of one module.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Counts {
    /// Instructions of halfway's SPIR-V for the module; `None` where it cannot be written as
    /// it is (a generic module with `override`s: naga's SPIR-V writer needs their values).
    pub spirv_instructions: Option<usize>,
    /// Expressions in every function and entry point.
    pub expressions: usize,
    /// Statements (Emit included), nested ones counted.
    pub statements: usize,
    /// Bytes of every uniform block the host must upload.
    pub uniform_bytes: u32,
    /// Vertex outputs or fragment inputs with a location.
    pub varyings: usize,
    /// Vertex inputs.
    pub attributes: usize,
}

/// The instruction count of a SPIR-V module (a malformed instruction, which ends what can be
/// read, counted as one).
pub fn spirv_instructions(words: &[u32]) -> usize {
    spirv_words::instructions(words).count()
}

/// The instruction count of `words` after `spirv-opt -O` (spirv-tools).
pub fn optimized_instructions(words: &[u32]) -> Result<usize, String> {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let dir = std::env::temp_dir().join(format!(
        "halfway-spirv-opt-{}-{}",
        std::process::id(),
        NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
    ));
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot make {}: {e}", dir.display()))?;
    let count = optimize_in(&dir, words);
    // The folder is ours alone; a failure to remove it loses nothing.
    let _ = std::fs::remove_dir_all(&dir);
    count
}

fn optimize_in(dir: &std::path::Path, words: &[u32]) -> Result<usize, String> {
    let (input, output) = (dir.join("in.spv"), dir.join("out.spv"));
    std::fs::write(&input, spirv_words::words_to_bytes(words))
        .map_err(|e| format!("cannot write {}: {e}", input.display()))?;
    let status = Command::new("spirv-opt")
        .arg("-O")
        .arg(&input)
        .arg("-o")
        .arg(&output)
        .status()
        .map_err(|e| format!("cannot run spirv-opt ({e}): apt-get install spirv-tools"))?;
    if !status.success() {
        return Err(format!("spirv-opt -O failed ({status})"));
    }
    let bytes =
        std::fs::read(&output).map_err(|e| format!("cannot read {}: {e}", output.display()))?;
    Ok(spirv_instructions(&spirv_words::bytes_to_words(&bytes)))
}

/// Counts `parsed`.
pub fn counts(parsed: &Parsed) -> Result<Counts, Diagnostics> {
    let words = match back::write(parsed, Target::SpirV) {
        Ok(Output::SpirV(words)) => Some(words),
        Ok(Output::Text(_)) => None,
        Err(_) if !parsed.module().overrides.is_empty() => None,
        Err(e) => return Err(e),
    };
    let module = parsed.module();
    let (mut expressions, mut statements) = (0, 0);
    for f in crate::walk::functions(module) {
        expressions += f.expressions.len();
        crate::walk::each_statement(&f.body, &mut |_| statements += 1);
    }
    let reflected = crate::reflect::interface(module);
    let vertex = module
        .entry_points
        .iter()
        .any(|ep| ep.stage == naga::ShaderStage::Vertex);
    Ok(Counts {
        spirv_instructions: words.as_deref().map(spirv_instructions),
        expressions,
        statements,
        uniform_bytes: parsed
            .interface()
            .uniform_blocks
            .iter()
            .map(|b| b.size)
            .sum(),
        varyings: reflected.varyings.len(),
        attributes: if vertex {
            reflected.attributes.len()
        } else {
            0
        },
    })
}
