//! The feed file: uniform values (read by [`crate::values`]), uniform roles, and the
//! `[attributes]` table, each checked against the program with errors located at the key.

use std::collections::BTreeMap;

use super::roles::{self, Role};
use super::streams::{self, Stream};
use super::ATTRIBUTES;
use crate::values::UniformsFile;
use halfway::interface::{Attribute, UniformBlock};
use halfway::Diagnostic;

/// A feed file read for a user's program (format: [`crate::feed`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FeedFile {
    /// The uniform values by source name, with where each key stands.
    pub uniforms: UniformsFile,
    /// Uniforms bound to a scene value, by source name.
    pub roles: BTreeMap<String, Role>,
    /// Attributes bound to a stream, by source name.
    pub attributes: BTreeMap<String, Stream>,
    /// Every uniform must get a value from the file, the scene or a role: one left at GL's
    /// initial 0 is an error, not a note (`--strict`).
    pub strict: bool,
}

impl FeedFile {
    /// Reads a feed file; a malformed value, an unknown role or an unknown stream is an
    /// error located at its key.
    pub fn from_toml(file: &str, text: &str) -> Result<FeedFile, Diagnostic> {
        let uniforms = UniformsFile::from_toml(file, text)?;
        // `UniformsFile::from_toml` has parsed the same text, so this parse succeeds.
        let table: toml::Table = toml::from_str(text).unwrap_or_default();
        let mut feed = FeedFile {
            uniforms,
            ..FeedFile::default()
        };
        feed.read_roles("", &table)?;
        match table.get(ATTRIBUTES) {
            None => {}
            Some(toml::Value::Table(t)) => {
                for (name, value) in t {
                    let stream = feed.stream(name, value)?;
                    feed.attributes.insert(name.clone(), stream);
                }
            }
            Some(_) => {
                return Err(feed.uniforms.located(
                    ATTRIBUTES,
                    format!(
                        "`{ATTRIBUTES}` is a table: `[{ATTRIBUTES}]` then `a_color = \"color\"`"
                    ),
                ))
            }
        }
        Ok(feed)
    }

    /// The roles among the uniforms' keys (string values), by flattened name.
    fn read_roles(&mut self, prefix: &str, table: &toml::Table) -> Result<(), Diagnostic> {
        for (key, value) in table {
            let name = format!("{prefix}{key}");
            match value {
                toml::Value::Table(_) if prefix.is_empty() && key == ATTRIBUTES => {}
                toml::Value::Table(t) => self.read_roles(&format!("{name}."), t)?,
                toml::Value::Array(items) => {
                    for (i, item) in items.iter().enumerate() {
                        if let toml::Value::Table(t) = item {
                            self.read_roles(&format!("{name}[{i}]."), t)?;
                        }
                    }
                }
                toml::Value::String(role) => {
                    let role = Role::named(role).ok_or_else(|| {
                        self.uniforms
                            .located(
                                &name,
                                format!("uniform `{name}`: no role is called `{role}`"),
                            )
                            .with_note(format!("the roles: {}", roles::names()))
                    })?;
                    self.roles.insert(name, role);
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// The stream an `[attributes]` entry names.
    fn stream(&self, name: &str, value: &toml::Value) -> Result<Stream, Diagnostic> {
        let key = format!("{ATTRIBUTES}.{name}");
        let bad = |why: String| {
            self.uniforms
                .located(&key, format!("attribute `{name}`: {why}"))
                .with_note(format!("the streams: {}", streams::NAMES))
        };
        let number = |v: &toml::Value| match v {
            toml::Value::Integer(i) => Some(*i as f64),
            toml::Value::Float(f) if f.is_finite() => Some(*f),
            _ => None,
        };
        let list = |items: &[toml::Value]| -> Option<Vec<f64>> {
            let v: Option<Vec<f64>> = items.iter().map(number).collect();
            v.filter(|v| (1..=4).contains(&v.len()))
        };
        match value {
            toml::Value::String(s) => {
                Stream::named(s).ok_or_else(|| bad(format!("no stream is called `{s}`")))
            }
            toml::Value::Integer(_) | toml::Value::Float(_) => {
                Ok(Stream::Constant(vec![number(value).ok_or_else(|| {
                    bad("the constant is not finite".into())
                })?]))
            }
            toml::Value::Array(items) if items.iter().all(toml::Value::is_array) => items
                .iter()
                .map(|i| i.as_array().and_then(|a| list(a)))
                .collect::<Option<Vec<_>>>()
                .filter(|v| !v.is_empty())
                .map(Stream::PerVertex)
                .ok_or_else(|| bad("each vertex takes a list of 1 to 4 finite numbers".into())),
            toml::Value::Array(items) => list(items)
                .map(Stream::Constant)
                .ok_or_else(|| bad("a constant is a list of 1 to 4 finite numbers".into())),
            _ => Err(bad(
                "expected a stream's name, a constant or per-vertex lists".into(),
            )),
        }
    }

    /// Checks the file against the program: every uniform value by [`UniformsFile::check`],
    /// every role's uniform present and of a type the role fits. Attributes the file names
    /// that the program lacks are warnings (a file shared by several programs is no
    /// mistake), returned for the caller to show.
    pub fn check(
        &self,
        blocks: &[UniformBlock],
        attributes: &[Attribute],
    ) -> Result<Vec<Diagnostic>, Diagnostic> {
        self.uniforms.check(blocks)?;
        let members: Vec<_> = blocks.iter().flat_map(|b| &b.members).collect();
        for (name, role) in &self.roles {
            let Some(member) = members.iter().find(|m| m.name == *name) else {
                let known: Vec<String> = members.iter().map(|m| format!("`{}`", m.name)).collect();
                return Err(self
                    .uniforms
                    .located(name, format!("the program has no uniform `{name}`"))
                    .with_note(format!("its uniforms: {}", known.join(", "))));
            };
            if member.array_len.is_some() || !role.types().contains(&member.ty.as_str()) {
                return Err(self.uniforms.located(
                    name,
                    format!(
                        "uniform `{name}` is a {}{}: the role `{}` takes {}",
                        member.ty,
                        member
                            .array_len
                            .map(|n| format!("[{n}]"))
                            .unwrap_or_default(),
                        role.name(),
                        role.types().join(" or ")
                    ),
                ));
            }
        }
        let mut warnings = Vec::new();
        for name in self.attributes.keys() {
            if !attributes.iter().any(|a| a.name == *name) {
                let known: Vec<String> =
                    attributes.iter().map(|a| format!("`{}`", a.name)).collect();
                let mut d = self
                    .uniforms
                    .located(
                        &format!("{ATTRIBUTES}.{name}"),
                        format!("the program has no attribute `{name}`; the entry is not used"),
                    )
                    .with_note(format!("its attributes: {}", known.join(", ")));
                d.severity = halfway::Severity::Warning;
                warnings.push(d);
            }
        }
        Ok(warnings)
    }
}
