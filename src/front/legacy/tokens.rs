//! Preprocessing with pp-rs (the preprocessor naga itself uses) into tokens that know where
//! they came from in the user's text.
//!
//! pp-rs reports each token's location as a byte range of the text it lexed. A token that a
//! macro produced carries the location of the macro's *body* (for a `#define` in the file) or
//! of the `-D` value string (a different text altogether), never that of the invocation. The
//! lowering wants every emitted token to point at what the user wrote where the token ended
//! up, so tokens are split into "direct" ones (their location really is their place in the
//! stream) and "expanded" ones, which are given the span of the macro name that produced them.

use std::ops::Range;

use pp_rs::pp::Preprocessor;
use pp_rs::token::{Location, PreprocessorError, Punct, TokenValue};

use crate::diagnostic::{floor_char_boundary, Diagnostic, Diagnostics};
use crate::front::check_define;
use crate::front::macros::{invocation_span, Expansion, Stop};

/// The legacy dialect a file is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dialect {
    /// GLSL ES 1.00 (`#version 100`, or no `#version` at all, as WebGL1 reads it).
    Es100,
    /// Desktop GLSL 1.10.
    Desktop110,
    /// Desktop GLSL 1.20.
    Desktop120,
}

impl Dialect {
    pub fn version(self) -> u32 {
        match self {
            Dialect::Es100 => 100,
            Dialect::Desktop110 => 110,
            Dialect::Desktop120 => 120,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Ident,
    Int,
    Float,
    Punct(Punct),
}

/// One preprocessed token.
#[derive(Clone, Debug)]
pub struct Tok {
    pub kind: Kind,
    /// The identifier, the punctuation, or the number as it should be written out.
    pub text: String,
    /// Where the user sees this token: its own place for direct tokens, the invoking macro's
    /// name for expanded ones.
    pub span: Range<usize>,
    /// 0-based line of `span.start`, for keeping the output's line structure.
    pub line: usize,
    /// Whether the token stands where it was written (not produced by a macro).
    pub direct: bool,
}

impl Tok {
    pub fn is(&self, punct: Punct) -> bool {
        self.kind == Kind::Punct(punct)
    }

    pub fn ident(&self) -> Option<&str> {
        (self.kind == Kind::Ident).then_some(self.text.as_str())
    }

    pub fn is_ident(&self, word: &str) -> bool {
        self.kind == Kind::Ident && self.text == word
    }
}

/// Line starts of the original text, to place tokens on lines and copy indentation.
#[derive(Clone, Debug)]
pub struct Lines {
    starts: Vec<usize>,
}

impl Lines {
    pub fn new(text: &str) -> Self {
        let bytes = text.as_bytes();
        let mut starts = vec![0];
        for (i, &b) in bytes.iter().enumerate() {
            let lone_cr = b == b'\r' && bytes.get(i + 1) != Some(&b'\n');
            if b == b'\n' || lone_cr {
                starts.push(i + 1);
            }
        }
        Lines { starts }
    }

    pub fn line_of(&self, offset: usize) -> usize {
        self.starts
            .partition_point(|&s| s <= offset)
            .saturating_sub(1)
    }

    /// The leading spaces and tabs of `line`.
    pub fn indent<'t>(&self, text: &'t str, line: usize) -> &'t str {
        let start = self
            .starts
            .get(line)
            .copied()
            .unwrap_or(text.len())
            .min(text.len());
        let rest = &text[start..];
        let len = rest.len() - rest.trim_start_matches([' ', '\t']).len();
        &rest[..len]
    }
}

/// The preprocessed file.
#[derive(Debug)]
pub struct Preprocessed {
    pub dialect: Dialect,
    pub tokens: Vec<Tok>,
    pub lines: Lines,
}

/// Preprocesses `text`: dialect from `#version`, the dialect's predefined macros, `defines`.
pub fn preprocess(
    file: &str,
    text: &str,
    defines: &[(String, String)],
) -> Result<Preprocessed, Diagnostics> {
    for (name, value) in defines {
        check_define(file, name, value)?;
    }
    let (dialect, version_error) = sniff_dialect(file, text);
    if let Some(error) = version_error {
        return Err(error.into());
    }
    let mut predefined = vec![("__VERSION__".to_owned(), dialect.version().to_string())];
    if dialect == Dialect::Es100 {
        predefined.push(("GL_ES".to_owned(), "1".to_owned()));
        predefined.push(("GL_FRAGMENT_PRECISION_HIGH".to_owned(), "1".to_owned()));
    }
    predefined.extend(defines.iter().cloned());
    let pp = Expansion::new(file, text, &predefined).map_err(|(name, error)| {
        Diagnostic::error(
            file,
            format!("invalid -D value for `{name}`: {}", describe(&error)),
        )
    })?;
    let directives = pp.directives().to_vec();
    let mut raw = Vec::new();
    for item in pp {
        let token = match item {
            Ok(token) => token,
            Err(Stop::Preprocessor(error, location)) => {
                return Err(pp_error(file, text, &error, location).into())
            }
            Err(Stop::Budget(diag)) => return Err(diag.into()),
        };
        match token.value {
            TokenValue::Version(version) => {
                if !version.is_first_directive {
                    let span = span_of(text, token.location);
                    return Err(Diagnostic::error(
                        file,
                        "`#version` must come before anything else but comments",
                    )
                    .with_span(span)
                    .with_label("too late")
                    .into());
                }
            }
            // Extensions only unlock what halfway's output has anyway (derivatives, LOD and
            // gradient lookups, several outputs); pragmas (optimize, debug, STDGL) change nothing.
            TokenValue::Extension(_) | TokenValue::Pragma(_) => {}
            TokenValue::Ident(name) => raw.push((Kind::Ident, name, token.location)),
            TokenValue::Punct(p) => {
                raw.push((Kind::Punct(p), punct_str(p).to_owned(), token.location))
            }
            TokenValue::Integer(i) => {
                let text = if i.signed {
                    i.value.to_string()
                } else {
                    format!("{}u", i.value)
                };
                raw.push((Kind::Int, text, token.location));
            }
            TokenValue::Float(f) => {
                if !f.value.is_finite() {
                    let span = span_of(text, token.location);
                    return Err(
                        Diagnostic::error(file, "floating-point literal out of range")
                            .with_span(span)
                            .with_label("not a finite 32-bit float")
                            .into(),
                    );
                }
                raw.push((Kind::Float, format!("{:?}", f.value), token.location));
            }
        }
    }
    let lines = Lines::new(text);
    let tokens = locate(text, &directives, &lines, raw);
    Ok(Preprocessed {
        dialect,
        tokens,
        lines,
    })
}

/// Tells direct tokens from expanded ones and gives every token its span (module docs).
fn locate(
    text: &str,
    directives: &[Range<usize>],
    lines: &Lines,
    raw: Vec<(Kind, String, Location)>,
) -> Vec<Tok> {
    let mut high_water = 0usize;
    let mut direct = Vec::with_capacity(raw.len());
    for (kind, word, location) in &raw {
        let (start, end) = (location.start as usize, location.end as usize);
        let i = directives.partition_point(|d| d.end <= start);
        let in_directive = directives.get(i).is_some_and(|d| d.start <= start);
        let matches = end <= text.len()
            && start >= high_water
            && text.is_char_boundary(start)
            && text.is_char_boundary(end)
            && match kind {
                Kind::Ident | Kind::Punct(_) => &text[start..end] == word,
                Kind::Int | Kind::Float => {
                    text[start..end].starts_with(|c: char| c.is_ascii_digit() || c == '.')
                }
            };
        let is_direct = matches && !in_directive;
        if is_direct {
            high_water = end;
        }
        direct.push(is_direct);
    }
    let mut tokens = Vec::with_capacity(raw.len());
    let mut prev_end = 0usize;
    for (i, (kind, word, location)) in raw.into_iter().enumerate() {
        let span = if direct[i] {
            let (start, end) = (location.start as usize, location.end as usize);
            prev_end = end;
            start..end
        } else {
            invocation_span(text, directives, prev_end)
        };
        // Direct numbers keep their spelling (hex, exponents, suffixes).
        let word = if direct[i] && matches!(kind, Kind::Int | Kind::Float) {
            text[span.clone()].to_owned()
        } else {
            word
        };
        tokens.push(Tok {
            kind,
            text: word,
            line: lines.line_of(span.start),
            span,
            direct: direct[i],
        });
    }
    tokens
}

/// The dialect, from the first item a define-less pp-rs pass yields: `#version` must be the
/// first directive, so if the file has a valid one, it is that item. The real pass needs the
/// answer before it starts (it defines `GL_ES` only for ES).
fn sniff_dialect(file: &str, text: &str) -> (Dialect, Option<Diagnostic>) {
    let first = Preprocessor::new(text).next();
    let Some(Ok(token)) = first else {
        return (Dialect::Es100, None);
    };
    let TokenValue::Version(version) = token.value else {
        return (Dialect::Es100, None);
    };
    let words: Vec<String> = version
        .tokens
        .iter()
        .map(|t| match &t.value {
            TokenValue::Integer(i) => i.value.to_string(),
            TokenValue::Ident(s) => s.clone(),
            other => format!("{other:?}"),
        })
        .collect();
    let end = version
        .tokens
        .last()
        .map_or(token.location.end, |t| t.location.end);
    let span = byte_span(text, token.location.start, end);
    let dialect = match words
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        ["100"] | ["100", "es"] => Some(Dialect::Es100),
        ["110"] => Some(Dialect::Desktop110),
        ["120"] => Some(Dialect::Desktop120),
        _ => None,
    };
    match dialect {
        Some(d) => (d, None),
        None => (
            Dialect::Es100,
            Some(
                Diagnostic::error(
                    file,
                    format!("`#version {}` is not a legacy GLSL version", words.join(" ")),
                )
                .with_span(span)
                .with_label("expected 100, 110 or 120")
                .with_note("halfway's legacy lowering reads GLSL ES 1.00 (`#version 100` or none) and GLSL 1.10/1.20; GLSL 440-460 goes to naga directly"),
            ),
        ),
    }
}

fn span_of(text: &str, location: Location) -> Range<usize> {
    byte_span(text, location.start, location.end)
}

fn byte_span(text: &str, start: u32, end: u32) -> Range<usize> {
    let start = floor_char_boundary(text, start as usize);
    let end = floor_char_boundary(text, (end as usize).max(start));
    start..end
}

fn pp_error(file: &str, text: &str, error: &PreprocessorError, location: Location) -> Diagnostic {
    let span = span_of(text, location);
    let mut diag = Diagnostic::error(file, format!("preprocessor: {}", describe(error)));
    // Errors inside -D values carry locations in the value string: keep them placeless
    // rather than pointing at unrelated text.
    if (location.end as usize) <= text.len() {
        diag = diag.with_span(span);
    }
    if matches!(error, PreprocessorError::UnfinishedBlock) {
        diag = diag.with_label("this block has no `#endif`");
    }
    diag
}

fn describe(error: &PreprocessorError) -> String {
    use PreprocessorError as E;
    match error {
        E::IntegerOverflow => "integer literal too large".into(),
        E::FloatParsingError => "invalid floating-point literal".into(),
        E::UnexpectedCharacter => "unexpected character".into(),
        E::UnexpectedToken(t) => format!("unexpected token {}", token_name(t)),
        E::UnexpectedHash => "unexpected `#`".into(),
        E::UnexpectedNewLine => "unexpected end of line".into(),
        E::UnexpectedEndOfInput => "unexpected end of input".into(),
        E::TooFewDefineArguments => "too few macro arguments".into(),
        E::TooManyDefineArguments => "too many macro arguments".into(),
        E::ErrorDirective => "`#error` directive".into(),
        E::DuplicateParameter => "duplicate macro parameter".into(),
        E::UnknownDirective => "unknown directive".into(),
        E::DefineRedefined => "macro redefined differently".into(),
        E::ElifOutsideOfBlock => "`#elif` without `#if`".into(),
        E::ElseOutsideOfBlock => "`#else` without `#if`".into(),
        E::EndifOutsideOfBlock => "`#endif` without `#if`".into(),
        E::ElifAfterElse => "`#elif` after `#else`".into(),
        E::MoreThanOneElse => "more than one `#else`".into(),
        E::UnfinishedBlock => "unterminated `#if`/`#ifdef` block".into(),
        E::LineOverflow => "`#line` number out of range".into(),
        E::NotSupported16BitLiteral => "16-bit literals are not supported".into(),
        E::NotSupported64BitLiteral => "64-bit literals are not supported".into(),
        E::MacroNotDefined => "macro not defined".into(),
        E::RecursionLimitReached => "macro recursion limit reached".into(),
        E::DivisionByZero => "division by zero in `#if`".into(),
        E::RemainderByZero => "remainder by zero in `#if`".into(),
    }
}

fn token_name(t: &TokenValue) -> String {
    match t {
        TokenValue::Ident(s) => format!("`{s}`"),
        TokenValue::Integer(i) => format!("`{}`", i.value),
        TokenValue::Float(f) => format!("`{}`", f.value),
        TokenValue::Punct(p) => format!("`{}`", punct_str(*p)),
        TokenValue::Version(_) => "`#version`".into(),
        TokenValue::Extension(_) => "`#extension`".into(),
        TokenValue::Pragma(_) => "`#pragma`".into(),
    }
}

pub fn punct_str(p: Punct) -> &'static str {
    use Punct as P;
    match p {
        P::AddAssign => "+=",
        P::SubAssign => "-=",
        P::MulAssign => "*=",
        P::DivAssign => "/=",
        P::ModAssign => "%=",
        P::LeftShiftAssign => "<<=",
        P::RightShiftAssign => ">>=",
        P::AndAssign => "&=",
        P::XorAssign => "^=",
        P::OrAssign => "|=",
        P::Increment => "++",
        P::Decrement => "--",
        P::LogicalAnd => "&&",
        P::LogicalOr => "||",
        P::LogicalXor => "^^",
        P::LessEqual => "<=",
        P::GreaterEqual => ">=",
        P::EqualEqual => "==",
        P::NotEqual => "!=",
        P::LeftShift => "<<",
        P::RightShift => ">>",
        P::LeftBrace => "{",
        P::RightBrace => "}",
        P::LeftParen => "(",
        P::RightParen => ")",
        P::LeftBracket => "[",
        P::RightBracket => "]",
        P::LeftAngle => "<",
        P::RightAngle => ">",
        P::Semicolon => ";",
        P::Comma => ",",
        P::Colon => ":",
        P::Dot => ".",
        P::Equal => "=",
        P::Bang => "!",
        P::Minus => "-",
        P::Tilde => "~",
        P::Plus => "+",
        P::Star => "*",
        P::Slash => "/",
        P::Percent => "%",
        P::Pipe => "|",
        P::Caret => "^",
        P::Ampersand => "&",
        P::Question => "?",
    }
}
