//! Macro expansion under a budget, for every front end that expands C-like macros.
//!
//! Thirty `#define`s that each use the last one twice expand to 2^30 tokens: pp-rs (naga's
//! preprocessor, and the legacy lowering's), and glslang's HLSL preprocessor after it, then
//! grow to gigabytes and abort. [`Expansion`] wraps pp-rs and counts while it expands, so that
//! such a file stops at the use that crosses the budget, within a fraction of a second and
//! with its place, before any parser or glslang sees it:
//!
//! - tokens: at most [`MAX_EXPANDED_TOKENS`] tokens produced by macros in one file (tokens
//!   written in the file itself are not counted: the input size limit bounds those);
//! - depth: no macro whose expansion nests more than [`MAX_MACRO_DEPTH`] macros deep (a chain
//!   `A1` uses `A0`, `A2` uses `A1`, ...), found from the `#define` lines before expansion:
//!   pp-rs and glslang expand an argument's macros by recursion.
//!
//! It also holds what the callers need to place an expanded token: the directive lines of the
//! text and the macro name a run of expanded tokens came from.

use std::collections::{HashMap, HashSet};
use std::ops::Range;

use pp_rs::pp::Preprocessor;
use pp_rs::token::{Location, PreprocessorError, Token};

use crate::diagnostic::{floor_char_boundary, Diagnostic};

/// Most tokens the macros of one file may produce. Real shaders stay far below (the largest
/// macro-heavy shaders halfway has seen expand to tens of thousands); a million tokens take
/// pp-rs well under a second and naga's parser a few.
pub const MAX_EXPANDED_TOKENS: usize = 1 << 20;

/// Deepest chain of macros one use may expand through.
pub const MAX_MACRO_DEPTH: usize = 128;

/// Why an [`Expansion`] stopped early.
#[derive(Debug)]
pub enum Stop {
    /// pp-rs refused the text (reported by the caller, which knows its dialect's words).
    Preprocessor(PreprocessorError, Location),
    /// The expansion crossed the budget: a located error at the use that crossed it.
    Budget(Diagnostic),
}

/// pp-rs's token stream, counted against the budget (module docs).
pub struct Expansion<'a> {
    pp: Preprocessor<'a>,
    file: &'a str,
    text: &'a str,
    directives: Vec<Range<usize>>,
    /// How deep each macro's expansion nests (computed from the `#define` lines).
    depths: HashMap<&'a str, usize>,
    /// End of the furthest token that stood where it was written.
    high_water: usize,
    expanded: usize,
    /// The use the current run of expanded tokens comes from, with the `high_water` it was
    /// found from (found once a run: the search skips comments and directives).
    current_use: Option<(usize, Range<usize>)>,
    stopped: bool,
}

impl<'a> Expansion<'a> {
    /// The expansion of `text` (from `file`), with `defines` (`-D` and predefined macros)
    /// added before it starts.
    pub fn new(
        file: &'a str,
        text: &'a str,
        defines: &[(String, String)],
    ) -> Result<Self, (String, PreprocessorError)> {
        let mut pp = Preprocessor::new(text);
        for (name, value) in defines {
            pp.add_define(name, value)
                .map_err(|(error, _)| (name.clone(), error))?;
        }
        let directives = directive_ranges(text);
        let depths = macro_depths(text, &directives);
        Ok(Expansion {
            pp,
            file,
            text,
            directives,
            depths,
            high_water: 0,
            expanded: 0,
            current_use: None,
            stopped: false,
        })
    }

    /// The byte ranges of the text's directive lines.
    pub fn directives(&self) -> &[Range<usize>] {
        &self.directives
    }

    fn in_directive(&self, at: usize) -> bool {
        let i = self.directives.partition_point(|d| d.end <= at);
        self.directives.get(i).is_some_and(|d| d.start <= at)
    }

    /// Refuses a use of a macro whose expansion nests deeper than [`MAX_MACRO_DEPTH`].
    fn check_depth(&self, use_span: Range<usize>) -> Result<(), Diagnostic> {
        let name = &self.text[use_span.clone()];
        match self.depths.get(name) {
            Some(&depth) if depth > MAX_MACRO_DEPTH => Err(Diagnostic::error(
                self.file,
                format!("macro expansion too deep: `{name}` expands through {depth} nested macros (at most {MAX_MACRO_DEPTH})"),
            )
            .with_span(use_span)
            .with_label("this use")
            .with_note("halfway refuses it before expanding: the preprocessors expand nested macros by recursion")),
            _ => Ok(()),
        }
    }

    /// Counts `token` against the budget.
    fn count(&mut self, token: &Token) -> Result<(), Diagnostic> {
        let (start, end) = (token.location.start as usize, token.location.end as usize);
        let direct =
            start >= self.high_water && end <= self.text.len() && !self.in_directive(start);
        if direct {
            self.high_water = end;
            return Ok(());
        }
        self.expanded += 1;
        let use_span = match &self.current_use {
            Some((from, span)) if *from == self.high_water => span.clone(),
            _ => {
                let span = invocation_span(self.text, &self.directives, self.high_water);
                self.current_use = Some((self.high_water, span.clone()));
                self.check_depth(span.clone())?;
                span
            }
        };
        if self.expanded > MAX_EXPANDED_TOKENS {
            let name = &self.text[use_span.clone()];
            return Err(Diagnostic::error(
                self.file,
                format!("macro expansion too large: the file's macros produce more than {MAX_EXPANDED_TOKENS} tokens"),
            )
            .with_span(use_span.clone())
            .with_label(format!("`{name}` crosses the budget here"))
            .with_note("halfway stops expanding at this budget: macros that use each other twice grow twofold a level, and no shader needs that many tokens"));
        }
        Ok(())
    }
}

impl Iterator for Expansion<'_> {
    type Item = Result<Token, Stop>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.stopped {
            return None;
        }
        let item = match self.pp.next()? {
            Ok(token) => match self.count(&token) {
                Ok(()) => Ok(token),
                Err(diag) => Err(Stop::Budget(diag)),
            },
            Err((error, location)) => Err(Stop::Preprocessor(error, location)),
        };
        // Only the budget ends the stream. pp-rs goes on after a preprocessor error, and so
        // do naga's parser and glslang, so the expansion after a stray `#endif` must still be
        // counted: a bomb behind one took naga to a 4 GiB allocation and an abort.
        self.stopped = matches!(item, Err(Stop::Budget(_)));
        Some(item)
    }
}

/// For each macro `#define`d in the text, how many macros deep its expansion nests (itself
/// included), from the identifiers of its body. Computed without recursion; a macro that
/// names one being expanded is not expanded again (C's rule, and pp-rs's), so a cycle ends
/// there.
fn macro_depths<'a>(text: &'a str, directives: &[Range<usize>]) -> HashMap<&'a str, usize> {
    let mut bodies: HashMap<&str, Vec<&str>> = HashMap::new();
    for d in directives {
        if let Some((name, refs)) = define(&text[d.clone()]) {
            bodies.entry(name).or_default().extend(refs);
        }
    }
    let mut depths: HashMap<&str, usize> = HashMap::new();
    let mut open: HashSet<&str> = HashSet::new();
    for &root in bodies.keys() {
        if depths.contains_key(root) {
            continue;
        }
        // (macro, index of the next body identifier to visit)
        let mut stack: Vec<(&str, usize)> = vec![(root, 0)];
        open.insert(root);
        while let Some(&(name, next)) = stack.last() {
            let refs = &bodies[name];
            if let Some(&child) = refs.get(next) {
                if let Some(top) = stack.last_mut() {
                    top.1 += 1;
                }
                if bodies.contains_key(child) && !depths.contains_key(child) && open.insert(child) {
                    stack.push((child, 0));
                }
                continue;
            }
            let deepest = refs.iter().filter_map(|r| depths.get(r)).max().copied();
            depths.insert(name, 1 + deepest.unwrap_or(0));
            open.remove(name);
            stack.pop();
        }
    }
    depths
}

/// `#define NAME(params) body` → the name and the body's identifiers that are not parameters.
fn define(directive: &str) -> Option<(&str, Vec<&str>)> {
    let rest = directive
        .strip_prefix('#')?
        .trim_start()
        .strip_prefix("define")?;
    if !rest.starts_with([' ', '\t']) {
        return None;
    }
    let rest = rest.trim_start();
    let name_len = rest
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(rest.len());
    let (name, mut body) = rest.split_at(name_len);
    let mut params = Vec::new();
    if let Some(after) = body.strip_prefix('(') {
        let (list, after) = after.split_once(')')?;
        params = list.split(',').map(str::trim).collect();
        body = after;
    }
    let refs = body
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .filter(|w| w.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_'))
        .filter(|w| !params.contains(w))
        .collect();
    (!name.is_empty()).then_some((name, refs))
}

/// The first identifier after `from` that is not in a comment or a directive: the macro name
/// whose expansion produced the tokens that follow the last direct token.
pub fn invocation_span(text: &str, directives: &[Range<usize>], from: usize) -> Range<usize> {
    let bytes = text.as_bytes();
    let mut p = from.min(bytes.len());
    while p < bytes.len() {
        let i = directives.partition_point(|d| d.end <= p);
        if let Some(d) = directives.get(i).filter(|d| d.start <= p) {
            p = d.end;
            continue;
        }
        match bytes[p] {
            b' ' | b'\t' | b'\n' | b'\r' | b'\x0b' | b'\x0c' => p += 1,
            b'/' if bytes.get(p + 1) == Some(&b'/') => {
                while p < bytes.len() && bytes[p] != b'\n' {
                    p += 1;
                }
            }
            b'/' if bytes.get(p + 1) == Some(&b'*') => {
                p = text[p + 2..]
                    .find("*/")
                    .map_or(bytes.len(), |k| p + 2 + k + 2);
            }
            b'\\' => p += 1,
            c if c.is_ascii_alphabetic() || c == b'_' => {
                let end = p + bytes[p..]
                    .iter()
                    .position(|c| !(c.is_ascii_alphanumeric() || *c == b'_'))
                    .unwrap_or(bytes.len() - p);
                return p..end;
            }
            _ => {
                let start = floor_char_boundary(text, p);
                let end = floor_char_boundary(text, (p + 1).min(bytes.len()));
                return start..end.max(start);
            }
        }
    }
    let end = floor_char_boundary(text, from.min(text.len()));
    end..end
}

/// Byte ranges of preprocessor directive lines (from `#` to the end of the logical line), in
/// order. Only used to recognize tokens that come from `#define` bodies; the preprocessing
/// itself is pp-rs's.
pub fn directive_ranges(text: &str) -> Vec<Range<usize>> {
    let bytes = text.as_bytes();
    let mut ranges = Vec::new();
    let mut p = 0;
    let mut line_start = true;
    while p < bytes.len() {
        match bytes[p] {
            b'\n' | b'\r' => {
                line_start = true;
                p += 1;
            }
            b' ' | b'\t' | b'\x0b' | b'\x0c' => p += 1,
            b'\\' if matches!(bytes.get(p + 1), Some(b'\n' | b'\r')) => p += 2,
            b'/' if matches!(bytes.get(p + 1), Some(b'/' | b'*')) => p = after_comment(text, p),
            b'#' if line_start => {
                let start = p;
                p = end_of_directive(text, p);
                ranges.push(start..p);
                line_start = true;
            }
            _ => {
                line_start = false;
                p += 1;
            }
        }
    }
    ranges
}

/// The end of the comment that starts at `p` (`//` runs to the line's end, an unterminated
/// `/*` to the text's end).
fn after_comment(text: &str, p: usize) -> usize {
    let bytes = text.as_bytes();
    if bytes.get(p + 1) == Some(&b'/') {
        bytes[p..]
            .iter()
            .position(|&b| b == b'\n' || b == b'\r')
            .map_or(bytes.len(), |k| p + k)
    } else {
        text[p + 2..]
            .find("*/")
            .map_or(bytes.len(), |k| p + 2 + k + 2)
    }
}

/// The end of the logical line that starts at `p` (backslash continuations and block comments
/// extend it).
fn end_of_directive(text: &str, mut p: usize) -> usize {
    let bytes = text.as_bytes();
    while p < bytes.len() {
        match bytes[p] {
            b'\n' | b'\r' => return p,
            b'\\' if matches!(bytes.get(p + 1), Some(b'\n' | b'\r')) => {
                p += 2;
                if bytes[p - 1] == b'\r' && bytes.get(p) == Some(&b'\n') {
                    p += 1;
                }
            }
            b'/' if matches!(bytes.get(p + 1), Some(b'/' | b'*')) => p = after_comment(text, p),
            _ => p += 1,
        }
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_follows_the_chain_of_bodies_and_stops_at_cycles() {
        let text =
            "#define A0 1\n#define A1 (A0+A0)\n#define F(x) A1 + x\n#define L M\n#define M L\n";
        let depths = macro_depths(text, &directive_ranges(text));
        assert_eq!(depths["A0"], 1);
        assert_eq!(depths["A1"], 2);
        assert_eq!(depths["F"], 3);
        // A cycle is cut where it closes, whichever of its macros the walk starts at.
        assert_eq!(depths["L"].max(depths["M"]), 2);
    }
}
