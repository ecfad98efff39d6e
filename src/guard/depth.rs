//! The real nesting depth of a GLSL, HLSL or WGSL text, counted before any parser sees it.
//!
//! Counting unclosed brackets is not enough: `if (true) if (true) ... x;` closes every bracket
//! it opens, yet naga's parsers, its IR lowering, its validator and its back ends all recurse
//! once per nested statement, and `- - - ... 1.0` once per unary operator. A few thousand
//! levels overflow any stack. So the depth counted here is, at each token:
//!
//! - every open bracket `(`, `[`, `{`;
//! - plus every pending control keyword (`if`, `else`, `for`, `while`, `do`, `switch`,
//!   `loop`) whose statement has not ended yet; a `{` that opens such a statement's body
//!   stands for its keyword instead of adding to it, and a statement that ends just before
//!   an `else` stays open (an `else if` chain nests);
//! - plus every pending `?` of a conditional expression;
//! - plus every prefix operator (`-`, `+`, `!`, `~`, `*`, `&`) still waiting for its operand.
//!
//! The scan is lexical: comments are skipped, preprocessor lines are not counted (their
//! bodies count where the preprocessor pastes them, which the legacy lowering's output shows;
//! see `front::legacy`), and a token that is not one of the above only ends a unary run.

use std::ops::Range;

/// One bracket level: what is pending inside it.
#[derive(Default)]
struct Frame {
    /// Control keywords and `?`s whose statement or expression is still open.
    pending: usize,
    /// Prefix operators waiting for their operand.
    unary: usize,
    /// Binary operators chained in the current expression (naga's expression trees are as
    /// deep as the chain is long, and its writers recurse on them).
    binary: usize,
    /// A statement ended (`;` or `}`): `pending` is dropped unless the next token is `else`.
    ended: bool,
}

/// Keywords that open a statement nested in the one being parsed.
const CONTROL: [&str; 7] = ["if", "else", "for", "while", "do", "switch", "loop"];

/// What was too deep.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Excess {
    /// Nesting deeper than the limit.
    Depth,
    /// More binary operators chained in one expression than the limit.
    Chain,
}

/// The first place where the depth exceeds `max`, or one expression chains more than
/// `max_chain` binary operators, as the byte span of the token there.
pub fn first_excess(text: &str, max: usize, max_chain: usize) -> Option<(Range<usize>, Excess)> {
    let bytes = text.as_bytes();
    let mut frames = vec![Frame::default()];
    // Sum of `pending + unary` over all frames; the depth is that plus the open brackets.
    let mut extra = 0usize;
    // Whether the previous token ends an operand (then `-` is binary, not a prefix).
    let mut after_operand = false;
    let mut line_start = true;
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        // Whitespace, comments and preprocessor lines.
        if b == b'\n' {
            line_start = true;
            i += 1;
            continue;
        }
        if b.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        if b == b'/' && bytes.get(i + 1) == Some(&b'/') {
            i = find_from(bytes, i, b"\n").unwrap_or(bytes.len());
            continue;
        }
        if b == b'/' && bytes.get(i + 1) == Some(&b'*') {
            i = find_from(bytes, i + 2, b"*/").map_or(bytes.len(), |end| end + 2);
            continue;
        }
        if b == b'#' && line_start {
            i = directive_end(bytes, i);
            continue;
        }
        line_start = false;

        let start = i;
        let word = if b.is_ascii_alphabetic() || b == b'_' || b >= 0x80 {
            i += 1;
            while i < bytes.len()
                && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_' || bytes[i] >= 0x80)
            {
                i += 1;
            }
            Some(&text[floor(text, start)..floor(text, i)])
        } else if b.is_ascii_digit()
            || (b == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit))
        {
            i = number_end(bytes, i);
            None
        } else {
            i += 1;
            None
        };

        // A statement that ended before this token: it stays open only for an `else`.
        let frame = frames
            .last_mut()
            .expect("the outermost frame is never popped");
        if frame.ended {
            frame.ended = false;
            if word != Some("else") {
                extra -= frame.pending;
                frame.pending = 0;
            }
        }

        match (word, b) {
            (Some(w), _) if CONTROL.contains(&w) => {
                frame.pending += 1;
                extra += 1;
                after_operand = false;
            }
            (Some("return"), _) => after_operand = false,
            (Some(_), _) => {
                extra -= frame.unary;
                frame.unary = 0;
                after_operand = true;
            }
            (None, b'0'..=b'9' | b'.') if i - start > 1 || b != b'.' => {
                extra -= frame.unary;
                frame.unary = 0;
                after_operand = true;
            }
            (None, b'(' | b'[' | b'{') => {
                if b == b'{' && frame.pending > 0 {
                    // The block is the pending statement's body: one level, not two.
                    frame.pending -= 1;
                    extra -= 1;
                }
                frames.push(Frame::default());
                after_operand = false;
            }
            (None, b')' | b']' | b'}') => {
                if frames.len() > 1 {
                    let inner = frames.pop().expect("more than one frame");
                    extra -= inner.pending + inner.unary;
                }
                let frame = frames
                    .last_mut()
                    .expect("the outermost frame is never popped");
                extra -= frame.unary;
                frame.unary = 0;
                if b == b'}' {
                    frame.ended = true;
                }
                after_operand = b != b'}';
            }
            (None, b';' | b',') => {
                frame.ended = b == b';';
                extra -= frame.unary;
                frame.unary = 0;
                frame.binary = 0;
                after_operand = false;
            }
            (None, b'?') => {
                frame.pending += 1;
                extra += 1;
                after_operand = false;
            }
            (None, b'-' | b'+' | b'!' | b'~' | b'*' | b'&') if !after_operand => {
                frame.unary += 1;
                extra += 1;
            }
            (None, b'+' | b'-' | b'*' | b'/' | b'%' | b'&' | b'|' | b'^' | b'<' | b'>' | b'=') => {
                if after_operand {
                    frame.binary += 1;
                    if frame.binary > max_chain {
                        return Some((start..i, Excess::Chain));
                    }
                }
                after_operand = false;
            }
            _ => after_operand = false,
        }
        if frames.len() - 1 + extra > max {
            return Some((start..i.max(start + 1), Excess::Depth));
        }
    }
    None
}

/// Index of `needle` at or after `from`.
fn find_from(bytes: &[u8], from: usize, needle: &[u8]) -> Option<usize> {
    bytes
        .get(from..)?
        .windows(needle.len())
        .position(|w| w == needle)
        .map(|p| from + p)
}

/// The end of a preprocessor directive starting at `i`: its line, with `\`-continuations.
fn directive_end(bytes: &[u8], mut i: usize) -> usize {
    while i < bytes.len() && bytes[i] != b'\n' {
        if bytes[i] == b'\\' && bytes.get(i + 1) == Some(&b'\n') {
            i += 1;
        }
        i += 1;
    }
    i
}

/// The end of a number literal starting at `i`: digits, a point, suffix letters, and an
/// exponent's sign.
fn number_end(bytes: &[u8], mut i: usize) -> usize {
    while i < bytes.len() {
        let c = bytes[i];
        let exponent_sign = (c == b'-' || c == b'+') && matches!(bytes[i - 1], b'e' | b'E');
        if c.is_ascii_alphanumeric() || c == b'.' || c == b'_' || exponent_sign {
            i += 1;
        } else {
            break;
        }
    }
    i
}

fn floor(text: &str, i: usize) -> usize {
    crate::diagnostic::floor_char_boundary(text, i)
}

#[cfg(test)]
mod tests {
    use super::{first_excess, Excess};

    /// The depth of `text`: the smallest limit it passes.
    fn depth(text: &str) -> usize {
        (0..)
            .find(|&max| first_excess(text, max, usize::MAX).is_none())
            .unwrap()
    }

    #[test]
    fn binary_chains_count_per_expression() {
        let chain = |k: usize| {
            format!(
                "x = y{}; z = f(y{}, y);",
                " + y".repeat(k),
                " * y".repeat(k)
            )
        };
        // The assignment's `=` is one of the chain.
        assert_eq!(first_excess(&chain(10), 64, 11), None);
        let (span, excess) = first_excess(&chain(11), 64, 11).unwrap();
        assert_eq!(excess, Excess::Chain);
        assert_eq!(span.start, "x = y".len() + 10 * " + y".len() + 1);
        // `a == -b`, `x = -1`: a prefix after an operator is no second binary operator.
        assert_eq!(first_excess("x = -1; a == -b;", 64, 2), None);
    }

    fn main_with(body: &str) -> usize {
        depth(&format!("void main() {{ {body} }}"))
    }

    #[test]
    fn braceless_chains_count_each_level() {
        let base = main_with("x = 1;");
        assert_eq!(base, 1);
        for keyword in ["if (true) ", "while (false) ", "for (;;) ", "else "] {
            let chain = main_with(&(keyword.repeat(10) + "x = 1;"));
            let paren = usize::from(keyword.contains('('));
            assert_eq!(
                chain,
                base + 10 + paren,
                "{keyword}: ten levels and an open `(`"
            );
        }
    }

    #[test]
    fn a_braced_body_is_one_level_with_its_keyword() {
        let nested = |k: usize| {
            main_with(&format!(
                "{}x = 1;{}",
                "if (u > 0.0) {".repeat(k),
                "}".repeat(k)
            ))
        };
        assert_eq!(nested(20) - nested(10), 10);
    }

    #[test]
    fn sequential_statements_do_not_add_up() {
        let flat = |k: usize| {
            main_with(
                &"if (a) { x = 1; } else { x = 2; } for (int i = 0; i < 4; i++) x += 1; while (b) x = -x; "
                    .repeat(k),
            )
        };
        assert_eq!(flat(1), flat(100));
    }

    #[test]
    fn else_if_chains_nest() {
        let chain = |k: usize| {
            main_with(&format!(
                "if (a) {{ }} {}",
                "else if (a) { x = 1; } ".repeat(k)
            ))
        };
        assert_eq!(chain(20) - chain(10), 10);
    }

    #[test]
    fn prefix_operators_and_conditionals_count() {
        let unary = |k: usize| depth(&format!("x = {}1.0;", "- ".repeat(k)));
        assert_eq!(unary(30) - unary(10), 20);
        let mixed = |k: usize| depth(&format!("x = {}y;", "!~-".repeat(k)));
        assert_eq!(mixed(10) - mixed(5), 15);
        let binary = |k: usize| depth(&format!("x = 1.0{};", " - 1.0".repeat(k)));
        assert_eq!(binary(1), binary(1000));
        let ternary = |k: usize| depth(&format!("x = {}1.0;", "a ? 1.0 : ".repeat(k)));
        assert_eq!(ternary(30) - ternary(10), 20);
    }

    #[test]
    fn comments_directives_and_exponents_are_not_operators() {
        let text =
            "#define A if (x) if (y) if (z)\n// - - - - -\n/* if if if */ x = 1e-5 - 2.0E+3;";
        assert_eq!(depth(text), 0);
    }
}
