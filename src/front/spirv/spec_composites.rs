//! Composites of spec constants, made function-local. glslang writes an expression of
//! `layout(constant_id)` constants (`vec4(K)`) as `OpSpecConstantComposite`; naga's SPIR-V
//! reader makes it a module constant initialised by overrides, which its validator rejects
//! ("Initializer must be a const-expression"): a naga module, like WGSL, holds no composite
//! override. Each such composite whose every use is inside functions becomes an
//! `OpCompositeConstruct` at the top of each function that uses it: the same value, computed
//! where it is used, which naga reads as an expression of the overrides (and `write` then
//! gives the overrides their defaults, or WGSL keeps them).
//!
//! Ids are told from literals by the instruction's opcode. A use in an instruction this file
//! does not know leaves the composite as it is, and naga's error stands.

use std::collections::HashMap;

use crate::spirv_words;
use crate::spirv_words::{
    OP_COMPOSITE_CONSTRUCT, OP_FUNCTION, OP_FUNCTION_END, OP_FUNCTION_PARAMETER, OP_LABEL,
    OP_SPEC_CONSTANT_COMPOSITE, OP_VARIABLE,
};

/// Debug and annotation instructions name an id without using its value.
const NAMING: [u32; 4] = [5, 6, 71, 72];

/// Which operand words (by index in the instruction, 1 the first operand) of `opcode` are
/// ids, or `None` for an opcode this file does not know.
fn id_words(opcode: u32, count: usize) -> Option<Vec<usize>> {
    let from = |first: usize| (first..count).collect();
    Some(match opcode {
        // OpStore: pointer, object, then memory-access literals.
        62 => vec![1, 2],
        // OpReturnValue.
        254 => vec![1],
        // OpCompositeExtract: the composite, then literal indices.
        81 => vec![3],
        // OpVectorShuffle: two vectors, then literal components.
        79 => vec![3, 4],
        // OpExtInst: the set, a literal instruction number, then ids.
        12 => std::iter::once(3).chain(5..count).collect(),
        // OpFunctionCall, OpAccessChain and OpInBoundsAccessChain, OpCompositeConstruct,
        // conversions, arithmetic, the vector and matrix products, OpDot, OpSelect and the
        // comparisons: every operand after the result is an id.
        57 | 65 | 66 | 80 | 109..=124 | 126..=148 | 169..=191 => from(3),
        _ => return None,
    })
}

/// `words` (a module, its `OpLine`s taken out) with the composites of spec constants that
/// only functions use made function-local; `words` unchanged where there are none.
pub fn localised(words: Vec<u32>) -> Vec<u32> {
    let Ok(instructions) = spirv_words::module_instructions(&words) else {
        return words;
    };
    let spans: Vec<(usize, usize, u32)> = (instructions.iter())
        .map(|i| (i.at, i.words.len(), i.opcode))
        .collect();
    let composites: Vec<(usize, usize)> = (spans.iter())
        .filter(|(_, count, opcode)| *opcode == OP_SPEC_CONSTANT_COMPOSITE && *count >= 3)
        .map(|&(at, count, _)| (at, count))
        .collect();
    if composites.is_empty() {
        return words;
    }
    let ids: Vec<u32> = composites.iter().map(|&(at, _)| words[at + 2]).collect();
    let first_function = (spans.iter())
        .position(|s| s.2 == OP_FUNCTION)
        .unwrap_or(spans.len());
    // A use outside functions (another global's operand) keeps every composite in place.
    let global_use = spans[..first_function].iter().any(|&(at, count, opcode)| {
        opcode != OP_SPEC_CONSTANT_COMPOSITE
            && !NAMING.contains(&opcode)
            && words[at + 1..at + count].iter().any(|w| ids.contains(w))
    });
    if global_use {
        return words;
    }
    let mut bound = words[3];
    let mut out: Vec<u32> = Vec::with_capacity(words.len());
    out.extend_from_slice(&words[..spirv_words::HEADER_WORDS]);
    let mut function: Vec<(usize, usize, u32)> = Vec::new();
    for &(at, count, opcode) in &spans {
        if composites.iter().any(|&(c, _)| c == at) {
            continue;
        }
        if opcode == OP_FUNCTION || !function.is_empty() {
            function.push((at, count, opcode));
            if opcode == OP_FUNCTION_END {
                match localise_function(&words, &function, &composites, &mut bound) {
                    Some(rewritten) => out.extend(rewritten),
                    None => return words,
                }
                function.clear();
            }
            continue;
        }
        out.extend_from_slice(&words[at..at + count]);
    }
    // A function left open is malformed: naga says so about the words as they were.
    if !function.is_empty() {
        return words;
    }
    out[3] = bound;
    out
}

/// One function's words with each composite it uses built at its top under a new id (from
/// `bound`, which grows), and its uses renamed; `None` where a use is in an instruction
/// whose ids this file cannot tell.
fn localise_function(
    words: &[u32],
    function: &[(usize, usize, u32)],
    composites: &[(usize, usize)],
    bound: &mut u32,
) -> Option<Vec<u32>> {
    let ids: Vec<u32> = composites.iter().map(|&(at, _)| words[at + 2]).collect();
    let mut used = vec![false; ids.len()];
    for &(at, count, opcode) in function {
        let uses = |w: &u32| ids.contains(w);
        if !words[at + 1..at + count].iter().any(uses) {
            continue;
        }
        let positions = id_words(opcode, count)?;
        for (k, id) in ids.iter().enumerate() {
            used[k] |= positions.iter().any(|&p| words[at + p] == *id);
        }
        // An id in a literal's place is a coincidence this file cannot rule out.
        if (1..count).any(|p| !positions.contains(&p) && uses(&words[at + p])) {
            return None;
        }
    }
    // A composite built from another needs that one here too.
    for k in (0..ids.len()).rev() {
        if used[k] {
            let (at, count) = composites[k];
            for (j, id) in ids.iter().enumerate() {
                used[j] |= words[at + 3..at + count].contains(id);
            }
        }
    }
    let mut renamed: HashMap<u32, u32> = HashMap::new();
    let mut built = Vec::new();
    for (k, &(at, count)) in composites.iter().enumerate().filter(|(k, _)| used[*k]) {
        let local = *bound;
        *bound += 1;
        renamed.insert(ids[k], local);
        built.push(((count as u32) << 16) | OP_COMPOSITE_CONSTRUCT);
        built.extend([words[at + 1], local]);
        built.extend((words[at + 3..at + count].iter()).map(|w| *renamed.get(w).unwrap_or(w)));
    }
    let mut out = Vec::new();
    let mut placed = renamed.is_empty();
    for &(at, count, opcode) in function {
        // The top of the function: after its parameters, its first label and its variables
        // (which SPIR-V requires first in the first block).
        let preamble = matches!(opcode, OP_FUNCTION | OP_FUNCTION_PARAMETER | OP_LABEL)
            || (opcode == OP_VARIABLE && !placed);
        if !placed && !preamble {
            out.extend_from_slice(&built);
            placed = true;
        }
        let positions = id_words(opcode, count).unwrap_or_default();
        out.extend(
            (at..at + count).map(|w| match positions.contains(&(w - at)) {
                true => *renamed.get(&words[w]).unwrap_or(&words[w]),
                false => words[w],
            }),
        );
    }
    Some(out)
}
