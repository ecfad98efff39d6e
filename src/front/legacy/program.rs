//! The choices both stages of a program share: varying locations, the uniform block and its
//! storage wrappers, sampler bindings and renames, built once from one or two analysed stages.

use std::collections::BTreeMap;

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::interface::{SamplerBinding, UniformMember};
use crate::source::Stage;

use super::analysis::{stage_err, Analysis};
use super::checks::check_decl;
use super::decl::{ItemKind, Storage, StructDef};
use super::layout::{self, BlockEntry};
use super::lowered::{DEPTH_RANGE, VIEWPORT_HEIGHT};
use super::names::Namer;
use super::rewrite::{SplitSampler, Wrap};
use super::tokens::{Dialect, Tok};
use super::uniforms::{check_block_type, collect_structs, stored, uniform_default};

/// A varying's slot, shared by both stages.
#[derive(Clone, Debug)]
pub(super) struct VaryingSlot {
    pub(super) ty: String,
    pub(super) array: Option<u32>,
    pub(super) location: u32,
}

/// Where a block entry was declared: (stage index, type token, name token).
pub(super) type Origin = (usize, usize, usize);

/// The choices both stages of a program share.
pub(super) struct Program {
    pub(super) namer: Namer,
    pub(super) varyings: BTreeMap<String, VaryingSlot>,
    pub(super) entries: Vec<(BlockEntry, Option<Origin>)>,
    pub(super) members: Vec<UniformMember>,
    pub(super) block_size: u32,
    /// Declared type → the type the block stores (bool → int, mat2 → vec2[2]).
    pub(super) wraps: BTreeMap<String, Wrap>,
    pub(super) samplers: BTreeMap<String, SplitSampler>,
    pub(super) bindings: BTreeMap<String, SamplerBinding>,
    /// Struct definitions the block needs, in dependency order, with the stage that defines them.
    pub(super) block_structs: Vec<(String, usize)>,
    pub(super) structs: BTreeMap<String, StructDef>,
}

impl Program {
    pub(super) fn build(stages: &[&Analysis<'_>]) -> Result<Program, Diagnostics> {
        let idents = stages
            .iter()
            .flat_map(|a| a.pre.tokens.iter().filter_map(Tok::ident));
        let dialects: Vec<Dialect> = stages.iter().map(|a| a.pre.dialect).collect();
        let mut namer = Namer::new(idents, &dialects);
        let mut structs: BTreeMap<String, (StructDef, usize)> = BTreeMap::new();
        for (si, a) in stages.iter().enumerate() {
            for (name, def) in &a.globals.structs {
                match structs.get(name) {
                    Some((other, _)) if other.members != def.members => {
                        return Err(stage_err(
                            a,
                            def.tokens.start,
                            format!("struct `{name}` differs between the two stages"),
                            "defined differently in the other stage",
                        )
                        .into())
                    }
                    Some(_) => {}
                    None => {
                        structs.insert(name.clone(), (def.clone(), si));
                    }
                }
            }
        }
        let plain_structs: BTreeMap<String, StructDef> = structs
            .iter()
            .map(|(k, (d, _))| (k.clone(), d.clone()))
            .collect();

        let mut varyings: BTreeMap<String, (String, Option<u32>)> = BTreeMap::new();
        let mut entries: Vec<(BlockEntry, Option<Origin>)> = Vec::new();
        let mut sampler_order: Vec<(String, String)> = Vec::new();
        for (si, a) in stages.iter().enumerate() {
            for item in &a.globals.items {
                let ItemKind::Interface(d) = &item.kind else {
                    continue;
                };
                check_decl(a, d)?;
                for dec in &d.declarators {
                    match d.storage {
                        Storage::Attribute => {}
                        Storage::Varying => match varyings.get(&dec.name) {
                            Some((ty, array)) if *ty != d.ty || *array != dec.array => {
                                return Err(stage_err(
                                    a,
                                    dec.name_tok,
                                    format!(
                                        "varying `{}` has different types in the two stages",
                                        dec.name
                                    ),
                                    "type differs from the other stage",
                                )
                                .into())
                            }
                            Some(_) => {}
                            None => {
                                varyings.insert(dec.name.clone(), (d.ty.clone(), dec.array));
                            }
                        },
                        Storage::Uniform if layout::sampler(&d.ty).is_some() => {
                            match sampler_order.iter().find(|(n, _)| *n == dec.name) {
                                Some((_, ty)) if *ty != d.ty => {
                                    return Err(stage_err(
                                        a,
                                        dec.name_tok,
                                        format!(
                                            "sampler `{}` has different types in the two stages",
                                            dec.name
                                        ),
                                        "type differs",
                                    )
                                    .into())
                                }
                                Some(_) => {}
                                None => sampler_order.push((dec.name.clone(), d.ty.clone())),
                            }
                        }
                        Storage::Uniform => {
                            let default = match &dec.init {
                                Some(init) => Some(uniform_default(a, d, init.clone())?),
                                None => None,
                            };
                            match entries.iter().find(|(e, _)| e.name == dec.name) {
                                Some((e, _)) if e.ty != d.ty || e.array != dec.array => {
                                    return Err(stage_err(
                                        a,
                                        dec.name_tok,
                                        format!(
                                            "uniform `{}` has different types in the two stages",
                                            dec.name
                                        ),
                                        "type differs from the other stage",
                                    )
                                    .into())
                                }
                                Some(_) => {}
                                None => entries.push((
                                    BlockEntry {
                                        name: dec.name.clone(),
                                        ty: d.ty.clone(),
                                        array: dec.array,
                                        precision: d.precision,
                                        default,
                                        note: None,
                                    },
                                    Some((si, d.ty_tok, dec.name_tok)),
                                )),
                            }
                        }
                    }
                }
            }
        }
        if stages
            .iter()
            .any(|a| a.stage == Stage::Fragment && a.frag_coord)
        {
            entries.push((
                BlockEntry {
                    name: VIEWPORT_HEIGHT.to_owned(),
                    ty: "float".to_owned(),
                    array: None,
                    precision: None,
                    default: None,
                    note: Some("set by the host to the framebuffer height in pixels: the lowering flips gl_FragCoord.y from Vulkan's top-left origin to GL's bottom-left one".to_owned()),
                },
                None,
            ));
        }

        if stages.iter().any(|a| a.depth_range) {
            for (member, what) in [
                (
                    "near",
                    "glDepthRange's near value (Vulkan: the viewport's minDepth), 0 by default",
                ),
                (
                    "far",
                    "glDepthRange's far value (Vulkan: the viewport's maxDepth), 1 by default",
                ),
                ("diff", "far - near, 1 by default"),
            ] {
                entries.push((
                    BlockEntry {
                        name: format!("{DEPTH_RANGE}_{member}"),
                        ty: "float".to_owned(),
                        array: None,
                        precision: None,
                        default: None,
                        note: Some(format!("gl_DepthRange.{member}, set by the host to {what}")),
                    },
                    None,
                ));
            }
        }

        // Varyings: by name, so that stages lowered one by one agree too.
        let mut slots = BTreeMap::new();
        let mut next = 0;
        for (name, (ty, array)) in varyings {
            let per = layout::locations(&ty).unwrap_or(1);
            let count = per * array.unwrap_or(1);
            slots.insert(
                name,
                VaryingSlot {
                    ty,
                    array,
                    location: next,
                },
            );
            next += count;
        }

        // The block: storage types and the read-back wrappers.
        let mut wraps = BTreeMap::new();
        for (e, origin) in &entries {
            let wrap = match layout::builtin(&e.ty) {
                Some(b) if e.array.is_some() && b.columns == 1 && b.rows <= 2 => {
                    Some(Wrap::Padded {
                        kind: b.kind,
                        rows: b.rows,
                    })
                }
                Some(b) if b.kind == 'b' => Some(if b.rows == 1 {
                    Wrap::Bool
                } else {
                    Wrap::BVec(b.rows)
                }),
                Some(b) if b.columns > 1 && b.rows == 2 => Some(Wrap::Mat2Rows(b.columns)),
                _ => None,
            };
            // naga aligns a struct only to its largest member; as an array element it aligns
            // it to 16, as std140 does.
            let wrap = wrap.or(
                (plain_structs.contains_key(&e.ty) && e.array.is_none()).then(|| {
                    if stored(&e.ty, &plain_structs, 0) {
                        Wrap::Load
                    } else {
                        Wrap::Index0
                    }
                }),
            );
            if e.array.is_some() && stored(&e.ty, &plain_structs, 0) {
                let message = format!(
                    "arrays of `{}` uniforms (a struct with `bool` members) are not supported by halfway's lowering",
                    e.ty
                );
                return Err(match origin {
                    Some((si, ty_tok, _)) => {
                        stage_err(stages[*si], *ty_tok, message, "not supported in a uniform")
                    }
                    None => Diagnostic::error(stages[0].file, message),
                }
                .into());
            }
            if let Some(wrap) = wrap {
                if e.array.is_some() && matches!(wrap, Wrap::Mat2Rows(_)) {
                    let message = format!(
                        "arrays of `{}` uniforms are not supported by halfway's lowering",
                        e.ty
                    );
                    return Err(match origin {
                        Some((si, ty_tok, _)) => stage_err(
                            stages[*si],
                            *ty_tok,
                            message,
                            "naga lays out no two-row matrices in std140",
                        ),
                        None => Diagnostic::error(stages[0].file, message),
                    }
                    .into());
                }
                wraps.insert(e.name.clone(), wrap);
            }
        }
        let block_entries: Vec<BlockEntry> = entries.iter().map(|(e, _)| e.clone()).collect();
        for (e, origin) in &entries {
            if let Err(message) = check_block_type(&e.ty, &plain_structs, 0) {
                return Err(match origin {
                    Some((si, ty_tok, _)) => {
                        stage_err(stages[*si], *ty_tok, message, "not supported in a uniform")
                    }
                    None => Diagnostic::error(stages[0].file, message),
                }
                .into());
            }
        }
        let (members, block_size) = match layout::block(&block_entries, &plain_structs) {
            Ok(ok) => ok,
            Err(message) => return Err(Diagnostic::error(stages[0].file, message).into()),
        };
        if let Err(message) = layout::check_naga_layout(&block_entries, &plain_structs) {
            return Err(Diagnostic::error(stages[0].file, message).into());
        }
        let mut block_structs = Vec::new();
        for e in &block_entries {
            collect_structs(&e.ty, &structs, &mut block_structs, 0);
        }

        let mut samplers = BTreeMap::new();
        let mut bindings = BTreeMap::new();
        for (i, (name, ty)) in sampler_order.iter().enumerate() {
            let Some((texture_ty, dim)) = layout::sampler(ty) else {
                continue;
            };
            let base = namer.get(name).to_owned();
            let texture = namer.claim(&format!("{base}_texture"));
            let sampler = namer.claim(&format!("{base}_sampler"));
            let i = i as u32;
            bindings.insert(
                name.clone(),
                SamplerBinding {
                    name: name.clone(),
                    ty: ty.clone(),
                    set: 0,
                    texture_binding: 1 + 2 * i,
                    sampler_binding: 2 + 2 * i,
                    texture_name: texture.clone(),
                    sampler_name: sampler.clone(),
                },
            );
            let _ = texture_ty;
            samplers.insert(
                name.clone(),
                SplitSampler {
                    ty: ty.clone(),
                    dim,
                    texture,
                    sampler,
                },
            );
        }
        Ok(Program {
            namer,
            varyings: slots,
            entries,
            members,
            block_size,
            wraps,
            samplers,
            bindings,
            block_structs,
            structs: plain_structs,
        })
    }
}
