//! The `--uniforms` file: uniform values by the names the shader's source gives them.
//!
//! ```toml
//! tint = [1.0, 0.5, 0.25]          # float, vecN (ivecN, bvecN alike); true/false for bool
//! weights = [0.1, 0.2, 0.7]        # float weights[3]: the elements one after another
//! rot = [[0.0, 1.0], [-1.0, 0.0]]  # mat2: columns (nested lists are flattened in order)
//! [light]                          # struct light { vec3 position; ... }
//! position = [1.0, 1.0, 1.0]
//! [[lamps]]                        # struct lamps[2]: lamps[0].color, lamps[1].color
//! color = [1.0, 0.0, 0.0]
//! ```
//!
//! This is the values part of the feed file ([`crate::feed`]): its `[attributes]` table and
//! its roles (string values) are read by `feed::file`.
//!
//! [`UniformsFile`] keeps where each name stands in the file, so that a name the program does
//! not declare, or a value of the wrong length or kind for its member, is an error pointing at
//! the line of the file that says it (the interface map knows the names and types; the file
//! is the user's to fix).

use std::collections::BTreeMap;
use std::ops::Range;

use crate::uniforms::{self, Value};
use halfway::interface::{UniformBlock, UniformMember};
use halfway::value::{Kind, Scalar};
use halfway::Diagnostic;

/// Uniform values by source name (`tint`, `light.position`, `lamps[1].color`).
pub type Values = BTreeMap<String, Value>;

/// The file's scalars as written, for the core's one value reader ([`halfway::value`]).
fn numbers(v: &toml::Value, out: &mut Vec<Scalar>) -> bool {
    match v {
        toml::Value::Integer(i) => out.push(Scalar::Int(*i)),
        toml::Value::Float(f) => out.push(Scalar::Float(*f)),
        toml::Value::Boolean(b) => out.push(Scalar::Bool(*b)),
        toml::Value::Array(items) => return items.iter().all(|i| numbers(i, out)),
        _ => return false,
    }
    true
}

/// The scalars as written, by source name, as [`flatten`] names them.
type Written = BTreeMap<String, Vec<Scalar>>;

fn flatten(
    file: &str,
    text: &str,
    prefix: &str,
    table: &toml::Table,
    out: &mut Values,
    written: &mut Written,
) -> Result<(), Diagnostic> {
    for (key, value) in table {
        let name = format!("{prefix}{key}");
        if prefix.is_empty() && key == crate::feed::ATTRIBUTES {
            // The attributes' table: the feed's (`feed::file`), not uniforms.
            continue;
        }
        match value {
            // A role (`u_mvp = "model_view_projection"`): the feed's too.
            toml::Value::String(_) => {}
            toml::Value::Table(t) => flatten(file, text, &format!("{name}."), t, out, written)?,
            toml::Value::Array(items)
                if !items.is_empty() && items.iter().all(toml::Value::is_table) =>
            {
                for (i, item) in items.iter().enumerate() {
                    if let toml::Value::Table(t) = item {
                        flatten(file, text, &format!("{name}[{i}]."), t, out, written)?;
                    }
                }
            }
            _ => {
                let mut list = Vec::new();
                if !numbers(value, &mut list) || list.is_empty() {
                    let diag = Diagnostic::error(
                        file,
                        format!("uniform `{name}`: expected a number, a boolean or a list of them"),
                    );
                    return Err(match crate::locate::first_word(text, key) {
                        Some(span) => diag.with_span(span),
                        None => diag,
                    });
                }
                out.insert(
                    name.clone(),
                    Value::Floats(list.iter().map(|s| s.number()).collect()),
                );
                written.insert(name, list);
            }
        }
    }
    Ok(())
}

/// Reads a uniforms file; errors are located in it.
pub fn from_toml(file: &str, text: &str) -> Result<Values, Diagnostic> {
    read(file, text).map(|(values, _)| values)
}

fn read(file: &str, text: &str) -> Result<(Values, Written), Diagnostic> {
    let table: toml::Table = toml::from_str(text).map_err(|e| {
        let diag = Diagnostic::error(file, format!("invalid uniforms file: {}", e.message()));
        match e.span() {
            Some(span) => diag.with_span(span),
            None => diag,
        }
    })?;
    let mut out = Values::new();
    let mut written = Written::new();
    flatten(file, text, "", &table, &mut out, &mut written)?;
    Ok((out, written))
}

/// A uniforms file read for a user's program: its values, and the span of each name's key,
/// for errors located in the file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UniformsFile {
    /// How diagnostics name the file (its path).
    pub file: String,
    /// The values by source name, as [`from_toml`] reads them.
    pub values: Values,
    /// The file's text: errors carry their line and column, so they print located wherever
    /// they are shown.
    text: String,
    spans: BTreeMap<String, Range<usize>>,
    written: Written,
}

impl UniformsFile {
    /// Reads a uniforms file ([`from_toml`]) and where its names stand.
    pub fn from_toml(file: &str, text: &str) -> Result<UniformsFile, Diagnostic> {
        let (values, written) = read(file, text).map_err(|mut d| {
            d.line_col = d.line_col(text);
            d
        })?;
        let mut spans = BTreeMap::new();
        // `from_toml` has parsed the same text, so this parse succeeds.
        if let Ok(doc) = toml::de::DeTable::parse(text) {
            key_spans("", doc.get_ref(), &mut spans);
        }
        Ok(UniformsFile {
            file: file.to_owned(),
            values,
            text: text.to_owned(),
            spans,
            written,
        })
    }

    /// Checks every value against the member of `blocks` it names: the name must be one of
    /// the program's uniforms, and the value must have the member's number of components
    /// (times its array length) and, for int, uint and bool members, whole numbers in range.
    pub fn check(&self, blocks: &[UniformBlock]) -> Result<(), Diagnostic> {
        let members: Vec<&UniformMember> = blocks.iter().flat_map(|b| &b.members).collect();
        for (name, value) in &self.values {
            let Some(member) = members.iter().find(|m| m.name == *name) else {
                let known = members
                    .iter()
                    .map(|m| format!("`{}`", m.name))
                    .collect::<Vec<_>>()
                    .join(", ");
                return Err(self
                    .located(name, format!("the program has no uniform `{name}`"))
                    .with_note(format!("its uniforms: {known}")));
            };
            let (Value::Floats(_), Some(numbers)) = (value, self.written.get(name)) else {
                continue;
            };
            self.check_member(name, member, numbers)?;
        }
        Ok(())
    }

    fn check_member(
        &self,
        name: &str,
        member: &UniformMember,
        numbers: &[Scalar],
    ) -> Result<(), Diagnostic> {
        let ty = &member.ty;
        let (kind, per) = match (uniforms::vector_shape(ty), uniforms::matrix_shape(ty)) {
            (Some((kind, n)), _) => (kind, n),
            (None, Some((cols, rows))) => ('f', (cols * rows) as usize),
            (None, None) => {
                return Err(self.located(
                    name,
                    format!("uniform `{name}` has type {ty}, which a uniforms file cannot set"),
                ))
            }
        };
        let len = member.array_len.unwrap_or(1) as usize;
        let what = match member.array_len {
            Some(n) => format!("{ty}[{n}]"),
            None => ty.clone(),
        };
        if numbers.len() != per * len {
            return Err(self.located(
                name,
                format!(
                    "uniform `{name}` is a {what}: it takes {} number(s), the file gives {}",
                    per * len,
                    numbers.len()
                ),
            ));
        }
        let kind = match kind {
            'i' => Kind::Int,
            'u' => Kind::Uint,
            'b' => Kind::Bool,
            _ => Kind::Float,
        };
        if let Some(Err(why)) = numbers.iter().map(|x| x.read_as(kind)).find(Result::is_err) {
            return Err(self.located(name, format!("uniform `{name}` is a {what}: {why}")));
        }
        Ok(())
    }

    /// An error about `name`, pointing at its key in the file where the file has it (for a
    /// caller's own checks of a value, as `halfway bench`'s).
    pub fn located(&self, name: &str, message: String) -> Diagnostic {
        let mut diag = Diagnostic::error(&self.file, message);
        if let Some(span) = self.spans.get(name) {
            diag = diag.with_span(span.clone());
            diag.line_col = diag.line_col(&self.text);
        }
        diag
    }
}

/// The span of every leaf's key, by the flattened name [`from_toml`] gives its value.
fn key_spans(
    prefix: &str,
    table: &toml::de::DeTable<'_>,
    out: &mut BTreeMap<String, Range<usize>>,
) {
    for (key, value) in table {
        let name = format!("{prefix}{}", key.get_ref());
        match value.get_ref() {
            toml::de::DeValue::Table(t) => key_spans(&format!("{name}."), t, out),
            toml::de::DeValue::Array(items)
                if !items.is_empty()
                    && items
                        .iter()
                        .all(|i| matches!(i.get_ref(), toml::de::DeValue::Table(_))) =>
            {
                for (i, item) in items.iter().enumerate() {
                    if let toml::de::DeValue::Table(t) = item.get_ref() {
                        key_spans(&format!("{name}[{i}]."), t, out);
                    }
                }
            }
            _ => {
                out.insert(name, key.span());
            }
        }
    }
}
