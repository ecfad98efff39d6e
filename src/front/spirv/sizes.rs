//! Types naga cannot lay out: its SPIR-V reader computes every type's layout and unwraps the
//! result, so a type of 4 GiB or more (an `OpTypeArray` of 2^31 floats, say) or a scalar of
//! a width that is not a power of two (`OpTypeFloat 33`, found by the SPIR-V mutator) is a
//! caught panic without a location. Such a type is refused here first, at its instruction,
//! before naga reads the words.

use std::collections::HashMap;

use crate::diagnostic::Diagnostic;
use crate::spirv_words;
use crate::spirv_words::{
    OP_CONSTANT, OP_TYPE_ARRAY, OP_TYPE_BOOL, OP_TYPE_FLOAT, OP_TYPE_INT, OP_TYPE_MATRIX,
    OP_TYPE_STRUCT, OP_TYPE_VECTOR,
};

/// The first type of `words` whose size is 4 GiB or more, refused at its instruction (a
/// byte range of the `.spv` file). Sizes are lower bounds (no padding), so nothing naga can
/// lay out is refused.
pub fn check(file: &str, words: &[u32]) -> Result<(), Diagnostic> {
    let mut sizes: HashMap<u32, u64> = HashMap::new();
    let mut constants: HashMap<u32, u64> = HashMap::new();
    for instruction in spirv_words::instructions(words).map_while(Result::ok) {
        let w = |n| instruction.word(n);
        let size = |id: Option<u32>| id.and_then(|id| sizes.get(&id).copied());
        let result = match instruction.opcode {
            OP_TYPE_BOOL => Some(4),
            OP_TYPE_INT | OP_TYPE_FLOAT => w(2).map(|bits| u64::from(bits.div_ceil(8))),
            OP_TYPE_VECTOR | OP_TYPE_MATRIX => size(w(2)).zip(w(3)).map(|(s, n)| s * u64::from(n)),
            OP_TYPE_ARRAY => size(w(2))
                .zip(w(3).and_then(|id| constants.get(&id).copied()))
                .map(|(s, n)| s.saturating_mul(n)),
            OP_TYPE_STRUCT => (2..instruction.words.len())
                .map(|n| size(w(n)))
                .sum::<Option<u64>>(),
            OP_CONSTANT => {
                if let (Some(id), Some(value)) = (w(2), w(3)) {
                    constants.insert(id, u64::from(value));
                }
                None
            }
            _ => None,
        };
        let start = instruction.at * 4;
        let span = start..start + instruction.words.len() * 4;
        let scalar = matches!(instruction.opcode, OP_TYPE_INT | OP_TYPE_FLOAT);
        if let Some(bits) = w(2).filter(|bits| scalar && ![8, 16, 32, 64].contains(bits)) {
            return Err(Diagnostic::error(
                file,
                format!("a {bits}-bit scalar type: SPIR-V for Vulkan (and naga) has 8, 16, 32 and 64-bit scalars only"),
            )
            .with_span(span));
        }
        let (Some(id), Some(bytes)) = (w(1), result) else {
            continue;
        };
        if bytes > u64::from(u32::MAX) {
            return Err(Diagnostic::error(
                file,
                format!("a type of {bytes} bytes: naga lays out types of less than 4 GiB only"),
            )
            .with_span(span)
            .with_note(
                "every target's size and offset fields are 32-bit; make the array smaller",
            ));
        }
        sizes.insert(id, bytes);
    }
    Ok(())
}
