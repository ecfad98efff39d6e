//! Rewrites the tokens of functions and ordinary globals into GLSL 450: legacy built-ins
//! (`gl_FragColor`, `texture2D`, `gl_FragCoord`), uses of uniforms whose storage type differs
//! from their declared type (bool, mat2), renamed identifiers, dropped precision qualifiers.

use std::collections::{BTreeMap, BTreeSet};
use std::ops::Range;

use pp_rs::token::Punct;

use crate::diagnostic::Diagnostic;
use crate::source::Stage;

use super::emit::Out;
use super::names::Namer;
use super::tokens::{Dialect, Kind, Tok};

/// How a uniform stored under a different type than declared is read back.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrap {
    /// `bool` stored as `int`: read as `(x != 0)`.
    Bool,
    /// `bvecN` stored as `ivecN`: read as `notEqual(x, ivecN(0))`.
    BVec(u32),
    /// `matCx2` stored as `vec4 x[C]` (naga cannot lay out two-row matrices in std140, and
    /// WGSL has no `vec2` array with std140's 16-byte stride; `vec4` columns have the same
    /// offsets): read as `matCx2(x[0].xy, ..)`.
    Mat2Rows(u32),
    /// A struct stored as a one-element array (for its std140 alignment): read as `x[0]`.
    Index0,
    /// A struct with `bool` members, stored as a one-element array of its storage struct
    /// (`uniforms::stored`): read as `halfway_load_S(x[0])`.
    Load,
    /// An array of a scalar or two-component vector (`float`, `int`, `bool`, `vec2`, `ivec2`,
    /// `bvec2`; `kind` `f`, `i` or `b`, `rows` 1 or 2): std140 gives each element 16 bytes,
    /// which WGSL cannot say of such an array, so it is stored as `vec4`/`ivec4 x[N]` (the
    /// same offsets) and read as `x[i].x` / `x[i].xy` (bools compared with 0).
    Padded { kind: char, rows: u32 },
}

/// What a combined sampler uniform became.
#[derive(Clone, Debug)]
pub struct SplitSampler {
    pub ty: String,
    /// `2D`, `Cube`, `1D`, `3D`.
    pub dim: &'static str,
    pub texture: String,
    pub sampler: String,
}

pub struct Rewriter<'a> {
    pub file: &'a str,
    pub stage: Stage,
    pub dialect: Dialect,
    pub toks: &'a [Tok],
    pub namer: &'a Namer,
    pub samplers: &'a BTreeMap<String, SplitSampler>,
    pub wraps: &'a BTreeMap<String, Wrap>,
    /// Names that shadow a wrapped uniform or a sampler in the current scopes.
    scopes: Vec<BTreeSet<String>>,
    /// Parameters of the function being declared, which go into its body's scope.
    params: BTreeSet<String>,
    /// Whether the user's `main` becomes `halfway_main`, called by a generated `main`.
    pub wrap_main: bool,
    /// Calls of built-ins naga lacks on some argument types go to stand-ins (`builtins.rs`).
    pub stand_ins: bool,
    /// Struct comparisons written as `halfway_equal` calls (`equality.rs`), with stand-ins.
    pub splices: super::equality::Splices,
    /// Two-row matrix members of structs, stored as `matCx4` (`two_row.rs`).
    pub two_row: super::two_row::Edits,
    /// Uniforms read through a load function ([`Wrap::Load`]) → their struct's (new) name.
    pub loads: BTreeMap<String, String>,
    /// `const int` locals with a literal value in the function being written: naga's reader
    /// cannot size a local array with them (`vec3 v[n + n]`), so sizes get the value.
    /// (name, value, scope depth), innermost last.
    local_consts: Vec<(String, String, usize)>,
}

/// Legacy lookup → (GLSL 450 function, sampler dimension it takes).
fn lookup(name: &str) -> Option<(&'static str, &'static str)> {
    Some(match name {
        "texture2D" => ("texture", "2D"),
        "texture2DProj" => ("textureProj", "2D"),
        "texture2DLod" | "texture2DLodEXT" => ("textureLod", "2D"),
        "texture2DProjLod" | "texture2DProjLodEXT" => ("textureProjLod", "2D"),
        "texture2DGradEXT" => ("textureGrad", "2D"),
        "texture2DProjGradEXT" => ("textureProjGrad", "2D"),
        "textureCube" => ("texture", "Cube"),
        "textureCubeLod" | "textureCubeLodEXT" => ("textureLod", "Cube"),
        "textureCubeGradEXT" => ("textureGrad", "Cube"),
        "texture1D" => ("texture", "1D"),
        "texture1DProj" => ("textureProj", "1D"),
        "texture1DLod" => ("textureLod", "1D"),
        "texture1DProjLod" => ("textureProjLod", "1D"),
        "texture3D" => ("texture", "3D"),
        "texture3DProj" => ("textureProj", "3D"),
        "texture3DLod" => ("textureLod", "3D"),
        "texture3DProjLod" => ("textureProjLod", "3D"),
        _ => return None,
    })
}

const SAMPLER_TYPES: &[&str] = &[
    "sampler1D",
    "sampler2D",
    "sampler3D",
    "samplerCube",
    "sampler1DShadow",
    "sampler2DShadow",
    "sampler2DRect",
    "sampler2DRectShadow",
    "samplerExternalOES",
];

/// Built-ins of GLSL 1.10's compatibility profile that halfway does not map.
const COMPATIBILITY: &[&str] = &[
    "gl_Vertex",
    "gl_Normal",
    "gl_Color",
    "gl_SecondaryColor",
    "gl_FogCoord",
    "gl_MultiTexCoord0",
    "gl_MultiTexCoord1",
    "gl_MultiTexCoord2",
    "gl_MultiTexCoord3",
    "gl_MultiTexCoord4",
    "gl_MultiTexCoord5",
    "gl_MultiTexCoord6",
    "gl_MultiTexCoord7",
    "gl_ModelViewMatrix",
    "gl_ProjectionMatrix",
    "gl_ModelViewProjectionMatrix",
    "gl_TextureMatrix",
    "gl_NormalMatrix",
    "gl_ModelViewMatrixInverse",
    "gl_ProjectionMatrixInverse",
    "gl_ModelViewProjectionMatrixInverse",
    "gl_ModelViewMatrixTranspose",
    "gl_NormalScale",
    "gl_ClipPlane",
    "gl_Point",
    "gl_FrontMaterial",
    "gl_BackMaterial",
    "gl_LightSource",
    "gl_LightModel",
    "gl_FrontLightModelProduct",
    "gl_BackLightModelProduct",
    "gl_FrontLightProduct",
    "gl_BackLightProduct",
    "gl_TextureEnvColor",
    "gl_EyePlaneS",
    "gl_EyePlaneT",
    "gl_EyePlaneR",
    "gl_EyePlaneQ",
    "gl_ObjectPlaneS",
    "gl_ObjectPlaneT",
    "gl_ObjectPlaneR",
    "gl_ObjectPlaneQ",
    "gl_Fog",
    "gl_FrontColor",
    "gl_BackColor",
    "gl_FrontSecondaryColor",
    "gl_BackSecondaryColor",
    "gl_TexCoord",
    "gl_FogFragCoord",
    "gl_ClipVertex",
    "gl_SecondaryColor",
    // Built-in constants of the other dialect (the own dialect's are `builtin_constant`'s).
    "gl_MaxLights",
    "gl_MaxClipPlanes",
    "gl_MaxTextureUnits",
    "gl_MaxTextureCoords",
    "gl_MaxVertexUniformComponents",
    "gl_MaxVaryingFloats",
    "gl_MaxFragmentUniformComponents",
    "gl_MaxVertexUniformVectors",
    "gl_MaxVaryingVectors",
    "gl_MaxFragmentUniformVectors",
    "gl_DepthRangeParameters",
];

/// Words after which an identifier is being declared (so it may shadow a uniform).
fn is_type_word(word: &str) -> bool {
    super::layout::builtin(word).is_some() || word == "void"
}

/// Whether `toks[i]` is inside the size of an array declaration (`T name[ .. ]`).
fn in_array_size(toks: &[Tok], i: usize) -> bool {
    let mut depth = 0i32;
    for k in (0..i).rev() {
        let t = &toks[k];
        match t.kind {
            Kind::Punct(Punct::RightBracket | Punct::RightParen) => depth += 1,
            Kind::Punct(Punct::LeftParen) => depth -= 1,
            Kind::Punct(Punct::LeftBracket) if depth == 0 => {
                return k >= 2
                    && toks[k - 1].kind == Kind::Ident
                    && toks[k - 2].ident().is_some_and(is_type_word);
            }
            Kind::Punct(Punct::LeftBracket) => depth -= 1,
            Kind::Punct(Punct::Semicolon | Punct::LeftBrace | Punct::RightBrace) => return false,
            _ => {}
        }
        if depth < 0 {
            return false;
        }
    }
    false
}

impl<'a> Rewriter<'a> {
    pub fn new(
        file: &'a str,
        stage: Stage,
        dialect: Dialect,
        toks: &'a [Tok],
        namer: &'a Namer,
        samplers: &'a BTreeMap<String, SplitSampler>,
        wraps: &'a BTreeMap<String, Wrap>,
    ) -> Self {
        Rewriter {
            file,
            stage,
            dialect,
            toks,
            namer,
            samplers,
            wraps,
            scopes: Vec::new(),
            params: BTreeSet::new(),
            wrap_main: stage == Stage::Vertex,
            stand_ins: false,
            splices: super::equality::Splices::default(),
            two_row: super::two_row::Edits::default(),
            loads: BTreeMap::new(),
            local_consts: Vec::new(),
        }
    }

    fn shadowed(&self, name: &str) -> bool {
        self.scopes.iter().any(|s| s.contains(name))
    }

    fn err(&self, tok: &Tok, message: impl Into<String>, label: &str) -> Diagnostic {
        Diagnostic::error(self.file, message)
            .with_span(tok.span.clone())
            .with_label(label)
    }

    /// Writes one identifier as its new name (renames, the vertex stage's `main`).
    pub fn name(&self, word: &str) -> String {
        if word == "main" && self.wrap_main {
            return "halfway_main".to_owned();
        }
        self.namer.get(word).to_owned()
    }

    /// Rewrites the tokens in `range` (one global construct) into `out`.
    pub fn rewrite(&mut self, range: Range<usize>, out: &mut Out<'_>) -> Result<(), Diagnostic> {
        let toks = self.toks;
        let mut i = range.start;
        while i < range.end {
            let tok = &toks[i];
            match tok.kind {
                Kind::Punct(Punct::LeftBrace) => {
                    let params = std::mem::take(&mut self.params);
                    self.scopes.push(params);
                }
                Kind::Punct(Punct::RightBrace) => {
                    self.scopes.pop();
                    let depth = self.scopes.len();
                    self.local_consts.retain(|(_, _, d)| *d <= depth);
                }
                Kind::Punct(Punct::Semicolon) if self.scopes.is_empty() => self.params.clear(),
                _ => {}
            }
            if let Some(call) = self.splices.before.get(&i) {
                out.place(tok, call);
                out.gen_prefix(call, Some(tok.span.clone()));
            }
            if let Some(open) = self.two_row.before.get(&i) {
                out.place(tok, open);
                out.gen_prefix(open, Some(tok.span.clone()));
            }
            let from = i;
            if let Some(stored) = self.two_row.replace.get(&i) {
                out.token(tok, stored);
                i += 1;
            } else if self.splices.operators.contains(&i) {
                out.gen(",", Some(tok.span.clone()));
                i += 1;
            } else if tok.kind != Kind::Ident {
                out.token(tok, &tok.text);
                i += 1;
            } else {
                i = self.ident(i, range.end, out)?;
            }
            for (k, t) in toks.iter().enumerate().take(i).skip(from) {
                if let Some(close) = self.two_row.after.get(&k) {
                    out.gen(close, Some(t.span.clone()));
                }
                if self.splices.after.contains(&k) {
                    out.gen(")", Some(t.span.clone()));
                }
            }
        }
        Ok(())
    }

    /// Handles the identifier at `i`; returns the index after what it consumed.
    fn ident(&mut self, i: usize, end: usize, out: &mut Out<'_>) -> Result<usize, Diagnostic> {
        let toks = self.toks;
        let tok = &toks[i];
        let word = tok.text.as_str();
        let next = |k: usize| toks.get(i + k).filter(|_| i + k < end);
        let prev_is_dot = i > 0 && toks[i - 1].is(Punct::Dot);
        if prev_is_dot {
            // A member or swizzle: only renames apply.
            out.token(tok, self.namer.get(word));
            return Ok(i + 1);
        }
        // `const int n = 3;` in a body; `n` in an array size of a local declaration.
        if !self.scopes.is_empty()
            && i > 1
            && toks[i - 1].is_ident("int")
            && toks[i - 2].is_ident("const")
        {
            if let (Some(eq), Some(value), Some(semi)) = (next(1), next(2), next(3)) {
                if eq.is(Punct::Equal) && value.kind == Kind::Int && semi.is(Punct::Semicolon) {
                    let depth = self.scopes.len();
                    self.local_consts
                        .push((word.to_owned(), value.text.clone(), depth));
                }
            }
        }
        let local_const = self.local_consts.iter().rev().find(|(n, ..)| n == word);
        if let Some((_, value, _)) = local_const.filter(|_| in_array_size(toks, i)) {
            out.token(tok, value);
            return Ok(i + 1);
        }
        // Declarations shadow uniforms that get special treatment.
        let declared = i > 0
            && (toks[i - 1]
                .ident()
                .is_some_and(|w| is_type_word(w) || w == "struct")
                || (toks[i - 1].kind == Kind::Ident
                    && next(1).is_some_and(|t| t.is(Punct::Equal))));
        if declared && (self.wraps.contains_key(word) || self.samplers.contains_key(word)) {
            if self.scopes.is_empty() {
                self.params.insert(word.to_owned());
            } else if let Some(scope) = self.scopes.last_mut() {
                scope.insert(word.to_owned());
            }
        }
        match word {
            "lowp" | "mediump" | "highp" => return Ok(i + 1),
            // `const` on a parameter (`f(const in ivec4 p)`, ESSL 1.00 §6.1.1): a promise not
            // to write the parameter, which naga's GLSL front end does not parse. Dropped; the
            // GLSL 1.x front end (glslang's reference check) enforces it.
            "const"
                if self.scopes.is_empty()
                    && i > 0
                    && (toks[i - 1].is(Punct::LeftParen) || toks[i - 1].is(Punct::Comma)) =>
            {
                return Ok(i + 1)
            }
            "precision" => {
                // A precision statement inside a function: drop it with its `;`.
                let mut j = i;
                while j < end && !toks[j].is(Punct::Semicolon) {
                    j += 1;
                }
                return Ok((j + 1).min(end));
            }
            "attribute" | "varying" | "uniform" => {
                return Err(self.err(
                    tok,
                    format!("`{word}` is only allowed on global declarations"),
                    "not at global scope",
                ))
            }
            _ => {}
        }
        if SAMPLER_TYPES.contains(&word) {
            let in_params = self.scopes.is_empty();
            let message = if in_params {
                format!("a `{word}` function parameter is not supported by halfway's lowering")
            } else {
                format!("`{word}` outside a `uniform` declaration is not supported by halfway's lowering")
            };
            return Err(self
                .err(tok, message, "samplers must be uniforms here")
                .with_note("Vulkan GLSL splits samplers into a texture and a sampler; halfway rewrites only lookups on `uniform` samplers: use the uniform in the function directly"));
        }
        if self.samplers.contains_key(word) && !self.shadowed(word) {
            return Err(self
                .err(tok, format!("sampler `{word}` used other than as the first argument of a texture lookup"), "not supported here")
                .with_note("halfway's lowering splits each sampler uniform into a texture and a sampler and rewrites only `texture2D(s, ..)`-style lookups"));
        }
        if let Some((new, dim)) = lookup(word) {
            if next(1).is_some_and(|t| t.is(Punct::LeftParen)) {
                return self.texture_call(i, end, new, dim, out);
            }
        }
        if matches!(
            word,
            "shadow1D"
                | "shadow2D"
                | "shadow1DProj"
                | "shadow2DProj"
                | "shadow1DLod"
                | "shadow2DLod"
                | "shadow2DProjLod"
                | "shadow2DEXT"
                | "shadow2DProjEXT"
        ) {
            return Err(self.err(
                tok,
                format!("`{word}` (shadow samplers) is not supported by halfway's lowering"),
                "not supported",
            ));
        }
        if word.starts_with("gl_") {
            return self.builtin(i, end, out);
        }
        if let Some(&wrap) = self.wraps.get(word).filter(|_| !self.shadowed(word)) {
            return self.wrapped(i, end, wrap, out);
        }
        if let Some(stand_in) = super::builtins::replacement(self.toks, i)
            .filter(|_| self.stand_ins && next(1).is_some_and(|t| t.is(Punct::LeftParen)))
        {
            out.token(tok, &stand_in);
            return Ok(i + 1);
        }
        out.token(tok, &self.name(word));
        Ok(i + 1)
    }

    /// `texture2D(s, ...)` → `texture(sampler2D(s_texture, s_sampler), ...)`.
    fn texture_call(
        &mut self,
        i: usize,
        end: usize,
        new: &str,
        dim: &str,
        out: &mut Out<'_>,
    ) -> Result<usize, Diagnostic> {
        let toks = self.toks;
        let tok = &toks[i];
        let arg = toks.get(i + 2).filter(|_| i + 2 < end);
        let after = toks.get(i + 3).filter(|_| i + 3 < end);
        let sampler = arg
            .and_then(Tok::ident)
            .filter(|w| !self.shadowed(w))
            .and_then(|w| self.samplers.get(w))
            .filter(|_| after.is_some_and(|t| t.is(Punct::Comma) || t.is(Punct::RightParen)));
        let Some(sampler) = sampler else {
            let at = arg.unwrap_or(tok);
            return Err(self
                .err(at, format!("the first argument of `{}` must name a `uniform` sampler", tok.text), "expected a sampler uniform")
                .with_note("halfway's lowering rewrites lookups on `uniform sampler2D`/`samplerCube` variables only (no sampler parameters or arrays)"));
        };
        let arg = arg.unwrap_or(tok);
        if sampler.dim != dim {
            return Err(self.err(
                arg,
                format!(
                    "`{}` takes a sampler{dim}, but `{}` is a `{}`",
                    tok.text, arg.text, sampler.ty
                ),
                "wrong sampler type",
            ));
        }
        out.token(tok, new);
        out.token(&toks[i + 1], "(");
        out.place(arg, "sampler");
        out.gen_after(
            arg,
            &format!("sampler{dim}({}, {})", sampler.texture, sampler.sampler),
        );
        Ok(i + 3)
    }

    /// Uniform stored under another type: wrap the read (with its index, if any).
    fn wrapped(
        &mut self,
        i: usize,
        end: usize,
        wrap: Wrap,
        out: &mut Out<'_>,
    ) -> Result<usize, Diagnostic> {
        let toks = self.toks;
        let tok = &toks[i];
        let name = self.namer.get(&tok.text).to_owned();
        let span = Some(tok.span.clone());
        match wrap {
            Wrap::Mat2Rows(columns) => {
                out.place(tok, "mat");
                let ty = if columns == 2 {
                    "mat2".to_owned()
                } else {
                    format!("mat{columns}x2")
                };
                let cols: Vec<String> = (0..columns).map(|c| format!("{name}[{c}].xy")).collect();
                out.gen_after(tok, &format!("{ty}({})", cols.join(", ")));
                Ok(i + 1)
            }
            Wrap::Index0 => {
                out.place(tok, &name);
                out.gen_after(tok, &format!("{name}[0]"));
                Ok(i + 1)
            }
            Wrap::Load => {
                let ty = self.loads.get(&tok.text).map_or("", String::as_str);
                out.place(tok, &name);
                out.gen_after(tok, &format!("halfway_load_{ty}({name}[0])"));
                Ok(i + 1)
            }
            Wrap::Bool | Wrap::BVec(_) => {
                // Take the index expression along: `flags[i]` → `(flags[i] != 0)`.
                let mut j = i + 1;
                if toks.get(j).is_some_and(|t| t.is(Punct::LeftBracket)) && j < end {
                    let mut depth = 0;
                    while j < end {
                        if toks[j].is(Punct::LeftBracket) {
                            depth += 1;
                        } else if toks[j].is(Punct::RightBracket) {
                            depth -= 1;
                            if depth == 0 {
                                break;
                            }
                        }
                        j += 1;
                    }
                }
                out.place(tok, "(");
                match wrap {
                    Wrap::Bool => out.gen("(", span.clone()),
                    _ => out.gen("notEqual(", span.clone()),
                }
                out.gen_after(tok, &name);
                let after = if j > i + 1 {
                    self.rewrite(i + 1..(j + 1).min(end), out)?;
                    (j + 1).min(end)
                } else {
                    i + 1
                };
                match wrap {
                    Wrap::BVec(n) => out.gen(&format!(", ivec{n}(0))"), span),
                    _ => out.gen(" != 0)", span),
                }
                Ok(after)
            }
            Wrap::Padded { kind, rows } => {
                let Some(close) = self.index_end(i + 1, end) else {
                    return Err(self
                        .err(tok, format!("the uniform array `{}` used without an index", tok.text), "index it here")
                        .with_note("halfway stores this array with vec4 elements (std140's 16-byte stride) and rewrites indexed reads only"));
                };
                out.place(tok, "(");
                match (kind, rows) {
                    ('b', 1) => out.gen("(", span.clone()),
                    ('b', _) => out.gen("notEqual(", span.clone()),
                    _ => {}
                }
                out.gen_after(tok, &name);
                self.rewrite(i + 1..close + 1, out)?;
                let swizzle = if rows == 1 { ".x" } else { ".xy" };
                match (kind, rows) {
                    ('b', 1) => out.gen(&format!("{swizzle} != 0)"), span),
                    ('b', _) => out.gen(&format!("{swizzle}, ivec2(0))"), span),
                    _ => out.gen(swizzle, span),
                }
                Ok(close + 1)
            }
        }
    }

    /// The index of the `]` closing the `[` at `open`, if `toks[open]` is one.
    fn index_end(&self, open: usize, end: usize) -> Option<usize> {
        let toks = self.toks;
        if open >= end || !toks[open].is(Punct::LeftBracket) {
            return None;
        }
        let mut depth = 0;
        for (j, t) in toks.iter().enumerate().take(end).skip(open) {
            if t.is(Punct::LeftBracket) {
                depth += 1;
            } else if t.is(Punct::RightBracket) {
                depth -= 1;
                if depth == 0 {
                    return Some(j);
                }
            }
        }
        None
    }

    fn builtin(&mut self, i: usize, end: usize, out: &mut Out<'_>) -> Result<usize, Diagnostic> {
        let toks = self.toks;
        let tok = &toks[i];
        let word = tok.text.as_str();
        let fragment = self.stage == Stage::Fragment;
        let vertex = self.stage == Stage::Vertex;
        let wrong_stage = |what: &str| {
            Diagnostic::error(
                self.file,
                format!("`{word}` is not available in the {what} stage"),
            )
            .with_span(tok.span.clone())
            .with_label("wrong stage")
        };
        if let Some(value) = builtin_constant(self.dialect, word) {
            out.token(tok, &value.to_string());
            return Ok(i + 1);
        }
        match word {
            "gl_Position" | "gl_PointSize" if vertex => out.token(tok, word),
            "gl_FrontFacing" | "gl_PointCoord" if fragment => out.token(tok, word),
            "gl_FragDepth" if fragment && self.dialect != Dialect::Es100 => out.token(tok, word),
            "gl_FragDepthEXT" if fragment && self.dialect == Dialect::Es100 => out.token(tok, "gl_FragDepth"),
            "gl_FragColor" if fragment => out.token(tok, "halfway_FragColor"),
            "gl_FragData" if fragment => {
                // The index was checked (and the outputs declared) by the analysis.
                let index = toks.get(i + 2).map_or("0", |t| t.text.as_str());
                out.token(tok, &format!("halfway_FragData{index}"));
                return Ok((i + 4).min(end));
            }
            "gl_DepthRange" => {
                let at = |k: usize| toks.get(i + k).filter(|_| i + k < end);
                let member = match (at(1), at(2)) {
                    (Some(dot), Some(m)) if dot.is(Punct::Dot) => m.ident(),
                    _ => None,
                };
                return match member {
                    Some(m @ ("near" | "far" | "diff")) => {
                        out.token(tok, &format!("{}_{m}", super::DEPTH_RANGE));
                        Ok(i + 3)
                    }
                    _ => Err(self
                        .err(tok, "`gl_DepthRange` used other than as `gl_DepthRange.near`, `.far` or `.diff`", "read a member here")
                        .with_note("halfway lowers each member to a uniform of its own")),
                };
            }
            "gl_FragCoord" if fragment => {
                // GL's window origin is bottom-left, Vulkan's (and naga's) top-left: flip y.
                out.place(tok, "vec4");
                out.gen_after(tok, "vec4(gl_FragCoord.x, halfway_viewportHeight - gl_FragCoord.y, gl_FragCoord.zw)");
            }
            "gl_Position" | "gl_PointSize" => return Err(wrong_stage("fragment")),
            "gl_FrontFacing" | "gl_PointCoord" | "gl_FragColor" | "gl_FragData" | "gl_FragCoord" | "gl_FragDepth" => {
                return Err(wrong_stage("vertex"))
            }
            _ if COMPATIBILITY.contains(&word) => {
                return Err(self
                    .err(tok, format!("`{word}` is not supported in halfway's lowering"), "compatibility-profile built-in")
                    .with_note("declare an `attribute` or `uniform` for it instead; the host then binds it through the interface map"))
            }
            _ => {
                return Err(self
                    .err(tok, format!("undeclared built-in `{word}`"), "not a GLSL ES 1.00 / GLSL 1.20 built-in")
                    .with_note("names starting with `gl_` are reserved for built-ins"))
            }
        }
        Ok(i + 1)
    }
}

/// The built-in constants (ESSL 1.00 §7.4, GLSL 1.20 §7.4) of `dialect`, with the values the
/// specifications give, which are the minimum every implementation provides: Vulkan GLSL has
/// none of these names, so the lowering writes the value (and array sizes may use them).
pub fn builtin_constants(dialect: Dialect) -> &'static [(&'static str, u32)] {
    const ES: [(&str, u32); 8] = [
        ("gl_MaxVertexAttribs", 8),
        ("gl_MaxVertexUniformVectors", 128),
        ("gl_MaxVaryingVectors", 8),
        ("gl_MaxVertexTextureImageUnits", 0),
        ("gl_MaxCombinedTextureImageUnits", 8),
        ("gl_MaxTextureImageUnits", 8),
        ("gl_MaxFragmentUniformVectors", 16),
        ("gl_MaxDrawBuffers", 1),
    ];
    const DESKTOP: [(&str, u32); 12] = [
        ("gl_MaxLights", 8),
        ("gl_MaxClipPlanes", 6),
        ("gl_MaxTextureUnits", 2),
        ("gl_MaxTextureCoords", 2),
        ("gl_MaxVertexAttribs", 16),
        ("gl_MaxVertexUniformComponents", 512),
        ("gl_MaxVaryingFloats", 32),
        ("gl_MaxVertexTextureImageUnits", 0),
        ("gl_MaxCombinedTextureImageUnits", 2),
        ("gl_MaxTextureImageUnits", 2),
        ("gl_MaxFragmentUniformComponents", 64),
        ("gl_MaxDrawBuffers", 1),
    ];
    if dialect == Dialect::Es100 {
        &ES
    } else {
        &DESKTOP
    }
}

fn builtin_constant(dialect: Dialect, word: &str) -> Option<u32> {
    builtin_constants(dialect)
        .iter()
        .find(|(name, _)| *name == word)
        .map(|&(_, v)| v)
}
