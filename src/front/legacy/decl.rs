//! Recognizes the global declarations the lowering must rewrite (`attribute`, `varying`,
//! `uniform`, `precision`, `invariant` redeclarations) and the facts it needs about the rest
//! (struct definitions, integer constants for array sizes). Everything else — functions,
//! `const`s, plain globals — stays a token range for the rewriter: naga parses it later and
//! reports its syntax errors, mapped back through the source map.

use std::collections::BTreeMap;
use std::ops::Range;

use pp_rs::token::Punct;

use crate::diagnostic::Diagnostic;
use crate::interface::QualifierPrecision;

use super::tokens::{Dialect, Kind, Tok};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Storage {
    Attribute,
    Varying,
    Uniform,
}

/// One name of a declaration (`a` and `b[2]` in `varying vec3 a, b[2];`).
#[derive(Clone, Debug)]
pub struct Declarator {
    pub name: String,
    /// Token index of the name.
    pub name_tok: usize,
    pub array: Option<u32>,
    /// Token indices of the initializer, after `=`.
    pub init: Option<Range<usize>>,
    /// Token index of the `,` or `;` that ends the declarator.
    pub end_tok: usize,
}

/// `attribute`/`varying`/`uniform` declaration.
#[derive(Clone, Debug)]
pub struct InterfaceDecl {
    pub storage: Storage,
    pub storage_tok: usize,
    /// `invariant varying`: dropped (naga has invariance for `gl_Position` only).
    #[allow(dead_code)]
    pub invariant: bool,
    pub centroid: bool,
    pub precision: Option<QualifierPrecision>,
    pub ty: String,
    pub ty_tok: usize,
    pub declarators: Vec<Declarator>,
}

/// A struct member (`vec3 position;`, `float w[4];`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Member {
    pub ty: String,
    pub name: String,
    pub array: Option<u32>,
}

#[derive(Clone, Debug)]
pub struct StructDef {
    pub name: String,
    pub members: Vec<Member>,
    /// Token indices from `struct` to the closing `}`.
    pub tokens: Range<usize>,
}

#[derive(Clone, Debug)]
pub enum ItemKind {
    /// `precision mediump float;`: dropped from the code.
    Precision,
    Interface(InterfaceDecl),
    /// `invariant name, ...;` redeclarations (token indices of the names).
    Invariant(Vec<usize>),
    /// Anything else, rewritten token by token. `defines_struct` names a struct it defines.
    Other {
        defines_struct: Option<String>,
    },
}

#[derive(Clone, Debug)]
pub struct Item {
    pub kind: ItemKind,
    /// Token indices of the whole construct.
    pub tokens: Range<usize>,
}

#[derive(Debug, Default)]
pub struct Globals {
    pub items: Vec<Item>,
    pub structs: BTreeMap<String, StructDef>,
    pub default_float_precision: Option<QualifierPrecision>,
}

pub fn precision_of(word: &str) -> Option<QualifierPrecision> {
    match word {
        "lowp" => Some(QualifierPrecision::Lowp),
        "mediump" => Some(QualifierPrecision::Mediump),
        "highp" => Some(QualifierPrecision::Highp),
        _ => None,
    }
}

/// Splits the token stream into global constructs and classifies them.
pub fn globals(file: &str, toks: &[Tok], dialect: Dialect) -> Result<Globals, Diagnostic> {
    let mut globals = Globals::default();
    // Array sizes may name a `const int` or a built-in constant (`gl_MaxVaryingVectors`).
    let mut consts: BTreeMap<String, u32> = super::limits::builtin_constants(dialect)
        .iter()
        .map(|&(name, value)| (name.to_owned(), value))
        .collect();
    for range in split(toks) {
        let item = classify(file, toks, range, &consts, &mut globals)?;
        if let ItemKind::Other { .. } = item.kind {
            if let Some((name, value)) = int_const(&toks[item.tokens.clone()]) {
                consts.insert(name, value);
            }
        }
        globals.items.push(item);
    }
    Ok(globals)
}

/// Global constructs end at a `;` outside brackets, or at the `}` of a function body.
fn split(toks: &[Tok]) -> Vec<Range<usize>> {
    let mut ranges = Vec::new();
    let mut start = 0;
    // (is a brace, opened a function body)
    let mut stack: Vec<(bool, bool)> = Vec::new();
    for (i, t) in toks.iter().enumerate() {
        match t.kind {
            Kind::Punct(Punct::LeftParen | Punct::LeftBracket) => stack.push((false, false)),
            Kind::Punct(Punct::LeftBrace) => {
                let body = stack.is_empty() && i > 0 && toks[i - 1].is(Punct::RightParen);
                stack.push((true, body));
            }
            Kind::Punct(Punct::RightParen | Punct::RightBracket) => {
                stack.pop();
            }
            Kind::Punct(Punct::RightBrace) => {
                if let Some((_, true)) = stack.pop() {
                    if stack.is_empty() {
                        ranges.push(start..i + 1);
                        start = i + 1;
                    }
                }
            }
            Kind::Punct(Punct::Semicolon) if stack.is_empty() => {
                ranges.push(start..i + 1);
                start = i + 1;
            }
            _ => {}
        }
    }
    if start < toks.len() {
        ranges.push(start..toks.len());
    }
    ranges
}

const QUALIFIERS: &[&str] = &[
    "attribute",
    "varying",
    "uniform",
    "invariant",
    "centroid",
    "const",
    "lowp",
    "mediump",
    "highp",
    "in",
    "out",
    "inout",
    "flat",
    "smooth",
    "noperspective",
];

fn classify(
    file: &str,
    toks: &[Tok],
    range: Range<usize>,
    consts: &BTreeMap<String, u32>,
    globals: &mut Globals,
) -> Result<Item, Diagnostic> {
    let item = |kind| Item {
        kind,
        tokens: range.clone(),
    };
    let t = &toks[range.clone()];
    let at = |k: usize| -> Option<&Tok> { t.get(k) };
    if at(0).is_some_and(|t| t.is_ident("precision")) {
        // `precision Q T ;` and nothing else: without its `;`, the statement would run on
        // into the declarations after it and take them out of the program.
        if !at(3).is_some_and(|t| t.is(Punct::Semicolon)) {
            let end = at(2).or(at(1)).unwrap_or(&t[0]).span.end;
            let span = at(3).map_or(end..end, |t| t.span.clone());
            return Err(
                Diagnostic::error(file, "expected `;` after the precision statement")
                    .with_span(span)
                    .with_label("expected `;` before this")
                    .with_note("a precision statement is `precision QUALIFIER TYPE;`"),
            );
        }
        if let (Some(q), Some(ty)) = (at(1), at(2)) {
            if ty.is_ident("float") {
                globals.default_float_precision = q.ident().and_then(precision_of);
            }
        }
        return Ok(item(ItemKind::Precision));
    }
    let mut k = 0;
    let mut storage = None;
    let mut invariant = false;
    let mut centroid = false;
    let mut precision = None;
    while let Some(word) = at(k)
        .and_then(Tok::ident)
        .filter(|w| QUALIFIERS.contains(w))
    {
        let index = range.start + k;
        match word {
            "attribute" => storage = Some((Storage::Attribute, index)),
            "varying" => storage = Some((Storage::Varying, index)),
            "uniform" => storage = Some((Storage::Uniform, index)),
            "invariant" => invariant = true,
            "centroid" => centroid = true,
            "in" | "out" | "inout" | "flat" | "smooth" | "noperspective" => {
                return Err(Diagnostic::error(
                    file,
                    format!("`{word}` on a global declaration is not legacy GLSL"),
                )
                .with_span(toks[index].span.clone())
                .with_label("not in GLSL ES 1.00 / GLSL 1.20")
                .with_note("legacy shaders declare inputs with `attribute` and `varying`; GLSL 1.30 and later go through the GLSL 450 path"));
            }
            w => {
                if let Some(p) = precision_of(w) {
                    precision = Some(p);
                }
            }
        }
        k += 1;
    }
    if invariant && storage.is_none() && k == 1 {
        // `invariant name, name;`
        let mut names = Vec::new();
        let mut j = 1;
        while let Some(tok) = at(j) {
            match tok.kind {
                Kind::Ident => names.push(range.start + j),
                Kind::Punct(Punct::Comma) => {}
                Kind::Punct(Punct::Semicolon) => return Ok(item(ItemKind::Invariant(names))),
                _ => break,
            }
            j += 1;
        }
    }
    let Some((storage, storage_tok)) = storage else {
        let defines_struct = struct_def(file, toks, range.start + k, range.end, consts)?;
        let name = defines_struct.as_ref().map(|s| s.name.clone());
        if let Some(def) = defines_struct {
            globals.structs.insert(def.name.clone(), def);
        }
        return Ok(item(ItemKind::Other {
            defines_struct: name,
        }));
    };
    let ty_tok = range.start + k;
    let ty = match toks.get(ty_tok).filter(|_| ty_tok < range.end) {
        Some(t) if t.is_ident("struct") => {
            return Err(Diagnostic::error(
                file,
                "a struct defined inside a declaration is not supported by halfway's lowering",
            )
            .with_span(t.span.clone())
            .with_label("define the struct first, then declare the variable")
            .with_note("e.g. `struct Light { vec3 position; }; uniform Light light;`"))
        }
        Some(t) if t.kind == Kind::Ident => t.text.clone(),
        Some(t) => return Err(expected(file, t, "a type name")),
        None => return Err(end(file, toks, range.end, "a type name")),
    };
    let j = ty_tok + 1;
    if toks.get(j).is_some_and(|t| t.is(Punct::LeftBracket)) && j < range.end {
        return Err(Diagnostic::error(
            file,
            "array types before the name (`float[4] x`) are not supported by halfway's lowering",
        )
        .with_span(toks[j].span.clone())
        .with_label("write the size after the name: `float x[4]`"));
    }
    let declarators = declarators(file, toks, j..range.end, storage_tok, consts)?;
    Ok(item(ItemKind::Interface(InterfaceDecl {
        storage,
        storage_tok,
        invariant,
        centroid,
        precision,
        ty,
        ty_tok,
        declarators,
    })))
}

/// The declarators (`name[size] = init`, comma-separated, up to the `;`) of the declaration
/// whose storage qualifier is at `storage_tok`, in `tokens` (from the first name on).
fn declarators(
    file: &str,
    toks: &[Tok],
    tokens: Range<usize>,
    storage_tok: usize,
    consts: &BTreeMap<String, u32>,
) -> Result<Vec<Declarator>, Diagnostic> {
    let (mut j, limit) = (tokens.start, tokens.end);
    let mut declarators = Vec::new();
    loop {
        let name_tok = j;
        let name = match toks.get(j).filter(|_| j < limit) {
            Some(t) if t.kind == Kind::Ident => t.text.clone(),
            Some(t) => return Err(expected(file, t, "a name")),
            None => return Err(end(file, toks, limit, "a name")),
        };
        j += 1;
        let mut array = None;
        if toks.get(j).is_some_and(|t| t.is(Punct::LeftBracket)) && j < limit {
            let close = (j..limit).find(|&c| toks[c].is(Punct::RightBracket));
            let Some(close) = close else {
                return Err(end(file, toks, limit, "`]`"));
            };
            array = Some(array_len(file, toks, j + 1..close, consts)?);
            j = close + 1;
        }
        let mut init = None;
        if toks.get(j).is_some_and(|t| t.is(Punct::Equal)) && j < limit {
            let start = j + 1;
            let mut depth = 0i32;
            while j < limit {
                match toks[j].kind {
                    Kind::Punct(Punct::LeftParen | Punct::LeftBracket | Punct::LeftBrace) => {
                        depth += 1
                    }
                    Kind::Punct(Punct::RightParen | Punct::RightBracket | Punct::RightBrace) => {
                        depth -= 1
                    }
                    Kind::Punct(Punct::Comma | Punct::Semicolon) if depth == 0 => break,
                    _ => {}
                }
                j += 1;
            }
            init = Some(start..j);
        }
        match toks.get(j).filter(|_| j < limit) {
            Some(t) if t.is(Punct::Comma) || t.is(Punct::Semicolon) => {
                let last = t.is(Punct::Semicolon);
                declarators.push(Declarator {
                    name,
                    name_tok,
                    array,
                    init,
                    end_tok: j,
                });
                j += 1;
                if last {
                    break;
                }
            }
            Some(t) if t.is(Punct::LeftParen) => {
                return Err(Diagnostic::error(
                    file,
                    "a function cannot be an attribute, varying or uniform",
                )
                .with_span(toks[storage_tok].span.clone()))
            }
            Some(t) => return Err(expected(file, t, "`,` or `;`")),
            None => return Err(end(file, toks, limit, "`;`")),
        }
    }
    Ok(declarators)
}

/// `struct Name { members }` at `start`, if the construct begins with one.
fn struct_def(
    file: &str,
    toks: &[Tok],
    start: usize,
    end_: usize,
    consts: &BTreeMap<String, u32>,
) -> Result<Option<StructDef>, Diagnostic> {
    if !toks.get(start).is_some_and(|t| t.is_ident("struct")) || start >= end_ {
        return Ok(None);
    }
    let Some(name) = toks
        .get(start + 1)
        .and_then(Tok::ident)
        .filter(|_| start + 1 < end_)
    else {
        return Ok(None);
    };
    if !toks.get(start + 2).is_some_and(|t| t.is(Punct::LeftBrace)) {
        return Ok(None);
    }
    let mut members = Vec::new();
    let mut j = start + 3;
    loop {
        while toks
            .get(j)
            .and_then(Tok::ident)
            .is_some_and(|w| precision_of(w).is_some())
        {
            j += 1;
        }
        match toks.get(j).filter(|_| j < end_) {
            Some(t) if t.is(Punct::RightBrace) => break,
            Some(t) if t.kind == Kind::Ident => {}
            Some(t) => return Err(expected(file, t, "a member type or `}`")),
            None => return Err(end(file, toks, end_, "`}`")),
        }
        let ty = toks[j].text.clone();
        j += 1;
        loop {
            let name = match toks.get(j).filter(|_| j < end_) {
                Some(t) if t.kind == Kind::Ident => t.text.clone(),
                Some(t) => return Err(expected(file, t, "a member name")),
                None => return Err(end(file, toks, end_, "a member name")),
            };
            j += 1;
            let mut array = None;
            if toks.get(j).is_some_and(|t| t.is(Punct::LeftBracket)) {
                let close = (j..end_).find(|&c| toks[c].is(Punct::RightBracket));
                let Some(close) = close else {
                    return Err(end(file, toks, end_, "`]`"));
                };
                array = Some(array_len(file, toks, j + 1..close, consts)?);
                j = close + 1;
            }
            members.push(Member {
                ty: ty.clone(),
                name,
                array,
            });
            match toks.get(j).filter(|_| j < end_) {
                Some(t) if t.is(Punct::Comma) => j += 1,
                Some(t) if t.is(Punct::Semicolon) => {
                    j += 1;
                    break;
                }
                Some(t) => return Err(expected(file, t, "`,` or `;`")),
                None => return Err(end(file, toks, end_, "`;`")),
            }
        }
    }
    Ok(Some(StructDef {
        name: name.to_owned(),
        members,
        tokens: start..j + 1,
    }))
}

/// `const int NAME = 4;`, the one kind of constant legacy array sizes use besides literals.
fn int_const(t: &[Tok]) -> Option<(String, u32)> {
    let words: Vec<&Tok> = t
        .iter()
        .filter(|t| t.ident().and_then(precision_of).is_none())
        .collect();
    match words.as_slice() {
        [c, ty, name, eq, value, semi]
            if c.is_ident("const")
                && ty.is_ident("int")
                && name.kind == Kind::Ident
                && eq.is(Punct::Equal)
                && value.kind == Kind::Int
                && semi.is(Punct::Semicolon) =>
        {
            Some((name.text.clone(), value.text.parse().ok()?))
        }
        _ => None,
    }
}

fn array_len(
    file: &str,
    toks: &[Tok],
    range: Range<usize>,
    consts: &BTreeMap<String, u32>,
) -> Result<u32, Diagnostic> {
    let t = &toks[range.clone()];
    let value = match t {
        [n] if n.kind == Kind::Int => n.text.trim_end_matches(['u', 'U']).parse::<u32>().ok(),
        [n] if n.kind == Kind::Ident => consts.get(&n.text).copied(),
        _ => None,
    };
    let span = match (t.first(), t.last()) {
        (Some(a), Some(b)) => a.span.start..b.span.end.max(a.span.start),
        _ => toks
            .get(range.start.saturating_sub(1))
            .map_or(0..0, |t| t.span.clone()),
    };
    match value {
        Some(n) if n > 0 && n <= 1 << 16 => Ok(n),
        _ => Err(Diagnostic::error(
            file,
            "array size must be a positive integer literal or `const int`",
        )
        .with_span(span)
        .with_label("halfway's lowering cannot evaluate this size")),
    }
}

pub fn expected(file: &str, t: &Tok, what: &str) -> Diagnostic {
    Diagnostic::error(file, format!("expected {what}, found `{}`", t.text))
        .with_span(t.span.clone())
        .with_label(format!("expected {what}"))
}

fn end(file: &str, toks: &[Tok], at: usize, what: &str) -> Diagnostic {
    let span = toks
        .get(at.saturating_sub(1))
        .map_or(0..0, |t| t.span.end..t.span.end);
    Diagnostic::error(
        file,
        format!("expected {what}, found the end of the declaration"),
    )
    .with_span(span)
    .with_label(format!("expected {what}"))
}
