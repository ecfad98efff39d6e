//! GL's compile log as located diagnostics. Mesa writes `0:LINE(COLUMN): error: MESSAGE`
//! (string 0, 1-based line and column); other drivers write `ERROR: 0:LINE: MESSAGE`. Both
//! become diagnostics pointing into the text GL compiled; a line neither shape matches is
//! kept whole as an unlocated diagnostic, so nothing GL said is lost.

use halfway::{Diagnostic, Diagnostics};

/// The byte offset of 1-based `line`, `column` (characters) in `text`.
fn offset(text: &str, line: usize, column: usize) -> Option<usize> {
    let start = if line <= 1 {
        0
    } else {
        text.match_indices('\n').nth(line - 2)?.0 + 1
    };
    let rest = &text[start..];
    let line_len = rest.find('\n').unwrap_or(rest.len());
    let within = rest[..line_len]
        .char_indices()
        .nth(column.saturating_sub(1))
        .map_or(line_len, |(i, _)| i);
    Some(start + within)
}

/// (line, column, message) of one log line, if it has a place.
fn parse_line(line: &str) -> Option<(usize, usize, String)> {
    let line = line.trim();
    // Mesa: 0:12(5): error: ...
    if let Some((place, message)) = line.split_once("): ") {
        let (_, place) = place.split_once(':')?;
        let (l, c) = place.split_once('(')?;
        let message = message
            .strip_prefix("error: ")
            .unwrap_or(message)
            .to_owned();
        return Some((l.parse().ok()?, c.parse().ok()?, message));
    }
    // Others: ERROR: 0:12: ...
    let rest = line.strip_prefix("ERROR: ")?;
    let mut parts = rest.splitn(3, ':');
    let _string = parts.next()?;
    let l = parts.next()?.trim().parse().ok()?;
    Some((l, 1, parts.next()?.trim().to_owned()))
}

/// Every error in `log` as a diagnostic in `file`, whose text is `text`.
pub fn compile_log(file: &str, text: &str, log: &str) -> Diagnostics {
    let mut out = Vec::new();
    for line in log.lines().filter(|l| !l.trim().is_empty()) {
        let lower = line.to_ascii_lowercase();
        if !lower.contains("error") {
            continue;
        }
        let diag = match parse_line(line) {
            Some((l, c, message)) => {
                let d = Diagnostic::error(file, format!("GL: {message}"));
                match offset(text, l, c) {
                    Some(at) => d.with_span(at..(at + 1).min(text.len()).max(at)),
                    None => d,
                }
            }
            None => Diagnostic::error(file, format!("GL: {}", line.trim())),
        };
        out.push(diag);
    }
    if out.is_empty() {
        out.push(Diagnostic::error(
            file,
            format!("GL cannot compile the shader: {}", log.trim()),
        ));
    }
    Diagnostics(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mesa_lines_are_located() {
        let text = "void main() {\n  gl_FragColor = vec4(x);\n}\n";
        let log = "0:2(23): error: `x' undeclared\n";
        let d = compile_log("a.frag", text, log);
        assert_eq!(d.0.len(), 1);
        assert_eq!(d.0[0].line_col(text), Some((2, 23)));
        assert!(d.0[0].message.contains("`x' undeclared"));
    }
}
