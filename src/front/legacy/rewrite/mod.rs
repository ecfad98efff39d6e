//! Rewrites the tokens of functions and ordinary globals into GLSL 450: legacy built-ins
//! (`gl_FragColor`, `texture2D`, `gl_FragCoord`), uses of uniforms whose storage type differs
//! from their declared type (bool, mat2), renamed identifiers, dropped precision qualifiers.
//!
//! This file walks the tokens and sends each identifier to the rewrite it needs:
//! [`textures`] for texture lookups on split samplers, [`wraps`] for reads of uniforms
//! stored under another type, [`gl_builtins`] for the `gl_` names.

mod gl_builtins;
mod textures;
mod wraps;

use std::collections::{BTreeMap, BTreeSet};
use std::ops::Range;

use pp_rs::token::Punct;

use crate::diagnostic::Diagnostic;
use crate::source::Stage;

use super::names::Namer;
use super::text_out::Out;
use super::tokens::{Dialect, Kind, Tok};
use textures::{lookup, SAMPLER_TYPES};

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
}
