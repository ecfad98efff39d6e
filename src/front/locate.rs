//! Finding the place of an error that a parser reported without one.
//!
//! naga's GLSL lexer errors (`IntegerOverflow`, `UnexpectedCharacter`, ...), a few of its WGSL
//! lowering errors and its panics carry no span, though each is about one token. These
//! helpers find that token in the user's text: by the shortest prefix of the text that still
//! makes the parser fail the same way (the parsers read left to right, so the error appears
//! as soon as its token is complete), or by a token the message names.

use std::ops::Range;

use crate::diagnostic::floor_char_boundary;

/// The token at which `fails` first holds for a prefix of `text`: binary search over prefix
/// lengths, `O(log n)` calls. `None` when the whole text does not fail (then the failure is
/// not about a place the prefix search can find). Assumes that once a prefix fails, every
/// longer one does, which holds for errors the parser raises while reading a token.
pub fn by_shortest_prefix(text: &str, mut fails: impl FnMut(&str) -> bool) -> Option<Range<usize>> {
    if !fails(text) {
        return None;
    }
    let (mut lo, mut hi) = (0usize, text.len());
    // Invariant: the prefix of length `hi` fails; the one of length `lo` does not (or lo = 0).
    while hi - lo > 1 {
        let mid = floor_char_boundary(text, lo + (hi - lo) / 2);
        if mid <= lo {
            break;
        }
        if fails(&text[..mid]) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let last = floor_char_boundary(text, hi.saturating_sub(1));
    Some(token_around(text, last))
}

/// The whole token (identifier or number, with suffixes) that covers byte `at`, or the one
/// character there.
pub fn token_around(text: &str, at: usize) -> Range<usize> {
    let at = floor_char_boundary(text, at);
    let is_word = |c: char| c.is_alphanumeric() || c == '_' || c == '.';
    let Some(c) = text[at..].chars().next() else {
        return at..at;
    };
    if !is_word(c) {
        return at..at + c.len_utf8();
    }
    let start = text[..at]
        .char_indices()
        .rev()
        .take_while(|&(_, c)| is_word(c))
        .last()
        .map_or(at, |(i, _)| i);
    let end = text[at..]
        .char_indices()
        .find(|&(_, c)| !is_word(c))
        .map_or(text.len(), |(i, _)| at + i);
    start..end
}

/// The first occurrence of `word` as a whole token (not inside a longer identifier or number).
pub fn word(text: &str, word: &str) -> Option<Range<usize>> {
    let is_word = |c: char| c.is_alphanumeric() || c == '_';
    text.match_indices(word)
        .find(|&(i, _)| {
            !text[..i].chars().next_back().is_some_and(is_word)
                && !text[i + word.len()..].chars().next().is_some_and(is_word)
        })
        .map(|(i, _)| i..i + word.len())
}

/// The first integer literal (with an optional `u`/`i` suffix) whose digits are `digits`.
pub fn number(text: &str, digits: &str) -> Option<Range<usize>> {
    integers(text)
        .find(|(_, value)| *value == digits)
        .map(|(span, _)| span)
}

/// The integer literal of the largest value in `text`: where a "too large" error without a
/// place most likely comes from.
pub fn largest_integer(text: &str) -> Option<Range<usize>> {
    integers(text)
        .max_by(|(_, a), (_, b)| a.len().cmp(&b.len()).then(a.cmp(b)))
        .map(|(span, _)| span)
}

/// Decimal integer literals outside identifiers: their spans (with suffix) and digits
/// (leading zeros dropped).
fn integers(text: &str) -> impl Iterator<Item = (Range<usize>, &str)> {
    let bytes = text.as_bytes();
    let mut i = 0;
    std::iter::from_fn(move || {
        while i < bytes.len() {
            let c = bytes[i];
            if c.is_ascii_alphabetic() || c == b'_' || c == b'.' {
                // Skip an identifier or a fraction, digits included.
                i += 1;
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                continue;
            }
            if c.is_ascii_digit() {
                let start = i;
                while i < bytes.len() && bytes[i].is_ascii_digit() {
                    i += 1;
                }
                let digits_end = i;
                if matches!(bytes.get(i), Some(b'.' | b'e' | b'E' | b'x' | b'X')) {
                    continue;
                }
                if matches!(bytes.get(i), Some(b'u' | b'U' | b'i')) {
                    i += 1;
                }
                let digits = text[start..digits_end].trim_start_matches('0');
                return Some((start..i, if digits.is_empty() { "0" } else { digits }));
            }
            i += 1;
        }
        None
    })
}

/// The first division by a zero literal (`/ 0.0`, `/0`, `/ .0f`), comments aside: where a
/// front end that folds constants (glslang) made the infinite value naga's validator then
/// refuses without a place.
pub fn division_by_zero(text: &str) -> Option<Range<usize>> {
    let bytes = text.as_bytes();
    let is_word = |b: u8| b.is_ascii_alphanumeric() || b == b'_' || b == b'.';
    let mut i = 0;
    while i < bytes.len() {
        match (bytes[i], bytes.get(i + 1)) {
            (b'/', Some(b'/')) => {
                i = text[i..].find('\n').map_or(bytes.len(), |k| i + k);
            }
            (b'/', Some(b'*')) => {
                i = text[i + 2..]
                    .find("*/")
                    .map_or(bytes.len(), |k| i + 2 + k + 2);
            }
            (b'/', _) => {
                let start = i
                    + 1
                    + bytes[i + 1..]
                        .iter()
                        .take_while(|b| b.is_ascii_whitespace())
                        .count();
                let len = bytes[start..].iter().take_while(|&&b| is_word(b)).count();
                let digits = text[start..start + len].trim_end_matches(['f', 'F', 'h', 'H']);
                if digits.contains('0') && digits.bytes().all(|b| b == b'0' || b == b'.') {
                    return Some(i..start + len);
                }
                i += 1;
            }
            _ => i += 1,
        }
    }
    None
}

/// naga's name of a built-in (`ViewIndex`, from its `Debug` form) as WGSL spells it
/// (`view_index`).
pub fn snake_case(name: &str) -> String {
    let mut out = String::new();
    for (i, c) in name.chars().enumerate() {
        if c.is_ascii_uppercase() {
            if i > 0 {
                out.push('_');
            }
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shortest_failing_prefix_ends_in_the_token() {
        let text = "int a = 1;\nint b = 99999999999;\n";
        let span = by_shortest_prefix(text, |p| p.contains("9999999999")).unwrap();
        assert_eq!(&text[span], "99999999999");
        assert_eq!(by_shortest_prefix(text, |_| false), None);
    }

    #[test]
    fn numbers_and_words_are_whole_tokens() {
        let text = "a12 = x[12]; y[2147483648u]; index";
        assert_eq!(&text[number(text, "12").unwrap()], "12");
        assert_eq!(number(text, "12").unwrap().start, 8);
        assert_eq!(&text[largest_integer(text).unwrap()], "2147483648u");
        assert_eq!(word(text, "index").unwrap().start, 29);
        assert_eq!(word(text, "a1"), None);
        assert_eq!(snake_case("ViewIndex"), "view_index");
        let text = "// a/0\nx = 1.0/10.0 + y / 0.0f;";
        assert_eq!(&text[division_by_zero(text).unwrap()], "/ 0.0f");
    }
}
