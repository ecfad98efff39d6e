//! Rules for what the gathered uniform block can hold: struct members, the structs the block
//! needs, GLSL 1.20 uniform initializers.

use std::collections::BTreeMap;
use std::ops::Range;

use pp_rs::token::Punct;

use crate::diagnostic::Diagnostic;

use super::analysis::Analysis;
use super::decl::{InterfaceDecl, StructDef};
use super::layout;
use super::names::Namer;
use super::tokens::{Dialect, Kind};

/// Struct members the block cannot hold as declared (its bool and mat2 rewrites work on
/// whole uniforms only).
pub(super) fn check_block_type(
    ty: &str,
    structs: &BTreeMap<String, StructDef>,
    depth: u32,
) -> Result<(), String> {
    if let Some(def) = structs.get(ty) {
        if depth > 16 {
            return Err(format!("struct `{ty}` nests too deeply"));
        }
        for m in &def.members {
            if let Some(b) = layout::builtin(&m.ty) {
                // A `bool`/`bvecN` member is stored as `int`/`ivecN` (see `stored`); an array
                // of them would need std140's 16-byte stride. (A two-row matrix member is
                // stored as `matCx4`, the same std140 offsets: `two_row.rs`.)
                if b.kind == 'b' && m.array.is_some() {
                    return Err(format!(
                        "a `{}` member (`{}.{}`) in a uniform struct is not supported by halfway's lowering",
                        m.ty, ty, m.name
                    ));
                }
            } else if layout::sampler(&m.ty).is_some() {
                return Err(format!("a sampler member (`{ty}.{}`) in a uniform struct is not supported by halfway's lowering", m.name));
            } else {
                if m.array.is_some() && stored(&m.ty, structs, depth + 1) {
                    return Err(format!("an array of `{}` (`{ty}.{}`, a struct with `bool` members) in a uniform struct is not supported by halfway's lowering", m.ty, m.name));
                }
                check_block_type(&m.ty, structs, depth + 1)?;
            }
        }
        return Ok(());
    }
    if layout::builtin(ty).is_some() {
        Ok(())
    } else {
        Err(format!("unknown uniform type `{ty}`"))
    }
}

pub(super) fn collect_structs(
    ty: &str,
    structs: &BTreeMap<String, (StructDef, usize)>,
    out: &mut Vec<(String, usize)>,
    depth: u32,
) {
    let Some((def, si)) = structs.get(ty) else {
        return;
    };
    if depth > 16 || out.iter().any(|(n, _)| n == ty) {
        return;
    }
    for m in &def.members {
        collect_structs(&m.ty, structs, out, depth + 1);
    }
    out.push((ty.to_owned(), *si));
}

/// The value of a GLSL 1.20 uniform initializer, if it is made of literals.
pub(super) fn uniform_default(
    a: &Analysis<'_>,
    d: &InterfaceDecl,
    init: Range<usize>,
) -> Result<Vec<f64>, Diagnostic> {
    let toks = &a.pre.tokens[init.clone()];
    let span = match (toks.first(), toks.last()) {
        (Some(f), Some(l)) => f.span.start..l.span.end.max(f.span.start),
        _ => a
            .pre
            .tokens
            .get(init.start.saturating_sub(1))
            .map_or(0..0, |t| t.span.clone()),
    };
    if a.pre.dialect != Dialect::Desktop120 {
        return Err(
            Diagnostic::error(a.file, "uniform initializers need GLSL 1.20")
                .with_span(span)
                .with_label("not allowed in GLSL ES 1.00 / GLSL 1.10"),
        );
    }
    let bad = || {
        Diagnostic::error(a.file, "halfway's lowering only reads uniform initializers made of literals")
            .with_span(span.clone())
            .with_label("expected a number, `true`/`false`, or a constructor of numbers")
            .with_note("the block has no defaults: the value goes into the interface map for the host to upload")
    };
    let components = match layout::builtin(&d.ty) {
        Some(b) => b.columns * b.rows,
        None => return Err(bad()),
    };
    if d.declarators.iter().any(|dec| dec.array.is_some()) {
        return Err(bad());
    }
    let mut values = Vec::new();
    let mut k = 0;
    let inner = if toks.first().is_some_and(|t| t.text == d.ty)
        && toks.get(1).is_some_and(|t| t.is(Punct::LeftParen))
        && toks.last().is_some_and(|t| t.is(Punct::RightParen))
    {
        k = 2;
        &toks[..toks.len() - 1]
    } else {
        toks
    };
    while k < inner.len() {
        let mut sign = 1.0;
        if inner[k].is(Punct::Minus) {
            sign = -1.0;
            k += 1;
        }
        let t = inner.get(k).ok_or_else(bad)?;
        let v = match t.kind {
            Kind::Int | Kind::Float => t
                .text
                .trim_end_matches(['u', 'U', 'f', 'F'])
                .parse::<f64>()
                .ok(),
            Kind::Ident if t.text == "true" => Some(1.0),
            Kind::Ident if t.text == "false" => Some(0.0),
            _ => None,
        }
        .ok_or_else(bad)?;
        values.push(sign * v);
        k += 1;
        match inner.get(k) {
            Some(t) if t.is(Punct::Comma) => k += 1,
            None => {}
            Some(_) => return Err(bad()),
        }
    }
    let b = layout::builtin(&d.ty).ok_or_else(bad)?;
    if values.len() == 1 && components > 1 {
        let v = values[0];
        values = if b.columns > 1 {
            (0..b.columns)
                .flat_map(|c| (0..b.rows).map(move |r| if c == r { v } else { 0.0 }))
                .collect()
        } else {
            vec![v; components as usize]
        };
    }
    if values.len() != components as usize {
        return Err(bad());
    }
    Ok(values)
}

/// Whether struct `ty` has `bool` or `bvecN` members (directly or in a nested struct): in a
/// uniform block it is stored as `halfway_std140_S`, with `int`/`ivecN` in their place (std140
/// gives a `bool` the 4 bytes of an `int`, so every offset stays), and read through
/// `halfway_load_S`, which converts back (ESSL 1.00 §5.4.1: non-zero is true).
pub(super) fn stored(ty: &str, structs: &BTreeMap<String, StructDef>, depth: u32) -> bool {
    let Some(def) = structs.get(ty) else {
        return false;
    };
    depth <= 16
        && def.members.iter().any(|m| {
            layout::builtin(&m.ty).is_some_and(|b| b.kind == 'b')
                || stored(&m.ty, structs, depth + 1)
        })
}

/// The storage struct and the load function of a struct [`stored`] says needs them (its
/// nested stored structs written before it).
pub(super) fn storage(
    def: &StructDef,
    structs: &BTreeMap<String, StructDef>,
    namer: &Namer,
) -> String {
    let name = namer.get(&def.name);
    let mut fields = String::new();
    let mut values = Vec::new();
    for m in &def.members {
        let member = namer.get(&m.name);
        let array = m.array.map(|n| format!("[{n}]")).unwrap_or_default();
        match layout::builtin(&m.ty) {
            Some(b) if b.kind == 'b' => {
                let int = if b.rows == 1 {
                    "int".to_owned()
                } else {
                    format!("ivec{}", b.rows)
                };
                fields.push_str(&format!(" {int} {member};"));
                values.push(format!("{}(s.{member})", m.ty));
            }
            _ if stored(&m.ty, structs, 0) => {
                let inner = namer.get(&m.ty);
                fields.push_str(&format!(" halfway_std140_{inner} {member};"));
                values.push(format!("halfway_load_{inner}(s.{member})"));
            }
            _ => {
                let ty = namer.get(super::two_row::stored_type(&m.ty));
                fields.push_str(&format!(" {ty} {member}{array};"));
                values.push(format!("s.{member}"));
            }
        }
    }
    format!(
        "struct halfway_std140_{name} {{{fields} }};\n{name} halfway_load_{name}(halfway_std140_{name} s) {{ return {name}({}); }}\n",
        values.join(", ")
    )
}
