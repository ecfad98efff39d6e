//! A `[constants]` table of a TOML file as [`Constant`]s: the one reading of it, shared by the
//! runners' scene (`halfway specialize --scene`, in `halfway-run`) and a build script's scene
//! (`halfway::build::Shaders::scene`, naga only), so that both files mean the same.

use std::collections::BTreeMap;

use super::{Constant, Origin};
use crate::diagnostic::Diagnostic;
use crate::value::Scalar;

/// The table's entries as constants, each located at its value in `file` (errors from the
/// pass then point into the file). Values are numbers, booleans, or arrays of them.
pub fn constants(
    file: &str,
    table: &BTreeMap<String, toml::Spanned<toml::Value>>,
) -> Result<Vec<Constant>, Diagnostic> {
    table
        .iter()
        .map(|(name, value)| {
            let components = components(value.get_ref()).ok_or_else(|| {
                Diagnostic::error(
                    file,
                    format!("constant `{name}` must be a number, a boolean or an array of numbers"),
                )
                .with_span(value.span())
            })?;
            Ok(Constant {
                name: name.clone(),
                value: components,
                origin: Some(Origin {
                    file: file.to_owned(),
                    span: Some(value.span()),
                }),
            })
        })
        .collect()
}

/// The table's value as written: each component is read for its type by the pass
/// ([`crate::value`]), where a boolean for a float or an int out of range is refused.
fn components(value: &toml::Value) -> Option<Vec<Scalar>> {
    let scalar = |v: &toml::Value| match v {
        toml::Value::Float(f) => Some(Scalar::Float(*f)),
        toml::Value::Integer(i) => Some(Scalar::Int(*i)),
        toml::Value::Boolean(b) => Some(Scalar::Bool(*b)),
        _ => None,
    };
    match value {
        toml::Value::Array(items) => items.iter().map(scalar).collect(),
        v => scalar(v).map(|s| vec![s]),
    }
}
