//! SPIR-V's `OpLine` debug instructions: taken out of the words before naga reads them, and
//! kept as a map from SPIR-V offsets to source lines.
//!
//! Two reasons. naga's SPIR-V reader refuses `OpLine` outside a function ("unsupported
//! instruction Line"), which every compiler's debug output has (glslang `-g` puts one before
//! each `OpFunction`), so debug SPIR-V from a user could not be read at all. And the spans naga
//! gives a module it read from SPIR-V are byte offsets in those words: for HLSL (and `--via
//! glslang`), whose SPIR-V glslang writes with `OpLine`s, the map turns an offset back into the
//! line of the user's file, so errors found in such modules (validation, the back ends'
//! refusals) are located like the others.
//!
//! The scope rule is the specification's (SPIR-V 1.6, 3.42.2 `OpLine`): a line applies to the
//! instructions after it until the next `OpLine` or `OpNoLine`, the end of the block or the
//! end of the function.

use std::ops::Range;

use crate::spirv_words::{instructions, Malformed, HEADER_WORDS};
use crate::spirv_words::{OP_FUNCTION_END, OP_LINE, OP_NO_LINE, OP_SOURCE};

/// Block terminators: `OpBranch` … `OpUnreachable`, and `OpTerminateInvocation`.
const TERMINATORS: [u32; 8] = [249, 250, 251, 252, 253, 254, 255, 4416];

/// Source lines of a SPIR-V module, by the byte offset of each instruction in the words that
/// [`strip`] returns (the words naga reads, so naga's spans index them).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Lines {
    /// `(offset, line)` where a line's scope starts (`Some`, 1-based) or ends (`None`),
    /// offsets increasing.
    marks: Vec<(usize, Option<u32>)>,
    /// Per mark, its line's byte range in the source text, once [`Lines::in_text`] gave it.
    ranges: Vec<Option<Range<usize>>>,
}

impl Lines {
    /// The source line the instruction at byte `offset` came from.
    #[cfg(test)]
    pub fn line_at(&self, offset: usize) -> Option<u32> {
        let after = self.marks.partition_point(|&(at, _)| at <= offset);
        after.checked_sub(1).and_then(|i| self.marks[i].1)
    }

    /// Whether the module had any line information.
    #[cfg(test)]
    pub fn is_empty(&self) -> bool {
        self.marks.iter().all(|(_, line)| line.is_none())
    }

    /// Resolves every line against the source `text`, for [`Lines::text_span`].
    #[cfg_attr(not(feature = "glslang"), allow(dead_code))] // glslang's SPIR-V only
    pub fn in_text(mut self, text: &str) -> Self {
        let starts: Vec<usize> = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(at, _)| at + 1))
            .collect();
        self.ranges = self
            .marks
            .iter()
            .map(|&(_, line)| line_range(text, &starts, line? as usize))
            .collect();
        self
    }

    /// A span of the module (a byte range of its words) as the byte range of its source line
    /// in the text given to [`Lines::in_text`], leading and trailing blanks left out.
    pub fn text_span(&self, span: Range<usize>) -> Option<Range<usize>> {
        let after = self.marks.partition_point(|&(at, _)| at <= span.start);
        self.ranges.get(after.checked_sub(1)?)?.clone()
    }
}

/// The byte range of 1-based `line` in `text` (whose line starts are `starts`), leading and
/// trailing blanks left out.
#[cfg_attr(not(feature = "glslang"), allow(dead_code))] // glslang's SPIR-V only
fn line_range(text: &str, starts: &[usize], line: usize) -> Option<Range<usize>> {
    let start = *starts.get(line.checked_sub(1)?)?;
    let body = text[start..].split('\n').next()?;
    let trimmed = body.trim_start();
    let from = start + (body.len() - trimmed.len());
    let len = trimmed.trim_end().len();
    (len > 0).then(|| from..from + len)
}

/// Takes every `OpLine` and `OpNoLine` out of `words` and returns what is left with the map
/// of lines. Lines of files other than the one `OpSource` names (an `#include`d file) are not
/// kept. Malformed words are returned as they are, for naga to report.
pub fn strip(words: &[u32]) -> (Vec<u32>, Lines) {
    if words.len() < HEADER_WORDS {
        return (words.to_vec(), Lines::default());
    }
    let mut out = words[..HEADER_WORDS].to_vec();
    let mut marks = Vec::new();
    let mut main_file = None;
    for read in instructions(words) {
        let i = match read {
            Ok(i) => i,
            Err(Malformed { at }) => {
                out.extend_from_slice(&words[at..]);
                break;
            }
        };
        let offset = out.len() * 4;
        let count = i.words.len();
        match i.opcode {
            OP_LINE if count == 4 => {
                let (file, line) = (i.words[1], i.words[2]);
                let ours = main_file.is_none_or(|main| main == file);
                marks.push((offset, ours.then_some(line).filter(|&l| l > 0)));
            }
            OP_NO_LINE => marks.push((offset, None)),
            opcode => {
                if opcode == OP_SOURCE && count >= 4 && main_file.is_none() {
                    main_file = Some(i.words[3]);
                }
                out.extend_from_slice(i.words);
                if opcode == OP_FUNCTION_END || TERMINATORS.contains(&opcode) {
                    marks.push((out.len() * 4, None));
                }
            }
        }
    }
    (
        out,
        Lines {
            marks,
            ranges: Vec::new(),
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: [u32; 5] = [crate::spirv_words::MAGIC, 0x0001_0000, 0, 100, 0];

    fn inst(opcode: u32, operands: &[u32]) -> Vec<u32> {
        let mut words = vec![((operands.len() as u32 + 1) << 16) | opcode];
        words.extend_from_slice(operands);
        words
    }

    #[test]
    fn lines_are_removed_and_mapped_to_the_offsets_naga_sees() {
        let mut words = HEADER.to_vec();
        words.extend(inst(OP_SOURCE, &[5, 500, 1])); // HLSL 500, file %1
        words.extend(inst(OP_LINE, &[1, 12, 0]));
        words.extend(inst(54, &[2, 3, 0, 4])); // OpFunction, at byte 36 once the OpLine is out
        words.extend(inst(248, &[6])); // OpLabel
        words.extend(inst(OP_LINE, &[1, 14, 3]));
        words.extend(inst(253, &[])); // OpReturn
        words.extend(inst(OP_FUNCTION_END, &[]));
        let (stripped, lines) = strip(&words);
        assert_eq!(stripped.len(), words.len() - 8, "both OpLines removed");
        for i in instructions(&stripped) {
            let i = i.unwrap();
            assert_ne!(i.opcode, OP_LINE, "an OpLine left at word {}", i.at);
        }
        assert_eq!(lines.line_at(20), None, "before the first OpLine");
        assert_eq!(lines.line_at(36), Some(12), "OpFunction");
        assert_eq!(lines.line_at(56), Some(12), "OpLabel");
        assert_eq!(lines.line_at(64), Some(14), "OpReturn");
        assert_eq!(
            lines.line_at(68),
            None,
            "after the terminator the line ends"
        );
    }

    #[test]
    fn lines_of_an_included_file_are_not_taken_for_the_main_file() {
        let mut words = HEADER.to_vec();
        words.extend(inst(OP_SOURCE, &[5, 500, 1]));
        words.extend(inst(OP_LINE, &[2, 7, 0]));
        words.extend(inst(54, &[2, 3, 0, 4]));
        let (_, lines) = strip(&words);
        assert_eq!(lines.line_at(36), None);
        assert!(lines.is_empty());
    }

    #[test]
    fn a_line_becomes_its_trimmed_range_in_the_text() {
        let text = "first\n    float4 x = y;  \nthird";
        let lines = Lines {
            marks: vec![(0, Some(2)), (8, None)],
            ranges: Vec::new(),
        }
        .in_text(text);
        assert_eq!(lines.text_span(8..12), None);
        let span = lines.text_span(0..4).unwrap();
        assert_eq!(&text[span], "float4 x = y;");
    }
}
