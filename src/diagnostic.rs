//! Located errors, shared by every stage of the pipeline.
//!
//! Every failure a user can cause ends as a [`Diagnostic`]: a message, the file it belongs to,
//! and (where known) the byte range in that file's original text. Front ends that rewrite
//! source (the legacy lowering) map their spans back to the original before they return, so a
//! diagnostic always points at what the user wrote. Rendering goes through
//! `codespan-reporting`, after a one-line `path:line:col: error: message` header that editors
//! and scripts can match.

use std::ops::Range;

use codespan_reporting::diagnostic::{Diagnostic as CsDiagnostic, Label};
use codespan_reporting::files::SimpleFile;
use codespan_reporting::term::{self, termcolor};

mod line_directives;
pub(crate) use line_directives::LineDirectives;

/// Maps a span in the text a parser saw to a span in the user's file (the legacy lowering's
/// source map, SPIR-V's line map): what every stage that reports on a module's spans takes,
/// from the front ends to the back ends' support checks, so that each diagnostic points at
/// what the user wrote.
pub type SpanMap<'a> = &'a (dyn Fn(Range<usize>) -> Option<Range<usize>> + Sync);

/// The identity [`SpanMap`], for parsers that read the user's file as written.
pub fn same_span(span: Range<usize>) -> Option<Range<usize>> {
    Some(span)
}

/// How bad a diagnostic is. Only errors fail a translation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// Fails the step.
    Error,
    /// Reported; the step goes on.
    Warning,
    /// Extra information.
    Note,
}

/// One located message about one input file.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Diagnostic {
    /// How bad it is.
    pub severity: Severity,
    /// What went wrong, in one line.
    pub message: String,
    /// The name the user knows the file by (a path, `<stdin>`, or an embedded shader's name).
    pub file: String,
    /// Byte range in the file's original text; `None` when the error has no place (an empty
    /// file, a missing entry point, an I/O error).
    pub span: Option<Range<usize>>,
    /// Text under the caret; empty for none.
    pub label: String,
    /// Further lines printed after the excerpt (hints, the failing stage, ...).
    pub notes: Vec<String>,
    /// 1-based line and column of the span's start, once known ([`Diagnostics::located`]):
    /// what `Display` prints, where no source text is at hand.
    #[serde(skip)]
    pub line_col: Option<(usize, usize)>,
}

impl Diagnostic {
    /// An error about `file`, without a place yet.
    pub fn error(file: impl Into<String>, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Error,
            message: message.into(),
            file: file.into(),
            span: None,
            label: String::new(),
            notes: Vec::new(),
            line_col: None,
        }
    }

    /// A warning about `file`, without a place yet.
    pub fn warning(file: impl Into<String>, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Warning,
            ..Diagnostic::error(file, message)
        }
    }

    /// Places it at `span`, a byte range in the file's original text.
    pub fn with_span(mut self, span: Range<usize>) -> Self {
        self.span = Some(span);
        self
    }

    /// Sets the text under the caret.
    pub fn with_label(mut self, label: impl Into<String>) -> Self {
        self.label = label.into();
        self
    }

    /// Adds a note printed after the excerpt.
    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    /// 1-based line and column (in characters) of the span's start in `text`.
    pub fn line_col(&self, text: &str) -> Option<(usize, usize)> {
        let start = self.span.as_ref()?.start.min(text.len());
        let start = floor_char_boundary(text, start);
        let before = &text[..start];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let col = text[line_start..start].chars().count() + 1;
        Some((line, col))
    }

    /// `path:line:col: error: message`, then a source excerpt, then the notes. `text` is the
    /// original source of `self.file` (empty when it has none, e.g. binary SPIR-V).
    pub fn render(&self, text: &str, color: bool) -> String {
        let severity = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
            Severity::Note => "note",
        };
        let message = cut_long_words(&self.message);
        let mut out = match self.line_col(text) {
            Some((line, col)) => {
                format!("{}:{line}:{col}: {severity}: {message}\n", self.file)
            }
            None => format!("{}: {severity}: {message}\n", self.file),
        };
        if let Some(span) = self.span.clone().filter(|_| !text.is_empty()) {
            out.push_str(&self.excerpt(text, span, color));
        }
        for note in &self.notes {
            out.push_str(&format!("  = note: {}\n", cut_long_words(note)));
        }
        out
    }

    fn excerpt(&self, text: &str, span: Range<usize>, color: bool) -> String {
        // codespan wants char boundaries and a span inside the text; clamp, never panic.
        let original = text;
        let (text, span) = cut_long_line(text, span);
        let cut = matches!(text, std::borrow::Cow::Owned(_));
        let text = text.replace('\0', "\u{2400}");
        let start = floor_char_boundary(&text, span.start.min(text.len()));
        let end = floor_char_boundary(&text, span.end.clamp(start, text.len()));
        let file = SimpleFile::new(self.file.as_str(), text.as_str());
        let diag = CsDiagnostic::<()>::new(match self.severity {
            Severity::Error => codespan_reporting::diagnostic::Severity::Error,
            Severity::Warning => codespan_reporting::diagnostic::Severity::Warning,
            Severity::Note => codespan_reporting::diagnostic::Severity::Note,
        })
        .with_labels(vec![
            Label::primary((), start..end).with_message(cut_long_words(&self.label))
        ]);
        let mut buffer = if color {
            termcolor::Buffer::ansi()
        } else {
            termcolor::Buffer::no_color()
        };
        let config = term::Config {
            display_style: term::DisplayStyle::Rich,
            ..term::Config::default()
        };
        if term::emit_to_write_style(&mut buffer, &config, &file, &diag).is_err() {
            return String::new();
        }
        let mut rendered = String::from_utf8_lossy(buffer.as_slice()).into_owned();
        if cut {
            // codespan counted the column in the cut line; say the real one.
            if let (Some((line, col)), Some((_, cut_col))) =
                (self.line_col(original), cut_line_col(&text, start))
            {
                rendered = rendered.replacen(
                    &format!("{}:{line}:{cut_col}", self.file),
                    &format!("{}:{line}:{col}", self.file),
                    1,
                );
            }
        }
        // The first line codespan prints is a bare severity word: our header already said it.
        rendered
            .split_once('\n')
            .map(|(_, rest)| rest.to_owned())
            .unwrap_or(rendered)
    }
}

/// Longest word (a run without spaces) a message, label or note shows whole, in characters.
pub const MESSAGE_WORD_MAX: usize = 80;

/// `text` with each word longer than [`MESSAGE_WORD_MAX`] cut to its start and a `…`, as
/// excerpts cut long lines: parsers repeat the offending token in their messages, and a
/// 20 MB identifier must not make a 20 MB message.
pub fn cut_long_words(text: &str) -> std::borrow::Cow<'_, str> {
    let long = |w: &str| w.len() > MESSAGE_WORD_MAX && w.chars().count() > MESSAGE_WORD_MAX;
    if !text.split(char::is_whitespace).any(long) {
        return std::borrow::Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(MESSAGE_WORD_MAX * 4);
    let mut rest = text;
    while !rest.is_empty() {
        let word_len = rest.find(char::is_whitespace).unwrap_or(rest.len());
        let (word, after) = rest.split_at(word_len);
        if long(word) {
            let keep: String = word.chars().take(MESSAGE_WORD_MAX - 1).collect();
            out.push_str(&keep);
            out.push('…');
        } else {
            out.push_str(word);
        }
        let space_len = after
            .find(|c: char| !c.is_whitespace())
            .unwrap_or(after.len());
        out.push_str(&after[..space_len]);
        rest = &after[space_len..];
    }
    std::borrow::Cow::Owned(out)
}

/// 1-based line and column of byte `at` in `text`.
fn cut_line_col(text: &str, at: usize) -> Option<(usize, usize)> {
    Diagnostic::error("", "").with_span(at..at).line_col(text)
}

/// Longest source line an excerpt shows whole, in bytes; a longer one is cut around the span.
pub const EXCERPT_LINE_MAX: usize = 240;

/// The text and span an excerpt is drawn from. When the span's line is longer than
/// [`EXCERPT_LINE_MAX`] (minified or generated code, a million-character line), only a window
/// around the span is kept, between `…` marks, so that the message stays small. The lines
/// before it are kept as empty lines, so that codespan still prints the right line number.
fn cut_long_line(text: &str, span: Range<usize>) -> (std::borrow::Cow<'_, str>, Range<usize>) {
    let start = floor_char_boundary(text, span.start);
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    if line_end - line_start <= EXCERPT_LINE_MAX {
        return (std::borrow::Cow::Borrowed(text), span);
    }
    let margin = EXCERPT_LINE_MAX / 3;
    let end = floor_char_boundary(text, span.end.clamp(start, line_end));
    let end = end.min(floor_char_boundary(
        text,
        start + EXCERPT_LINE_MAX - 2 * margin,
    ));
    let from = floor_char_boundary(text, start.saturating_sub(margin).max(line_start));
    let to = floor_char_boundary(text, (end + margin).min(line_end));
    let newlines = text[..line_start].matches('\n').count();
    let mut cut = "\n".repeat(newlines);
    if from > line_start {
        cut.push('…');
    }
    let at = cut.len();
    cut.push_str(&text[from..to]);
    if to < line_end {
        cut.push('…');
    }
    (
        std::borrow::Cow::Owned(cut),
        at + (start - from)..at + (end - from),
    )
}

/// All the diagnostics of one failed step; never empty.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostics(pub Vec<Diagnostic>);

impl Diagnostics {
    /// Renders every diagnostic against `text`, the original source of the file they are about.
    pub fn render(&self, text: &str, color: bool) -> String {
        self.0.iter().map(|d| d.render(text, color)).collect()
    }

    /// The first diagnostic's message.
    pub fn first_message(&self) -> &str {
        self.0.first().map_or("", |d| d.message.as_str())
    }

    /// Records line and column for the diagnostics about `file`, from its original `text`,
    /// so that [`Display`](std::fmt::Display) keeps the location without the text.
    /// Where a `#line` directive renumbers the line, a note gives the logical position too.
    pub fn located(mut self, file: &str, text: &str) -> Self {
        if text.is_empty() {
            return self;
        }
        let directives = LineDirectives::find(text);
        for d in self.0.iter_mut().filter(|d| d.file == file) {
            let first = d.line_col.is_none();
            d.line_col = d.line_col.or_else(|| d.line_col(text));
            let note = d.line_col.filter(|_| first && !directives.is_empty());
            if let Some(note) = note.and_then(|(line, _)| directives.note(line)) {
                d.notes.push(note);
            }
        }
        self
    }
}

impl From<Diagnostic> for Diagnostics {
    fn from(d: Diagnostic) -> Self {
        Diagnostics(vec![d])
    }
}

impl std::fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for d in &self.0 {
            let message = cut_long_words(&d.message);
            match d.line_col {
                Some((line, col)) => writeln!(f, "{}:{line}:{col}: {message}", d.file)?,
                None => writeln!(f, "{}: {message}", d.file)?,
            }
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostics {}

/// `str::floor_char_boundary` is unstable; spans from tools may land inside a UTF-8 sequence.
pub fn floor_char_boundary(text: &str, mut index: usize) -> usize {
    index = index.min(text.len());
    while !text.is_char_boundary(index) {
        index -= 1;
    }
    index
}
