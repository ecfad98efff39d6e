//! SPIR-V as words, and the instructions they hold: the one reader for every pass and check
//! that reads SPIR-V itself rather than through naga (the `RelaxedPrecision` pass, the
//! capability check, the `OpLine` map of the SPIR-V front end, the instruction counts of the
//! specialisation statistics), and the conversion to and from the little-endian bytes of a
//! `.spv` file.
//!
//! The layout is section 2.3 of the SPIR-V specification: a 5-word header (the magic number
//! first), then instructions, each one's first word holding its word count (high half) and
//! opcode (low half).

/// The opcodes halfway's SPIR-V passes read, from the `spirv` crate's table of the
/// specification (one place, not a number per file).
pub(crate) const OP_CAPABILITY: u32 = spirv::Op::Capability as u32;
pub(crate) const OP_COMPOSITE_CONSTRUCT: u32 = spirv::Op::CompositeConstruct as u32;
pub(crate) const OP_CONSTANT: u32 = spirv::Op::Constant as u32;
pub(crate) const OP_CONSTANT_COMPOSITE: u32 = spirv::Op::ConstantComposite as u32;
pub(crate) const OP_DECORATE: u32 = spirv::Op::Decorate as u32;
pub(crate) const OP_FUNCTION: u32 = spirv::Op::Function as u32;
pub(crate) const OP_FUNCTION_END: u32 = spirv::Op::FunctionEnd as u32;
pub(crate) const OP_FUNCTION_PARAMETER: u32 = spirv::Op::FunctionParameter as u32;
pub(crate) const OP_LABEL: u32 = spirv::Op::Label as u32;
pub(crate) const OP_LINE: u32 = spirv::Op::Line as u32;
pub(crate) const OP_NO_LINE: u32 = spirv::Op::NoLine as u32;
pub(crate) const OP_SOURCE: u32 = spirv::Op::Source as u32;
pub(crate) const OP_SPEC_CONSTANT: u32 = spirv::Op::SpecConstant as u32;
pub(crate) const OP_SPEC_CONSTANT_COMPOSITE: u32 = spirv::Op::SpecConstantComposite as u32;
pub(crate) const OP_TYPE_ARRAY: u32 = spirv::Op::TypeArray as u32;
pub(crate) const OP_TYPE_BOOL: u32 = spirv::Op::TypeBool as u32;
pub(crate) const OP_TYPE_FLOAT: u32 = spirv::Op::TypeFloat as u32;
pub(crate) const OP_TYPE_INT: u32 = spirv::Op::TypeInt as u32;
pub(crate) const OP_TYPE_MATRIX: u32 = spirv::Op::TypeMatrix as u32;
pub(crate) const OP_TYPE_STRUCT: u32 = spirv::Op::TypeStruct as u32;
pub(crate) const OP_TYPE_VECTOR: u32 = spirv::Op::TypeVector as u32;
pub(crate) const OP_VARIABLE: u32 = spirv::Op::Variable as u32;

/// The first word of every SPIR-V module.
pub const MAGIC: u32 = 0x0723_0203;

/// The words of the header, before the first instruction.
pub const HEADER_WORDS: usize = 5;

/// One instruction: its offset in words, opcode and every word (the first included).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Instruction<'a> {
    /// Where the instruction starts, in words from the module's first (the header's) word.
    pub at: usize,
    /// The low half of its first word.
    pub opcode: u32,
    /// All of its words, the opcode word first.
    pub words: &'a [u32],
}

impl Instruction<'_> {
    /// Its word `n` (0 is the opcode word, 1 the first operand), if it has so many.
    pub fn word(&self, n: usize) -> Option<u32> {
        self.words.get(n).copied()
    }
}

/// An instruction whose word count is 0 or runs past the end of the words: where it starts,
/// in words.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Malformed {
    /// The offset of its first word.
    pub at: usize,
}

/// The instructions of `words` after the header, in order. The magic number is not checked
/// (see [`module_instructions`]); a malformed instruction is the last item.
pub fn instructions(words: &[u32]) -> Instructions<'_> {
    Instructions {
        words,
        at: HEADER_WORDS,
    }
}

/// The iterator [`instructions`] returns.
#[derive(Clone, Debug)]
pub struct Instructions<'a> {
    words: &'a [u32],
    at: usize,
}

impl<'a> Iterator for Instructions<'a> {
    type Item = Result<Instruction<'a>, Malformed>;

    fn next(&mut self) -> Option<Self::Item> {
        let at = self.at;
        let first = *self.words.get(at)?;
        let count = (first >> 16) as usize;
        if count == 0 || at + count > self.words.len() {
            // Nothing after a malformed instruction can be read.
            self.at = self.words.len();
            return Some(Err(Malformed { at }));
        }
        self.at = at + count;
        Some(Ok(Instruction {
            at,
            opcode: first & 0xffff,
            words: &self.words[at..at + count],
        }))
    }
}

/// The instructions of a whole module; `Err` says why `words` are none: no magic number, or
/// the offset of an instruction whose length runs past the end or is 0.
pub fn module_instructions(words: &[u32]) -> Result<Vec<Instruction<'_>>, String> {
    if words.len() < HEADER_WORDS || words[0] != MAGIC {
        return Err("not a SPIR-V module (no magic number)".into());
    }
    instructions(words)
        .map(|i| i.map_err(|Malformed { at }| format!("instruction at word {at} has a bad length")))
        .collect()
}

/// SPIR-V words as little-endian bytes, the form `.spv` files hold.
pub fn words_to_bytes(words: &[u32]) -> Vec<u8> {
    words.iter().flat_map(|w| w.to_le_bytes()).collect()
}

/// The little-endian words of `bytes`; a trailing part of a word is left out (a caller that
/// must refuse one checks the length first).
pub fn bytes_to_words(bytes: &[u8]) -> Vec<u32> {
    bytes
        .chunks_exact(4)
        .map(|w| u32::from_le_bytes([w[0], w[1], w[2], w[3]]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_length_ends_the_instructions_and_names_its_offset() {
        // OpCapability Shader, then an OpNop that claims 3 words of the 2 left.
        let words = [MAGIC, 0x0001_0000, 0, 1, 0, (2 << 16) | 17, 1, 3 << 16, 0];
        let read: Vec<_> = instructions(&words).collect();
        assert_eq!(read.len(), 2, "{read:?}");
        let first = read[0].unwrap();
        assert_eq!((first.at, first.opcode, first.word(1)), (5, 17, Some(1)));
        assert_eq!(read[1], Err(Malformed { at: 7 }));
        assert_eq!(
            module_instructions(&words).unwrap_err(),
            "instruction at word 7 has a bad length"
        );
        assert!(module_instructions(&words[1..]).is_err(), "no magic number");
        assert_eq!(bytes_to_words(&words_to_bytes(&words)), words);
    }
}
