//! Attribute, varying and sampler declarations rewritten with their locations and bindings,
//! and the split of matrix and array inputs/outputs into per-location vectors.

use crate::interface::{Attribute, InterfaceMap, Varying};
use crate::source::Stage;

use super::analysis::Analysis;
use super::decl::{InterfaceDecl, Storage};
use super::layout;
use super::program::Program;
use super::text_out;

/// Statements of the generated `main` that move split inputs and outputs.
#[derive(Default)]
pub(super) struct Copies {
    pub(super) inputs: Vec<String>,
    pub(super) outputs: Vec<String>,
}

/// naga allows only scalars and vectors as entry-point inputs and outputs, so a matrix or an
/// array attribute or varying becomes a private global plus one vector per location, copied in
/// the generated `main`. Returns (part type, index expression) per location, or `None` for
/// types that need no split.
pub(super) fn parts(ty: &str, array: Option<u32>) -> Option<Vec<(String, String)>> {
    let b = layout::builtin(ty)?;
    if b.columns == 1 && array.is_none() {
        return None;
    }
    let part = if b.columns > 1 {
        format!("vec{}", b.rows)
    } else {
        ty.to_owned()
    };
    let mut v = Vec::new();
    for e in 0..array.unwrap_or(1) {
        for c in 0..b.columns {
            let mut index = String::new();
            if array.is_some() {
                index.push_str(&format!("[{e}]"));
            }
            if b.columns > 1 {
                index.push_str(&format!("[{c}]"));
            }
            v.push((part.clone(), index));
        }
    }
    Some(v)
}

/// An `attribute`, `varying` or `uniform` declaration, rewritten in place (loose uniforms are
/// in the block, so only samplers are written here).
#[allow(clippy::too_many_arguments)]
pub(super) fn declare(
    a: &Analysis<'_>,
    p: &Program,
    d: &InterfaceDecl,
    out: &mut text_out::Out<'_>,
    interface: &mut InterfaceMap,
    attribute_location: &mut u32,
    copies: &mut Copies,
) {
    let toks = &a.pre.tokens;
    let storage = &toks[d.storage_tok];
    let ty_tok = &toks[d.ty_tok];
    let ty = p.namer.get(&d.ty).to_owned();
    for dec in &d.declarators {
        let name_tok = &toks[dec.name_tok];
        let name = p.namer.get(&dec.name).to_owned();
        let array = dec.array.map(|n| format!("[{n}]")).unwrap_or_default();
        let location = match d.storage {
            Storage::Attribute => Some(*attribute_location),
            Storage::Varying => p.varyings.get(&dec.name).map(|slot| slot.location),
            Storage::Uniform => None,
        };
        if let (Some(location), Some(parts)) = (location, parts(&d.ty, dec.array)) {
            let input = d.storage == Storage::Attribute || a.stage == Stage::Fragment;
            out.token(ty_tok, &ty);
            out.token(name_tok, &name);
            out.gen(&array, Some(name_tok.span.clone()));
            out.token(&toks[dec.end_tok], ";");
            for (k, (part, index)) in parts.iter().enumerate() {
                let io = format!("halfway_{name}_{k}");
                let direction = if input { "in" } else { "out" };
                out.gen(
                    &format!(
                        " layout(location = {}) {direction} {part} {io};",
                        location + k as u32
                    ),
                    Some(storage.span.clone()),
                );
                if input {
                    copies.inputs.push(format!("{name}{index} = {io};"));
                } else {
                    copies.outputs.push(format!("{io} = {name}{index};"));
                }
            }
        }
        match d.storage {
            Storage::Attribute => {
                let location = *attribute_location;
                *attribute_location += layout::locations(&d.ty).unwrap_or(1);
                if parts(&d.ty, dec.array).is_none() {
                    out.token(storage, &format!("layout(location = {location}) in"));
                    out.token(ty_tok, &ty);
                    out.token(name_tok, &name);
                    out.token(&toks[dec.end_tok], ";");
                }
                interface.attributes.push(Attribute {
                    name: dec.name.clone(),
                    location,
                    ty: d.ty.clone(),
                    precision: d.precision,
                });
            }
            Storage::Varying => {
                let Some(slot) = p.varyings.get(&dec.name) else {
                    continue;
                };
                if parts(&d.ty, dec.array).is_none() {
                    let direction = if a.stage == Stage::Vertex {
                        "out"
                    } else {
                        "in"
                    };
                    let centroid = if d.centroid { "centroid " } else { "" };
                    out.token(
                        storage,
                        &format!("layout(location = {}) {centroid}{direction}", slot.location),
                    );
                    out.token(ty_tok, &ty);
                    out.token(name_tok, &name);
                    out.token(&toks[dec.end_tok], ";");
                }
                interface.varyings.push(Varying {
                    name: dec.name.clone(),
                    location: slot.location,
                    ty: slot.ty.clone(),
                    precision: d.precision,
                });
                let _ = slot.array;
            }
            Storage::Uniform => {
                let Some(b) = p.bindings.get(&dec.name) else {
                    continue;
                };
                let Some((texture_ty, _)) = layout::sampler(&d.ty) else {
                    continue;
                };
                out.token(
                    storage,
                    &format!("layout(set = 0, binding = {}) uniform", b.texture_binding),
                );
                out.token(ty_tok, texture_ty);
                out.token(name_tok, &b.texture_name);
                out.gen(";", Some(name_tok.span.clone()));
                out.gen(
                    &format!(
                        " layout(set = 0, binding = {}) uniform sampler ",
                        b.sampler_binding
                    ),
                    Some(storage.span.clone()),
                );
                out.gen(&b.sampler_name, Some(name_tok.span.clone()));
                out.gen(";", Some(toks[dec.end_tok].span.clone()));
            }
        }
    }
}
