//! The instructions of a SPIR-V module, for the passes and checks that read its words: the
//! 5-word header, then each instruction's first word holding its word count (high half) and
//! opcode (low half) (section 2.3 of the SPIR-V specification).

/// `OpCapability Float16`: what a module with f16 arithmetic declares.
pub const FLOAT16: u32 = 9;
const OP_CAPABILITY: u32 = 17;

/// One instruction: its offset in words, opcode and every word (the first included).
pub struct Instruction<'a> {
    /// Where the instruction starts, in words from the module's first (the header's) word.
    pub at: usize,
    /// The low half of its first word.
    pub opcode: u32,
    /// All of its words, the opcode word first.
    pub words: &'a [u32],
}

/// The instructions of `words` after the header; `Err` names the offset of one whose length
/// runs past the end or is 0.
pub fn instructions(words: &[u32]) -> Result<Vec<Instruction<'_>>, String> {
    if words.len() < 5 || words[0] != 0x0723_0203 {
        return Err("not a SPIR-V module (no magic number)".into());
    }
    let mut out = Vec::new();
    let mut at = 5;
    while at < words.len() {
        let count = (words[at] >> 16) as usize;
        if count == 0 || at + count > words.len() {
            return Err(format!("instruction at word {at} has a bad length"));
        }
        out.push(Instruction {
            at,
            opcode: words[at] & 0xffff,
            words: &words[at..at + count],
        });
        at += count;
    }
    Ok(out)
}

/// Whether `words` declare `OpCapability capability` (false for words that are no module).
pub fn declares(words: &[u32], capability: u32) -> bool {
    instructions(words).is_ok_and(|all| {
        all.iter()
            .any(|i| i.opcode == OP_CAPABILITY && i.words.get(1) == Some(&capability))
    })
}
