//! `#line` directives: the logical positions a preprocessor reports against the physical
//! lines of the file the user wrote.
//!
//! glslang numbers its errors by logical line (and source-string number, which `#line L S`
//! sets), so a log line must be taken back to a physical line before halfway can point at it;
//! every diagnostic is placed on the physical line, and where a `#line` applies, the logical
//! position goes in a note, since that is the number the user's own tools print.

/// The `#line` directives of one text, in order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LineDirectives {
    segments: Vec<Segment>,
}

/// The physical lines after one `#line` directive, up to the next.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Segment {
    /// 1-based physical line of the directive itself.
    directive: usize,
    /// The logical number of the line after it.
    logical: i64,
    /// The source-string number it sets, as glslang prints it (a 32-bit signed number).
    string: i64,
}

impl LineDirectives {
    /// Finds the `#line N [S]` directives of `text` (only those with decimal numbers; a `#line`
    /// built by a macro is left to the preprocessor, whose errors then keep their raw place).
    pub fn find(text: &str) -> Self {
        let mut segments: Vec<Segment> = Vec::new();
        for (index, line) in text.lines().enumerate() {
            let Some(rest) = line.trim_start().strip_prefix('#') else {
                continue;
            };
            let Some(args) = rest.trim_start().strip_prefix("line") else {
                continue;
            };
            if !args.starts_with([' ', '\t']) {
                continue;
            }
            let mut numbers = args.split_whitespace().map(|w| w.parse::<u64>().ok());
            let Some(Some(logical)) = numbers.next() else {
                continue;
            };
            let string = match numbers.next() {
                // glslang stores the string number in an `int`: 4294967295 prints as -1.
                Some(Some(s)) => i64::from(s as u32 as i32),
                Some(None) => continue,
                None => segments.last().map_or(0, |s| s.string),
            };
            segments.push(Segment {
                directive: index + 1,
                logical: logical as i64,
                string,
            });
        }
        LineDirectives { segments }
    }

    /// Whether the text has any.
    pub fn is_empty(&self) -> bool {
        self.segments.is_empty()
    }

    /// The 1-based physical line of logical line `logical` of source string `string` (`None`:
    /// any string, for messages that do not say): the first place where the numbers hold,
    /// else `None` (a number no line has, such as glslang's `-1`).
    // Only glslang's log numbers lines logically; the naga-only build has no use for it.
    #[cfg_attr(not(feature = "glslang"), allow(dead_code))]
    pub fn physical(&self, string: Option<i64>, logical: i64) -> Option<usize> {
        let first_end = self.segments.first().map_or(usize::MAX, |s| s.directive);
        let string_is = |s: i64| string.is_none_or(|want| want == s);
        if string_is(0) && logical >= 1 && (logical as u64) < first_end as u64 {
            return Some(logical as usize);
        }
        self.segments.iter().enumerate().find_map(|(i, s)| {
            let end = self
                .segments
                .get(i + 1)
                .map_or(usize::MAX, |next| next.directive);
            let offset = logical.checked_sub(s.logical)?;
            let physical = (s.directive as u64 + 1).checked_add(u64::try_from(offset).ok()?)?;
            (string_is(s.string) && physical < end as u64).then_some(physical as usize)
        })
    }

    /// The logical line and source string of 1-based physical line `physical`, where a
    /// directive before it applies.
    pub fn logical(&self, physical: usize) -> Option<(i64, i64)> {
        let s = self
            .segments
            .iter()
            .rev()
            .find(|s| s.directive < physical)?;
        Some((s.logical + (physical - s.directive - 1) as i64, s.string))
    }

    /// The note a diagnostic on 1-based physical line `physical` gets: where the `#line`
    /// directive puts it.
    pub fn note(&self, physical: usize) -> Option<String> {
        let (logical, string) = self.logical(physical)?;
        let directive = self
            .segments
            .iter()
            .rev()
            .find(|s| s.directive < physical)?;
        Some(format!(
            "`#line` (at line {}) numbers this line {logical} of source string {string}",
            directive.directive
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::LineDirectives;

    #[test]
    fn logical_lines_map_to_physical_lines_and_back() {
        let text = "a\n#line 100\nb\nc\n#line 1 4294967295\nd\n";
        let lines = LineDirectives::find(text);
        assert_eq!(lines.physical(Some(0), 1), Some(1));
        assert_eq!(lines.physical(Some(0), 101), Some(4));
        assert_eq!(lines.physical(Some(-1), 1), Some(6));
        assert_eq!(lines.physical(None, 1), Some(1));
        assert_eq!(lines.physical(Some(0), 103), None);
        assert_eq!(lines.physical(Some(0), -1), None);
        assert_eq!(lines.logical(4), Some((101, 0)));
        assert_eq!(lines.logical(6), Some((1, -1)));
        assert_eq!(lines.logical(1), None);
    }
}
