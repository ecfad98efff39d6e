//! The `mediump` variant: a SPIR-V post-pass after naga's SPIR-V writer (`crate::back`) that
//! decorates every float result of the fragment stage's functions `RelaxedPrecision`, as
//! glslang does for `mediump` code. naga's IR has no precision (its GLSL front end drops the
//! canonical shaders' `precision mediump float`), so the decoration can only come after the
//! writer; the words stay otherwise untouched, and a driver may then compute those results
//! in 16 bits or ignore the hint.
//!
//! The pass reads the logical layout of SPIR-V (2.4 of the specification): the float types
//! (`OpTypeFloat 32` and the vectors and matrices of it), then every instruction between
//! `OpFunction` and `OpFunctionEnd` whose result type is one of them; the `OpDecorate`s go
//! where the annotations end, just before the first type declaration.

use crate::spirv_words::{
    OP_DECORATE, OP_FUNCTION, OP_FUNCTION_END, OP_TYPE_FLOAT, OP_TYPE_MATRIX, OP_TYPE_VECTOR,
};
use std::collections::HashSet;

const RELAXED_PRECISION: u32 = 0;
/// `OpTypeVoid` ..= `OpTypeForwardPointer`: the first of these ends the annotations.
const TYPES: std::ops::RangeInclusive<u32> = 19..=39;

/// Why the words are no SPIR-V module the pass can read.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("RelaxedPrecision pass: {0}")]
pub struct Error(pub String);

/// `words` with every 32-bit float result inside a function decorated `RelaxedPrecision`;
/// the second value is how many results were decorated.
pub fn decorate(words: &[u32]) -> Result<(Vec<u32>, usize), Error> {
    let mut floats = HashSet::new();
    let mut relaxed = Vec::new();
    let mut first_type = None;
    let mut in_function = false;
    for i in crate::spirv_words::module_instructions(words).map_err(Error)? {
        let operand = |n: usize| i.word(n);
        if TYPES.contains(&i.opcode) && first_type.is_none() {
            first_type = Some(i.at);
        }
        match i.opcode {
            OP_TYPE_FLOAT if operand(2) == Some(32) => floats.extend(operand(1)),
            OP_TYPE_VECTOR | OP_TYPE_MATRIX if operand(2).is_some_and(|c| floats.contains(&c)) => {
                floats.extend(operand(1))
            }
            OP_FUNCTION => in_function = true,
            OP_FUNCTION_END => in_function = false,
            // An instruction with a result type has it as its first operand and its result
            // id as the second; in a function body no other instruction's first operand is a
            // type.
            _ if in_function
                && i.words.len() >= 3
                && operand(1).is_some_and(|t| floats.contains(&t)) =>
            {
                relaxed.extend(operand(2))
            }
            _ => {}
        }
    }
    let insert = first_type.ok_or_else(|| Error("the module declares no types".into()))?;
    let mut out = Vec::with_capacity(words.len() + 3 * relaxed.len());
    out.extend_from_slice(&words[..insert]);
    for id in &relaxed {
        out.extend([(3 << 16) | OP_DECORATE, *id, RELAXED_PRECISION]);
    }
    out.extend_from_slice(&words[insert..]);
    Ok((out, relaxed.len()))
}
