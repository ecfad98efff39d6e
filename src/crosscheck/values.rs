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

use std::collections::BTreeMap;

use crate::diagnostic::Diagnostic;
use crate::run::uniforms::Value;

/// Uniform values by source name (`tint`, `light.position`, `lamps[1].color`).
pub type Values = BTreeMap<String, Value>;

fn numbers(v: &toml::Value, out: &mut Vec<f64>) -> bool {
    match v {
        toml::Value::Integer(i) => out.push(*i as f64),
        toml::Value::Float(f) => out.push(*f),
        toml::Value::Boolean(b) => out.push(*b as u8 as f64),
        toml::Value::Array(items) => return items.iter().all(|i| numbers(i, out)),
        _ => return false,
    }
    true
}

fn flatten(
    file: &str,
    text: &str,
    prefix: &str,
    table: &toml::Table,
    out: &mut Values,
) -> Result<(), Diagnostic> {
    for (key, value) in table {
        let name = format!("{prefix}{key}");
        match value {
            toml::Value::Table(t) => flatten(file, text, &format!("{name}."), t, out)?,
            toml::Value::Array(items)
                if !items.is_empty() && items.iter().all(toml::Value::is_table) =>
            {
                for (i, item) in items.iter().enumerate() {
                    if let toml::Value::Table(t) = item {
                        flatten(file, text, &format!("{name}[{i}]."), t, out)?;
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
                    return Err(match crate::run::gl::draw::locate(text, key) {
                        Some(span) => diag.with_span(span),
                        None => diag,
                    });
                }
                out.insert(name, Value::Floats(list));
            }
        }
    }
    Ok(())
}

/// Reads a uniforms file; errors are located in it.
pub fn from_toml(file: &str, text: &str) -> Result<Values, Diagnostic> {
    let table: toml::Table = toml::from_str(text).map_err(|e| {
        let diag = Diagnostic::error(file, format!("invalid uniforms file: {}", e.message()));
        match e.span() {
            Some(span) => diag.with_span(span),
            None => diag,
        }
    })?;
    let mut out = Values::new();
    flatten(file, text, "", &table, &mut out)?;
    Ok(out)
}
