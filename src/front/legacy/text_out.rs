//! Writes the lowered text and records, for every piece written, the original span it came
//! from, so that naga's errors on the lowered text point at what the user wrote.

use std::ops::Range;

use super::tokens::{Lines, Tok};

/// Maps byte ranges of the lowered text to byte ranges of the original.
#[derive(Clone, Debug, Default)]
pub struct Map {
    /// (lowered range, original range), in lowered order, non-overlapping.
    entries: Vec<(Range<usize>, Range<usize>)>,
}

impl Map {
    /// The union of the original spans of every piece `lowered` touches; for a range that
    /// touches only generated text with no origin, the nearest piece before it.
    pub fn original_span(&self, lowered: Range<usize>) -> Option<Range<usize>> {
        let end = lowered.end.max(lowered.start + 1);
        let first = self
            .entries
            .partition_point(|(out, _)| out.end <= lowered.start);
        let mut union: Option<Range<usize>> = None;
        for (out, orig) in &self.entries[first..] {
            if out.start >= end {
                break;
            }
            union = Some(match union {
                None => orig.clone(),
                Some(u) => u.start.min(orig.start)..u.end.max(orig.end),
            });
        }
        union.or_else(|| first.checked_sub(1).map(|i| self.entries[i].1.clone()))
    }
}

/// The lowered text under construction.
pub struct Out<'a> {
    original: &'a str,
    lines: &'a Lines,
    pub text: String,
    pub map: Map,
    /// Original line of the last token written, to start new lines where the original did.
    last_line: Option<usize>,
    /// Original end of the last token written if it was a direct one, to copy the original's
    /// spacing.
    last_end: Option<usize>,
}

impl<'a> Out<'a> {
    pub fn new(original: &'a str, lines: &'a Lines) -> Self {
        Out {
            original,
            lines,
            text: String::new(),
            map: Map::default(),
            last_line: None,
            last_end: None,
        }
    }

    /// Writes generated text that stands for `origin` (or for nothing).
    pub fn gen(&mut self, text: &str, origin: Option<Range<usize>>) {
        let start = self.text.len();
        self.text.push_str(text);
        if let Some(origin) = origin {
            if !text.trim().is_empty() {
                self.map.entries.push((start..self.text.len(), origin));
            }
        }
        if text.ends_with('\n') {
            self.last_end = None;
        }
    }

    /// Writes generated text that the next token follows as the original's spacing says
    /// nothing about (an opening `f(` glues to what comes next).
    pub fn gen_prefix(&mut self, text: &str, origin: Option<Range<usize>>) {
        self.gen(text, origin);
        self.last_end = None;
    }

    /// Ends the current line (if anything is on it).
    pub fn newline(&mut self) {
        if !self.text.is_empty() && !self.text.ends_with('\n') {
            self.text.push('\n');
        }
        self.last_end = None;
    }

    /// Writes `text` for a user token: on a new line (with the original's indentation) if the
    /// token's line is past the last one written, else spaced as in the original.
    pub fn token(&mut self, tok: &Tok, text: &str) {
        self.place(tok, text);
        self.gen_after(tok, text);
    }

    /// Writes `text` for `tok` where the output already is (after [`Out::place`]).
    pub fn gen_after(&mut self, tok: &Tok, text: &str) {
        self.gen(text, Some(tok.span.clone()));
        self.last_end = tok.direct.then_some(tok.span.end);
    }

    /// Moves to where `tok` belongs (new line or space) without writing it.
    pub fn place(&mut self, tok: &Tok, text: &str) {
        let new_line = self.last_line.is_none_or(|l| tok.line > l);
        if new_line {
            if let Some(last) = self.last_line {
                let blank = tok.line - last > 1;
                self.newline();
                if blank {
                    self.text.push('\n');
                }
            } else {
                self.newline();
            }
            self.last_line = Some(tok.line);
            self.text
                .push_str(self.lines.indent(self.original, tok.line));
            return;
        }
        if self.text.ends_with(['\n', ' ', '\t']) || self.text.is_empty() {
            return;
        }
        let space = match self.last_end.filter(|_| tok.direct) {
            Some(end)
                if end <= tok.span.start
                    && self.original.is_char_boundary(tok.span.start)
                    && self.original.is_char_boundary(end) =>
            {
                end < tok.span.start || glued(&self.text, text)
            }
            _ => default_space(&self.text, text),
        };
        if space {
            self.text.push(' ');
        }
    }

    /// Ends the line and forgets the last original line, for tokens written out of source
    /// order (the next one starts a line of its own).
    pub fn restart_lines(&mut self) {
        self.newline();
        self.last_line = None;
    }

    /// Ends the line before generated lines (the next token then starts a line of its own,
    /// after a blank one where the original had one).
    pub fn break_line(&mut self) {
        self.newline();
    }
}

/// Would writing `next` right after `before` merge two tokens into one?
fn glued(before: &str, next: &str) -> bool {
    let (Some(a), Some(b)) = (before.chars().last(), next.chars().next()) else {
        return false;
    };
    let word = |c: char| c.is_alphanumeric() || c == '_';
    let last_word = before
        .rsplit(|c: char| !(word(c) || c == '.'))
        .next()
        .unwrap_or("");
    let number = last_word.starts_with(|c: char| c.is_ascii_digit());
    (word(a) && word(b))
        || (number && b == '.')
        || (a == '.' && b.is_ascii_digit())
        || ("+-*/%<>=!&|^".contains(a) && "+-*/%<>=!&|^".contains(b))
}

/// Spacing between tokens whose original neighbourhood says nothing (generated or expanded).
fn default_space(before: &str, next: &str) -> bool {
    let a = before.chars().last().unwrap_or(' ');
    if matches!(next, ")" | "]" | "," | ";" | ".") || matches!(a, '(' | '[' | '.') {
        return glued(before, next);
    }
    if matches!(next, "(" | "[") && (a.is_alphanumeric() || a == '_' || a == ')' || a == ']') {
        return false;
    }
    true
}
