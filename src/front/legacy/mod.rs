//! GLSL 1.10 / 1.20 and GLSL ES 1.00 → Vulkan GLSL 450 that naga's GLSL front end reads.
//!
//! Neither naga nor glslang takes the legacy dialects to SPIR-V, so halfway rewrites them: on
//! pp-rs tokens (never on raw text), with every emitted piece mapped back to the user's span.
//!
//! - `tokens`: pp-rs preprocessing, dialect, byte spans (also for macro-expanded tokens).
//! - `decl`: the global declarations to rewrite (`attribute`, `varying`, `uniform`, ...).
//! - `layout`: std140 offsets and interface locations.
//! - `names`: renames of identifiers that GLSL 450 reserves.
//! - `rewrite`: function bodies and other globals, token by token.
//! - `emit`: the output text and its source map.
//!
//! One `Program` holds every choice that must agree between the stages of a pair (varying
//! locations, the uniform block, sampler bindings, renames); [`lower`] builds it from one
//! stage, [`lower_pair`] from both.

mod builtins;
mod decl;
mod emit;
mod layout;
mod names;
mod rewrite;
pub(crate) mod tokens;

use std::collections::{BTreeMap, BTreeSet};
use std::ops::Range;

use pp_rs::token::Punct;

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::guard;
use crate::interface::{
    Attribute, FragmentOutput, InterfaceMap, SamplerBinding, UniformBlock, UniformMember, Varying,
};
use crate::source::Stage;

use decl::{Globals, InterfaceDecl, ItemKind, Storage, StructDef};
use layout::BlockEntry;
use names::Namer;
use rewrite::{Rewriter, SplitSampler, Wrap};
use tokens::{Dialect, Kind, Preprocessed, Tok};

/// Name of the uniform block the loose uniforms are gathered into.
pub const BLOCK_NAME: &str = "halfway_Uniforms";
/// Name of the block member the host sets to the framebuffer height (for `gl_FragCoord`).
pub const VIEWPORT_HEIGHT: &str = "halfway_viewportHeight";

/// The prefix of the uniforms `gl_DepthRange.near`, `.far` and `.diff` become (ESSL 1.00
/// §7.5: a uniform struct GL sets from `glDepthRange`; Vulkan has none).
pub const DEPTH_RANGE: &str = "halfway_DepthRange";

/// A legacy shader rewritten as Vulkan-flavoured GLSL 450 that naga's GLSL front end reads.
#[derive(Clone, Debug)]
pub struct Lowered {
    pub stage: Stage,
    /// The generated `#version 450` source.
    pub glsl: String,
    pub interface: InterfaceMap,
    pub source_map: SourceMap,
}

/// Maps byte ranges of [`Lowered::glsl`] back to the original source.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    map: emit::Map,
}

impl SourceMap {
    /// The original span that produced the generated text at `lowered`, if any.
    pub fn original_span(&self, lowered: Range<usize>) -> Option<Range<usize>> {
        self.map.original_span(lowered)
    }
}

/// Lowers one legacy shader of one stage. `file` names the source in diagnostics.
pub fn lower(
    file: &str,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
) -> Result<Lowered, Diagnostics> {
    lower_one(file, text, stage, defines, false)
}

/// [`lower`], with calls of the built-ins naga lacks on some argument types (scalar `dot`,
/// `matrixCompMult`, ...) written as calls of stand-ins (see `builtins.rs`): for when naga
/// rejects what [`lower`] wrote.
pub fn lower_with_stand_ins(
    file: &str,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
) -> Result<Lowered, Diagnostics> {
    lower_one(file, text, stage, defines, true)
}

fn lower_one(
    file: &str,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
    stand_ins: bool,
) -> Result<Lowered, Diagnostics> {
    let analysis = analyze(file, text, stage, defines)?;
    let program = Program::build(&[&analysis])?;
    emit_stage(&analysis, 0, &program, stand_ins)
}

/// Lowers a vertex and a fragment shader together, so that they link: varyings get matching
/// locations and the loose uniforms of both stages share one block layout.
pub fn lower_pair(
    vert: (&str, &str),
    frag: (&str, &str),
    defines: &[(String, String)],
) -> Result<(Lowered, Lowered), Diagnostics> {
    lower_two(vert, frag, defines, false)
}

/// [`lower_pair`] with stand-ins, as [`lower_with_stand_ins`].
pub fn lower_pair_with_stand_ins(
    vert: (&str, &str),
    frag: (&str, &str),
    defines: &[(String, String)],
) -> Result<(Lowered, Lowered), Diagnostics> {
    lower_two(vert, frag, defines, true)
}

fn lower_two(
    vert: (&str, &str),
    frag: (&str, &str),
    defines: &[(String, String)],
    stand_ins: bool,
) -> Result<(Lowered, Lowered), Diagnostics> {
    let v = analyze(vert.0, vert.1, Stage::Vertex, defines);
    let f = analyze(frag.0, frag.1, Stage::Fragment, defines);
    let (v, f) = match (v, f) {
        (Ok(v), Ok(f)) => (v, f),
        (Err(mut a), Err(b)) => {
            a.0.extend(b.0);
            return Err(a);
        }
        (Err(e), _) | (_, Err(e)) => return Err(e),
    };
    let program = Program::build(&[&v, &f])?;
    Ok((
        emit_stage(&v, 0, &program, stand_ins)?,
        emit_stage(&f, 1, &program, stand_ins)?,
    ))
}

/// One preprocessed, recognized stage.
struct Analysis<'t> {
    file: &'t str,
    text: &'t str,
    stage: Stage,
    pre: Preprocessed,
    globals: Globals,
    /// Indices of `gl_FragData[n]` used; `Some(empty)` never happens.
    frag_data: BTreeSet<u32>,
    frag_color: bool,
    frag_coord: bool,
    /// `gl_DepthRange` is read (its members become uniforms the host sets).
    depth_range: bool,
}

fn analyze<'t>(
    file: &'t str,
    text: &'t str,
    stage: Stage,
    defines: &[(String, String)],
) -> Result<Analysis<'t>, Diagnostics> {
    guard::check_nesting(file, text)?;
    if stage == Stage::Compute {
        return Err(Diagnostic::error(file, "legacy GLSL has no compute stage")
            .with_note("compute shaders need GLSL 4.30 or later")
            .into());
    }
    let defines = defines.to_vec();
    let pre = guard::isolate(file, "the GLSL preprocessor (pp-rs)", move || {
        tokens::preprocess(file, text, &defines)
    })??;
    let globals = decl::globals(file, &pre.tokens, pre.dialect)?;
    let mut a = Analysis {
        file,
        text,
        stage,
        pre,
        globals,
        frag_data: BTreeSet::new(),
        frag_color: false,
        frag_coord: false,
        depth_range: false,
    };
    scan_outputs(&mut a)?;
    let toks = &a.pre.tokens;
    let has_main = toks
        .windows(2)
        .any(|w| w[0].is_ident("main") && w[1].is(Punct::LeftParen));
    if !has_main {
        let diag = Diagnostic::error(file, "the shader has no `main` function");
        return Err(match toks.last() {
            Some(t) => diag
                .with_span(t.span.end..t.span.end)
                .with_label("expected `void main() { ... }`"),
            None => diag.with_note("the file has no code (after preprocessing)"),
        }
        .into());
    }
    Ok(a)
}

/// Finds `gl_FragColor`, `gl_FragData[n]` and `gl_FragCoord` before emission, which declares
/// the outputs and the viewport-height uniform they need.
fn scan_outputs(a: &mut Analysis<'_>) -> Result<(), Diagnostic> {
    let toks = &a.pre.tokens;
    let mut first_color = None;
    let mut first_data = None;
    for (i, t) in toks.iter().enumerate() {
        if i > 0 && toks[i - 1].is(Punct::Dot) {
            continue;
        }
        match t.ident() {
            Some("gl_FragColor") => {
                a.frag_color = true;
                first_color.get_or_insert(t.span.clone());
            }
            Some("gl_FragCoord") => a.frag_coord = true,
            Some("gl_DepthRange") => a.depth_range = true,
            Some("gl_FragData") if a.stage == Stage::Fragment => {
                first_data.get_or_insert(t.span.clone());
                let index = match (toks.get(i + 1), toks.get(i + 2), toks.get(i + 3)) {
                    (Some(open), Some(n), Some(close))
                        if open.is(Punct::LeftBracket)
                            && n.kind == Kind::Int
                            && close.is(Punct::RightBracket) =>
                    {
                        n.text
                            .trim_end_matches(['u', 'U'])
                            .parse::<u32>()
                            .ok()
                            .filter(|&n| n < 8)
                    }
                    _ => None,
                };
                match index {
                    Some(n) => {
                        a.frag_data.insert(n);
                    }
                    None => {
                        let span = match toks.get(i + 1) {
                            Some(open) if open.is(Punct::LeftBracket) => {
                                let close =
                                    (i + 2..toks.len()).find(|&k| toks[k].is(Punct::RightBracket));
                                let last = close.map_or(open.span.end, |k| toks[k].span.end);
                                open.span.start..last
                            }
                            _ => t.span.clone(),
                        };
                        return Err(Diagnostic::error(a.file, "`gl_FragData` needs a constant integer index (0 to 7)")
                            .with_span(span)
                            .with_label("not a constant index")
                            .with_note("each index becomes its own output location; a computed index cannot be lowered"));
                    }
                }
            }
            _ => {}
        }
    }
    if let (Some(_), Some(data)) = (first_color, first_data) {
        return Err(Diagnostic::error(
            a.file,
            "a shader may write `gl_FragColor` or `gl_FragData`, not both",
        )
        .with_span(data)
        .with_label("`gl_FragData` here, `gl_FragColor` elsewhere"));
    }
    Ok(())
}

/// A varying's slot, shared by both stages.
#[derive(Clone, Debug)]
struct VaryingSlot {
    ty: String,
    array: Option<u32>,
    location: u32,
}

/// Where a block entry was declared: (stage index, type token, name token).
type Origin = (usize, usize, usize);

/// The choices both stages of a program share.
struct Program {
    namer: Namer,
    varyings: BTreeMap<String, VaryingSlot>,
    entries: Vec<(BlockEntry, Option<Origin>)>,
    members: Vec<UniformMember>,
    block_size: u32,
    /// Declared type → the type the block stores (bool → int, mat2 → vec2[2]).
    wraps: BTreeMap<String, Wrap>,
    samplers: BTreeMap<String, SplitSampler>,
    bindings: BTreeMap<String, SamplerBinding>,
    /// Struct definitions the block needs, in dependency order, with the stage that defines them.
    block_structs: Vec<(String, usize)>,
    structs: BTreeMap<String, StructDef>,
}

fn stage_err(a: &Analysis<'_>, tok: usize, message: impl Into<String>, label: &str) -> Diagnostic {
    let span = a.pre.tokens.get(tok).map_or(0..0, |t| t.span.clone());
    Diagnostic::error(a.file, message)
        .with_span(span)
        .with_label(label)
}

impl Program {
    fn build(stages: &[&Analysis<'_>]) -> Result<Program, Diagnostics> {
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
            let wrap = wrap
                .or((plain_structs.contains_key(&e.ty) && e.array.is_none())
                    .then_some(Wrap::Index0));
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

/// Struct members the block cannot hold as declared (its bool and mat2 rewrites work on
/// whole uniforms only).
fn check_block_type(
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
                if b.kind == 'b' || (b.columns > 1 && b.rows == 2) {
                    return Err(format!(
                        "a `{}` member (`{}.{}`) in a uniform struct is not supported by halfway's lowering",
                        m.ty, ty, m.name
                    ));
                }
            } else if layout::sampler(&m.ty).is_some() {
                return Err(format!("a sampler member (`{ty}.{}`) in a uniform struct is not supported by halfway's lowering", m.name));
            } else {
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

fn collect_structs(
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

/// Stage and type rules of one interface declaration.
fn check_decl(a: &Analysis<'_>, d: &InterfaceDecl) -> Result<(), Diagnostic> {
    let storage_word = &a.pre.tokens[d.storage_tok].text;
    match d.storage {
        Storage::Attribute if a.stage != Stage::Vertex => {
            return Err(stage_err(
                a,
                d.storage_tok,
                "`attribute` is only allowed in the vertex stage",
                "not in a fragment shader",
            ))
        }
        Storage::Attribute | Storage::Varying => {
            if layout::locations(&d.ty).is_none() {
                return Err(stage_err(
                    a,
                    d.ty_tok,
                    format!(
                        "{storage_word} type must be float, a vector or a matrix, not `{}`",
                        d.ty
                    ),
                    "not allowed here",
                ));
            }
            for dec in &d.declarators {
                if let Some(init) = &dec.init {
                    let tok = init.start.saturating_sub(1);
                    return Err(stage_err(
                        a,
                        tok,
                        format!("{storage_word}s cannot have initializers"),
                        "initializer",
                    ));
                }
                if d.storage == Storage::Attribute && dec.array.is_some() {
                    return Err(stage_err(
                        a,
                        dec.name_tok,
                        "attributes cannot be arrays",
                        "array",
                    ));
                }
            }
        }
        Storage::Uniform => {
            if layout::sampler(&d.ty).is_some() {
                for dec in &d.declarators {
                    if dec.array.is_some() {
                        return Err(stage_err(
                            a,
                            dec.name_tok,
                            "arrays of samplers are not supported by halfway's lowering",
                            "sampler array",
                        ));
                    }
                    if dec.init.is_some() {
                        return Err(stage_err(
                            a,
                            dec.name_tok,
                            "samplers cannot have initializers",
                            "initializer",
                        ));
                    }
                }
            } else if SAMPLER_LIKE.contains(&d.ty.as_str()) {
                return Err(stage_err(
                    a,
                    d.ty_tok,
                    format!(
                        "`{}` uniforms are not supported by halfway's lowering",
                        d.ty
                    ),
                    "unsupported sampler type",
                ));
            }
        }
    }
    Ok(())
}

const SAMPLER_LIKE: &[&str] = &[
    "sampler1DShadow",
    "sampler2DShadow",
    "sampler2DRect",
    "sampler2DRectShadow",
    "samplerExternalOES",
];

/// The value of a GLSL 1.20 uniform initializer, if it is made of literals.
fn uniform_default(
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

fn dialect_name(d: Dialect) -> &'static str {
    match d {
        Dialect::Es100 => "GLSL ES 1.00",
        Dialect::Desktop110 => "GLSL 1.10",
        Dialect::Desktop120 => "GLSL 1.20",
    }
}

/// Writes one stage of the program.
fn emit_stage(
    a: &Analysis<'_>,
    si: usize,
    p: &Program,
    stand_ins: bool,
) -> Result<Lowered, Diagnostics> {
    let toks = &a.pre.tokens;
    let mut out = emit::Out::new(a.text, &a.pre.lines);
    let mut interface = InterfaceMap {
        default_float_precision: a.globals.default_float_precision,
        ..InterfaceMap::default()
    };
    out.gen("#version 450\n", None);
    out.gen(
        &format!(
            "// Generated by halfway from {} ({}); edit that file, not this one.\n",
            a.file.escape_debug(),
            dialect_name(a.pre.dialect)
        ),
        None,
    );
    if a.stage == Stage::Fragment {
        if a.frag_color {
            out.gen("layout(location = 0) out vec4 halfway_FragColor;\n", None);
            interface.outputs.push(FragmentOutput {
                name: "gl_FragColor".into(),
                location: 0,
                ty: "vec4".into(),
            });
        }
        for n in &a.frag_data {
            out.gen(
                &format!("layout(location = {n}) out vec4 halfway_FragData{n};\n"),
                None,
            );
            interface.outputs.push(FragmentOutput {
                name: format!("gl_FragData[{n}]"),
                location: *n,
                ty: "vec4".into(),
            });
        }
    }

    // Stand-ins for built-ins naga lacks on some argument types, before any user function.
    if stand_ins {
        let declarations = builtins::declarations(toks);
        if !declarations.is_empty() {
            out.gen(&declarations, None);
        }
    }

    // The block goes after this stage's first uniform and after every struct it needs.
    let items = &a.globals.items;
    let first_uniform = items.iter().position(|it| match &it.kind {
        ItemKind::Interface(d) => d.storage == Storage::Uniform && layout::sampler(&d.ty).is_none(),
        _ => false,
    });
    let mut struct_positions = Vec::new();
    for (name, _) in &p.block_structs {
        if let Some(pos) = items.iter().position(
            |it| matches!(&it.kind, ItemKind::Other { defines_struct: Some(n) } if n == name),
        ) {
            struct_positions.push(pos);
        }
    }
    let block_at = first_uniform
        .into_iter()
        .chain(struct_positions.iter().copied())
        .max();
    let has_block = !p.entries.is_empty();
    if has_block && block_at.is_none() {
        emit_block(a, si, p, &mut out);
    }

    let mut rw = Rewriter::new(
        a.file,
        a.stage,
        a.pre.dialect,
        toks,
        &p.namer,
        &p.samplers,
        &p.wraps,
    );
    let split_io = items.iter().any(|it| match &it.kind {
        ItemKind::Interface(d) => {
            d.storage != Storage::Uniform
                && d.declarators
                    .iter()
                    .any(|dec| parts(&d.ty, dec.array).is_some())
        }
        _ => false,
    });
    rw.wrap_main = a.stage == Stage::Vertex || split_io;
    rw.stand_ins = stand_ins;
    let mut copies = Copies::default();
    let mut attribute_location = 0;
    for (index, item) in items.iter().enumerate() {
        match &item.kind {
            ItemKind::Precision => {}
            ItemKind::Invariant(names) => {
                for &n in names {
                    if toks[n].text == "gl_Position" && a.stage == Stage::Vertex {
                        out.token(&toks[item.tokens.start], "invariant");
                        out.token(&toks[n], "gl_Position");
                        out.gen(";", Some(toks[n].span.clone()));
                    }
                }
            }
            ItemKind::Interface(d) => {
                declare(
                    a,
                    p,
                    d,
                    &mut out,
                    &mut interface,
                    &mut attribute_location,
                    &mut copies,
                );
            }
            ItemKind::Other { .. } => rw.rewrite(item.tokens.clone(), &mut out)?,
        }
        if has_block && block_at == Some(index) {
            emit_block(a, si, p, &mut out);
        }
    }
    out.break_line();
    if rw.wrap_main {
        // The user's main runs inside a generated one that copies split inputs and outputs
        // (see `parts`) and, in the vertex stage, remaps z: GL clip space has z in [-w, w],
        // halfway's (naga's, Vulkan's) z in [0, w]. Running after the whole user main covers
        // early `return`s too.
        let mut body = String::from("\nvoid main() {\n");
        for line in &copies.inputs {
            body.push_str(&format!("    {line}\n"));
        }
        body.push_str("    halfway_main();\n");
        for line in &copies.outputs {
            body.push_str(&format!("    {line}\n"));
        }
        if a.stage == Stage::Vertex {
            body.push_str(
                "    // GL clip space has z in [-w, w]; Vulkan's (and naga's) has z in [0, w].\n",
            );
            body.push_str("    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;\n");
        }
        body.push_str("}\n");
        out.gen(&body, None);
    }
    if has_block {
        interface.uniform_blocks.push(UniformBlock {
            name: BLOCK_NAME.to_owned(),
            set: 0,
            binding: 0,
            size: p.block_size,
            members: p.members.clone(),
        });
    }
    for item in items {
        if let ItemKind::Interface(d) = &item.kind {
            if d.storage == Storage::Uniform {
                for dec in &d.declarators {
                    if let Some(b) = p.bindings.get(&dec.name) {
                        interface.samplers.push(b.clone());
                    }
                }
            }
        }
    }
    Ok(Lowered {
        stage: a.stage,
        glsl: out.text,
        interface,
        source_map: SourceMap { map: out.map },
    })
}

/// The gathered uniform block (after copies of the structs it needs that this stage lacks).
fn emit_block(a: &Analysis<'_>, si: usize, p: &Program, out: &mut emit::Out<'_>) {
    out.break_line();
    for (name, _) in &p.block_structs {
        if a.globals.structs.contains_key(name) {
            continue;
        }
        // Declared only by the other stage: copy its definition (no source of ours to map to).
        if let Some(def) = p.structs.get(name) {
            let mut text = format!("struct {} {{", p.namer.get(name));
            for m in &def.members {
                let array = m.array.map(|n| format!("[{n}]")).unwrap_or_default();
                text.push_str(&format!(
                    " {} {}{array};",
                    p.namer.get(&m.ty),
                    p.namer.get(&m.name)
                ));
            }
            text.push_str(" };\n");
            out.gen(&text, None);
        }
    }
    let anchor = |tok: usize| Some(a.pre.tokens[tok].span.clone());
    out.gen(
        &format!("layout(std140, set = 0, binding = 0) uniform {BLOCK_NAME} {{\n"),
        None,
    );
    for (e, origin) in &p.entries {
        let (ty_span, name_span) = match origin {
            Some((s, ty_tok, name_tok)) if *s == si => (anchor(*ty_tok), anchor(*name_tok)),
            _ => (None, None),
        };
        let name = p.namer.get(&e.name);
        let (ty, array) = match p.wraps.get(&e.name) {
            Some(Wrap::Bool) => ("int".to_owned(), e.array),
            Some(Wrap::BVec(n)) => (format!("ivec{n}"), e.array),
            Some(Wrap::Mat2Rows(c)) => ("vec4".to_owned(), Some(*c)),
            Some(Wrap::Padded { kind: 'f', .. }) => ("vec4".to_owned(), e.array),
            Some(Wrap::Padded { .. }) => ("ivec4".to_owned(), e.array),
            Some(Wrap::Index0) => (p.namer.get(&e.ty).to_owned(), Some(1)),
            None => (p.namer.get(&e.ty).to_owned(), e.array),
        };
        out.gen("    ", None);
        out.gen(&ty, ty_span);
        out.gen(" ", None);
        out.gen(name, name_span.clone());
        if let Some(n) = array {
            out.gen(&format!("[{n}]"), name_span.clone());
        }
        out.gen(";\n", None);
    }
    out.gen("};\n", None);
    out.break_line();
}

/// Statements of the generated `main` that move split inputs and outputs.
#[derive(Default)]
struct Copies {
    inputs: Vec<String>,
    outputs: Vec<String>,
}

/// naga allows only scalars and vectors as entry-point inputs and outputs, so a matrix or an
/// array attribute or varying becomes a private global plus one vector per location, copied in
/// the generated `main`. Returns (part type, index expression) per location, or `None` for
/// types that need no split.
fn parts(ty: &str, array: Option<u32>) -> Option<Vec<(String, String)>> {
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
fn declare(
    a: &Analysis<'_>,
    p: &Program,
    d: &InterfaceDecl,
    out: &mut emit::Out<'_>,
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
