//! What a module costs, counted the same way before and after specialisation: SPIR-V
//! instructions, naga expressions and statements, uniform-block bytes, varyings, attributes.

use serde::Serialize;

use crate::diagnostic::Diagnostics;
use crate::translate::{self, Output, Parsed, Target};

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

/// The instruction count of a SPIR-V module (each instruction's first word holds its length).
pub fn spirv_instructions(words: &[u32]) -> usize {
    let mut count = 0;
    let mut at = 5;
    while at < words.len() {
        let len = (words[at] >> 16) as usize;
        count += 1;
        at += len.max(1);
    }
    count
}

/// Counts `parsed`.
pub fn counts(parsed: &Parsed) -> Result<Counts, Diagnostics> {
    let words = match translate::write(parsed, Target::SpirV) {
        Ok(Output::SpirV(words)) => Some(words),
        Ok(Output::Text(_)) => None,
        Err(_) if !parsed.module.overrides.is_empty() => None,
        Err(e) => return Err(e),
    };
    let module = &parsed.module;
    let functions = module
        .functions
        .iter()
        .map(|(_, f)| f)
        .chain(module.entry_points.iter().map(|ep| &ep.function));
    let (mut expressions, mut statements) = (0, 0);
    for f in functions {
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
        uniform_bytes: parsed.interface.uniform_blocks.iter().map(|b| b.size).sum(),
        varyings: reflected.varyings.len(),
        attributes: if vertex {
            reflected.attributes.len()
        } else {
            0
        },
    })
}
