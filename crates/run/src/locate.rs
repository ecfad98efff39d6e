//! Where a name sits in a text the user wrote, for errors that name it: the GL runner's
//! about an attribute or uniform, the uniforms file's about a key, a smoke test's about a
//! uniform with no value. GL and the uniforms file give names, never places.

use std::ops::Range;

/// The byte range of the first whole-word `name` in `text` outside `//` and `/* */`
/// comments: in a shader, its declaration (declarations come before uses).
pub(crate) fn first_word(text: &str, name: &str) -> Option<Range<usize>> {
    let bytes = text.as_bytes();
    let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let mut i = 0;
    while i < bytes.len() {
        if text[i..].starts_with("//") {
            i += text[i..].find('\n').unwrap_or(text.len() - i);
        } else if text[i..].starts_with("/*") {
            i += text[i..].find("*/").map_or(text.len() - i, |e| e + 2);
        } else if text[i..].starts_with(name)
            && (i == 0 || !word(bytes[i - 1]))
            && bytes.get(i + name.len()).is_none_or(|b| !word(*b))
        {
            return Some(i..i + name.len());
        } else {
            i += text[i..].chars().next().map_or(1, char::len_utf8);
        }
    }
    None
}
