//! The choices both stages of a program share: varying locations, the uniform block and its
//! storage wrappers, sampler bindings and renames, built once from one or two analysed stages.

use std::collections::BTreeMap;

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::interface::{SamplerBinding, UniformMember};
use crate::source::Stage;

use super::analysis::{stage_err, Analysis};
use super::checks::check_decl;
use super::decl::{Declarator, InterfaceDecl, ItemKind, Storage, StructDef};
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
        let structs = shared_structs(stages)?;
        let plain_structs: BTreeMap<String, StructDef> = structs
            .iter()
            .map(|(k, (d, _))| (k.clone(), d.clone()))
            .collect();
        let Declared {
            varyings,
            mut entries,
            samplers: sampler_order,
        } = Declared::collect(stages)?;
        entries.extend(host_entries(stages));
        let slots = varying_slots(varyings);
        let wraps = wraps(stages, &entries, &plain_structs)?;

        let block_entries: Vec<BlockEntry> = entries.iter().map(|(e, _)| e.clone()).collect();
        for (e, origin) in &entries {
            if let Err(message) = check_block_type(&e.ty, &plain_structs, 0) {
                return Err(
                    at_origin(stages, origin, message, "not supported in a uniform").into(),
                );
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
        let (samplers, bindings) = split_samplers(&mut namer, &sampler_order);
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

/// The struct definitions of every stage, with the first stage that defines each; a struct
/// both stages define must have the same members in both.
fn shared_structs(
    stages: &[&Analysis<'_>],
) -> Result<BTreeMap<String, (StructDef, usize)>, Diagnostics> {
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
    Ok(structs)
}

/// The interface declarations of both stages, merged: a name both declare must have the same
/// type in both.
struct Declared {
    /// Varyings by name: type and array size.
    varyings: BTreeMap<String, (String, Option<u32>)>,
    /// The loose uniforms, in declaration order, and where each was declared.
    entries: Vec<(BlockEntry, Option<Origin>)>,
    /// Sampler uniforms in declaration order: name and type.
    samplers: Vec<(String, String)>,
}

impl Declared {
    fn collect(stages: &[&Analysis<'_>]) -> Result<Declared, Diagnostics> {
        let mut declared = Declared {
            varyings: BTreeMap::new(),
            entries: Vec::new(),
            samplers: Vec::new(),
        };
        for (si, a) in stages.iter().enumerate() {
            for item in &a.globals.items {
                let ItemKind::Interface(d) = &item.kind else {
                    continue;
                };
                check_decl(a, d)?;
                for dec in &d.declarators {
                    declared.add(si, a, d, dec)?;
                }
            }
        }
        Ok(declared)
    }

    /// Adds one declarator `dec` of declaration `d` in stage `si` (`a`).
    fn add(
        &mut self,
        si: usize,
        a: &Analysis<'_>,
        d: &InterfaceDecl,
        dec: &Declarator,
    ) -> Result<(), Diagnostics> {
        let differs = |what: &str, label: &str| -> Diagnostics {
            stage_err(
                a,
                dec.name_tok,
                format!(
                    "{what} `{}` has different types in the two stages",
                    dec.name
                ),
                label,
            )
            .into()
        };
        match d.storage {
            Storage::Attribute => {}
            Storage::Varying => match self.varyings.get(&dec.name) {
                Some((ty, array)) if *ty != d.ty || *array != dec.array => {
                    return Err(differs("varying", "type differs from the other stage"))
                }
                Some(_) => {}
                None => {
                    self.varyings
                        .insert(dec.name.clone(), (d.ty.clone(), dec.array));
                }
            },
            Storage::Uniform if layout::sampler(&d.ty).is_some() => {
                match self.samplers.iter().find(|(n, _)| *n == dec.name) {
                    Some((_, ty)) if *ty != d.ty => return Err(differs("sampler", "type differs")),
                    Some(_) => {}
                    None => self.samplers.push((dec.name.clone(), d.ty.clone())),
                }
            }
            Storage::Uniform => {
                let default = match &dec.init {
                    Some(init) => Some(uniform_default(a, d, init.clone())?),
                    None => None,
                };
                match self.entries.iter().find(|(e, _)| e.name == dec.name) {
                    Some((e, _)) if e.ty != d.ty || e.array != dec.array => {
                        return Err(differs("uniform", "type differs from the other stage"))
                    }
                    Some(_) => {}
                    None => self.entries.push((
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
        Ok(())
    }
}

/// The block entries the host sets that no source declared: the viewport height for a
/// fragment stage that reads `gl_FragCoord`, and `gl_DepthRange`'s members.
fn host_entries(stages: &[&Analysis<'_>]) -> Vec<(BlockEntry, Option<Origin>)> {
    let entry = |name: String, note: String| {
        let entry = BlockEntry {
            name,
            ty: "float".to_owned(),
            array: None,
            precision: None,
            default: None,
            note: Some(note),
        };
        (entry, None)
    };
    let mut entries = Vec::new();
    if stages
        .iter()
        .any(|a| a.stage == Stage::Fragment && a.frag_coord)
    {
        entries.push(entry(
            VIEWPORT_HEIGHT.to_owned(),
            "set by the host to the framebuffer height in pixels: the lowering flips gl_FragCoord.y from Vulkan's top-left origin to GL's bottom-left one".to_owned(),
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
            entries.push(entry(
                format!("{DEPTH_RANGE}_{member}"),
                format!("gl_DepthRange.{member}, set by the host to {what}"),
            ));
        }
    }
    entries
}

/// Varying locations: by name, so that stages lowered one by one agree too.
fn varying_slots(
    varyings: BTreeMap<String, (String, Option<u32>)>,
) -> BTreeMap<String, VaryingSlot> {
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
    slots
}

/// How each block entry stored under another type than declared is read back; arrays of
/// what cannot be stored so are refused.
fn wraps(
    stages: &[&Analysis<'_>],
    entries: &[(BlockEntry, Option<Origin>)],
    structs: &BTreeMap<String, StructDef>,
) -> Result<BTreeMap<String, Wrap>, Diagnostics> {
    let mut wraps = BTreeMap::new();
    for (e, origin) in entries {
        let wrap = match layout::builtin(&e.ty) {
            Some(b) if e.array.is_some() && b.columns == 1 && b.rows <= 2 => Some(Wrap::Padded {
                kind: b.kind,
                rows: b.rows,
            }),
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
        let wrap = wrap.or((structs.contains_key(&e.ty) && e.array.is_none()).then(|| {
            if stored(&e.ty, structs, 0) {
                Wrap::Load
            } else {
                Wrap::Index0
            }
        }));
        if e.array.is_some() && stored(&e.ty, structs, 0) {
            let message = format!(
                "arrays of `{}` uniforms (a struct with `bool` members) are not supported by halfway's lowering",
                e.ty
            );
            return Err(at_origin(stages, origin, message, "not supported in a uniform").into());
        }
        if let Some(wrap) = wrap {
            if e.array.is_some() && matches!(wrap, Wrap::Mat2Rows(_)) {
                let message = format!(
                    "arrays of `{}` uniforms are not supported by halfway's lowering",
                    e.ty
                );
                let label = "naga lays out no two-row matrices in std140";
                return Err(at_origin(stages, origin, message, label).into());
            }
            wraps.insert(e.name.clone(), wrap);
        }
    }
    Ok(wraps)
}

/// An error at the type of the declaration `origin` names, or, for an entry no source
/// declared, about the first stage's file.
fn at_origin(
    stages: &[&Analysis<'_>],
    origin: &Option<Origin>,
    message: String,
    label: &str,
) -> Diagnostic {
    match origin {
        Some((si, ty_tok, _)) => stage_err(stages[*si], *ty_tok, message, label),
        None => Diagnostic::error(stages[0].file, message),
    }
}

/// Each sampler uniform split into a texture and a sampler, with fresh names and their
/// bindings (texture `1 + 2i`, sampler `2 + 2i` for the `i`th sampler).
fn split_samplers(
    namer: &mut Namer,
    sampler_order: &[(String, String)],
) -> (
    BTreeMap<String, SplitSampler>,
    BTreeMap<String, SamplerBinding>,
) {
    let mut samplers = BTreeMap::new();
    let mut bindings = BTreeMap::new();
    for (i, (name, ty)) in sampler_order.iter().enumerate() {
        let Some((_, dim)) = layout::sampler(ty) else {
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
    (samplers, bindings)
}
