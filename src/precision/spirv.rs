//! Whether SPIR-V words declare a capability: the Vulkan runner asks it of a shader (does it
//! declare `Float16`, so the device must have the feature?), on the crate's one instruction
//! reader, [`crate::spirv_words`].

use crate::spirv_words::OP_CAPABILITY;

/// `OpCapability Float16`: what a module with f16 arithmetic declares.
pub const FLOAT16: u32 = 9;

/// Whether `words` declare `OpCapability capability` (false for words that are no module).
pub fn declares(words: &[u32], capability: u32) -> bool {
    crate::spirv_words::module_instructions(words).is_ok_and(|all| {
        all.iter()
            .any(|i| i.opcode == OP_CAPABILITY && i.word(1) == Some(capability))
    })
}
