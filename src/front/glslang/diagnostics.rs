//! glslang's info log → located [`Diagnostic`]s.
//!
//! glslang writes one line per message: `ERROR: 0:12: 'foo' : undeclared identifier`, i.e.
//! severity, string number (0: the user's text; the `-D` preamble is not counted, see
//! `mod.rs`), 1-based line, the offending token in quotes (often empty), and the message.
//! It gives no column, so the span is the quoted token's first occurrence on that line, or the
//! line's text when the token is empty or not there (a token glslang rebuilt, e.g. after macro
//! expansion). Lines without a location (`ERROR: Linking fragment stage: ...`, the SPIR-V
//! validator's messages) become diagnostics without a span; the summary line
//! (`ERROR: 2 compilation errors.  No code generated.`) and `compilation terminated` are
//! dropped.

use std::ops::Range;

use crate::diagnostic::{Diagnostic, Diagnostics, LineDirectives};

/// One located message from the log.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Message<'a> {
    line: Option<usize>,
    /// 1-based column, where glslang gives one (its HLSL grammar errors).
    col: Option<usize>,
    token: &'a str,
    text: &'a str,
}

/// The errors in `log` as diagnostics about `file`, whose text glslang read as `text`.
/// Returns a generic error (with the whole log as a note) when the log holds no error line,
/// since the caller only asks when glslang failed.
pub fn errors(file: &str, text: &str, log: &str) -> Diagnostics {
    let directives = LineDirectives::find(text);
    let mut out: Vec<Diagnostic> = log
        .lines()
        .filter_map(|line| error_line(line, &directives))
        .filter(|m| !is_summary(m))
        .map(|m| to_diagnostic(file, text, &m))
        .collect();
    if out.is_empty() {
        let mut diag = Diagnostic::error(file, "glslang rejected this input");
        let log = log.trim();
        if !log.is_empty() {
            diag = diag.with_note(format!("glslang said: {log}"));
        }
        out.push(diag);
    }
    Diagnostics(out)
}

/// Parses an `ERROR:`/`INTERNAL ERROR:`/`UNIMPLEMENTED:` line; `None` for anything else
/// (warnings, notes, blank lines).
fn error_line<'a>(line: &'a str, directives: &LineDirectives) -> Option<Message<'a>> {
    let line = line.trim_end();
    if let Some(m) = grammar_error(line, directives) {
        return Some(m);
    }
    let rest = ["ERROR: ", "INTERNAL ERROR: ", "UNIMPLEMENTED: "]
        .iter()
        .find_map(|prefix| line.strip_prefix(prefix))
        .or_else(|| line.strip_prefix("error: "))?;
    Some(located(rest, directives).unwrap_or(Message {
        line: None,
        col: None,
        token: "",
        text: rest,
    }))
}

/// `0:12: 'tok' : message` → line 12, `tok`, `message`. glslang's numbers are logical
/// (string and line after `#line`), taken back to the physical line; a number no line has
/// (`0:-1:`, glslang's "no place") leaves the message without a line, never in its text.
fn located<'a>(rest: &'a str, directives: &LineDirectives) -> Option<Message<'a>> {
    let (string, rest) = rest.split_once(':')?;
    let string: i64 = string.parse().ok()?;
    let (line, rest) = rest.split_once(':')?;
    let line: i64 = line.parse().ok()?;
    let line = directives.physical(Some(string), line);
    let rest = rest.trim_start();
    let (token, text) = match rest.strip_prefix('\'').and_then(|r| r.split_once("' :")) {
        Some((token, text)) => (token, text.trim()),
        None => ("", rest),
    };
    Some(Message {
        line,
        col: None,
        token,
        text,
    })
}

/// glslang's HLSL grammar errors have a form of their own, without the `ERROR:` prefix:
/// `(12): error at column 5, HLSL parsing failed.`
fn grammar_error<'a>(line: &'a str, directives: &LineDirectives) -> Option<Message<'a>> {
    let rest = line.strip_prefix('(')?;
    let (number, rest) = rest.split_once("): error at column ")?;
    let (col, text) = rest.split_once(", ")?;
    Some(Message {
        line: directives.physical(None, number.parse().ok()?),
        col: Some(col.parse().ok()?),
        token: "",
        text: text.trim_end_matches('.'),
    })
}

/// Lines that repeat what other lines said: the error count, and the `compilation
/// terminated` that follows an error glslang does not recover from.
fn is_summary(m: &Message<'_>) -> bool {
    (m.line.is_none()
        && m.text.contains("compilation errors.")
        && m.text.contains("No code generated"))
        || (m.token.is_empty() && m.text == "compilation terminated")
}

fn to_diagnostic(file: &str, text: &str, m: &Message<'_>) -> Diagnostic {
    let message = if m.token.is_empty() {
        m.text.to_owned()
    } else {
        format!("'{}' : {}", m.token, m.text)
    };
    let diag =
        Diagnostic::error(file, message).with_note("reported by glslang, the reference front end");
    // In `';' : Expected` the token is what is missing, not what is on the line.
    let token = if m.text == "Expected" { "" } else { m.token };
    let at_column = |line: usize, col: usize| {
        let whole = span(text, line, "")?;
        let line_start = text[..whole.start].rfind('\n').map_or(0, |i| i + 1);
        let start = text[line_start..]
            .char_indices()
            .nth(col.saturating_sub(1))
            .map_or(whole.end, |(i, _)| line_start + i)
            .min(text.len());
        let len = text[start..].chars().next().map_or(0, char::len_utf8);
        Some(start..start + len)
    };
    let located = match (m.line, m.col) {
        (Some(line), Some(col)) => at_column(line, col),
        (Some(line), None) => span(text, line, token),
        // `#version: compute shaders require ...` and `version not supported` are about the
        // `#version` line.
        (None, _) if m.text.starts_with("#version") || m.text.contains("version not supported") => {
            text.find("#version").map(|i| i..i + "#version".len())
        }
        // No line (glslang's `-1`): the token's first place in the text, if it has one.
        (None, _) if !token.is_empty() => crate::front::locate::word(text, token),
        _ => None,
    };
    match located {
        Some(span) => {
            diag.with_span(span)
                .with_label(if m.token.is_empty() { "here" } else { m.token })
        }
        None => diag,
    }
}

/// The byte range of `token` on 1-based `line` of `text`, else of the line's text; a line
/// past the end maps to the end of the text.
pub fn span(text: &str, line: usize, token: &str) -> Option<Range<usize>> {
    let line = line.max(1);
    let mut start = 0usize;
    for _ in 1..line {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return Some(text.len()..text.len()),
        }
    }
    let end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let this = &text[start..end];
    if !token.is_empty() {
        if let Some(i) = find_token(this, token) {
            return Some(start + i..start + i + token.len());
        }
    }
    let trimmed = this.trim_start();
    let lead = this.len() - trimmed.len();
    let body = trimmed.trim_end();
    Some(start + lead..start + lead + body.len())
}

/// The first occurrence of `token` that is not inside a longer identifier (so that `x` finds
/// the variable, not the `x` in `max`); else the first occurrence at all.
fn find_token(line: &str, token: &str) -> Option<usize> {
    let ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let whole = line.match_indices(token).find(|&(i, _)| {
        let before = line[..i].chars().next_back();
        let after = line[i + token.len()..].chars().next();
        let starts_ident = token.starts_with(ident);
        let ends_ident = token.ends_with(ident);
        let glued_before = starts_ident && before.is_some_and(ident);
        let glued_after = ends_ident && after.is_some_and(ident);
        !(glued_before || glued_after)
    });
    whole.map(|(i, _)| i).or_else(|| line.find(token))
}

/// glslang only warns when the HLSL entry point is missing, and then compiles an empty
/// `main` (`WARNING: Linking fragment stage: Entry point not found`); halfway makes it an error.
pub fn missing_entry_point(file: &str, entry: &str, log: &str) -> Option<Diagnostic> {
    log.lines().any(|l| l.starts_with("WARNING:") && l.contains("Entry point not found")).then(|| {
        Diagnostic::error(file, format!("entry point `{entry}` not found"))
            .with_note("the entry point is the HLSL function the stage starts in: pass --entry with its name")
    })
}

/// What halfway logs when glslang's I/O mapper (which applies the HLSL register shifts and
/// assigns locations) fails: glslang 12 itself logs nothing then.
pub const IO_MAPPER_FAILED: &str =
    "glslang could not assign the shader's locations and bindings (its I/O mapper gives no reason)";

/// glslang's I/O mapper fails without a word when the HLSL entry point is overloaded (two
/// definitions of `entry`, e.g. `float4 VSMain(float4 p)` and `float2 VSMain(float2 a)`):
/// it cannot tell which one's parameters are the stage's inputs. When `text` defines `entry`
/// more than once, the error points at the second definition.
pub fn overloaded_entry_point(file: &str, entry: &str, text: &str) -> Option<Diagnostic> {
    let definitions = definitions(text, entry);
    let second = definitions.get(1)?;
    Some(
        Diagnostic::error(
            file,
            format!(
                "the entry point `{entry}` is overloaded ({} definitions): glslang cannot tell \
                 which one the stage starts in",
                definitions.len()
            ),
        )
        .with_span(second.clone())
        .with_label(format!("another `{entry}`"))
        .with_note("give the other overloads other names"),
    )
}

/// The byte ranges of the names of the function definitions of `name` in `text`: the name as
/// a whole identifier, not after `return`, then a parameter list, then a body or a semantic
/// (`{` or `:`), not a prototype's `;` or a call's operator.
fn definitions(text: &str, name: &str) -> Vec<Range<usize>> {
    let ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    text.match_indices(name)
        .map(|(i, _)| i)
        .filter(|&i| {
            let before = text[..i].chars().next_back();
            let glued = before.is_some_and(ident)
                || text[i + name.len()..].chars().next().is_some_and(ident);
            let previous = text[..i].trim_end();
            let word_start = previous.rfind(|c: char| !ident(c)).map_or(0, |j| j + 1);
            let previous_word = &previous[word_start..];
            // A definition's name follows its return type; a call's follows an operator, a
            // bracket or `return`.
            !glued && !previous_word.is_empty() && previous_word != "return"
        })
        .filter(|&i| {
            let rest = text[i + name.len()..].trim_start();
            let Some(params) = rest.strip_prefix('(') else {
                return false;
            };
            let mut depth = 1usize;
            let close = params.char_indices().find(|&(_, c)| {
                match c {
                    '(' => depth += 1,
                    ')' => depth -= 1,
                    _ => {}
                }
                depth == 0
            });
            close.is_some_and(|(j, _)| params[j + 1..].trim_start().starts_with(['{', ':']))
        })
        .map(|i| i..i + name.len())
        .collect()
}
