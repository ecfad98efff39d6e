//! Struct `==` and `!=` (ESSL 1.00 §5.7: two structs are equal when every member is), which
//! naga's GLSL reader refuses ("Can't resolve type: IncompatibleOperands").
//!
//! Like the built-in stand-ins (`builtins.rs`), this applies only when naga rejected the
//! plain lowering. Each struct without array members gets `bool halfway_equal(S a, S b)`,
//! written right after its definition (member by member, nested structs through their own
//! overload), and each comparison one of whose operands is a variable of a struct type or a
//! struct constructor becomes `halfway_equal(l, r)` or `!halfway_equal(l, r)`. The lowering has
//! no expression tree, so an operand is recognised only where the tokens around it leave no
//! doubt: a variable with member, index and call suffixes, bounded by `(`, `,`, `;`, `=`, `?`,
//! `:`, `&&`, `||`, `^^` or `return`. Other comparisons stay as written (naga then reports
//! them, located).

use std::collections::{BTreeMap, BTreeSet};

use pp_rs::token::Punct;

use super::decl::StructDef;
use super::names::Namer;
use super::tokens::{Kind, Tok};

/// Text the rewriter adds around the comparisons it rewrites, by token index.
#[derive(Debug, Default)]
pub struct Splices {
    /// Written before the token (the left operand's first).
    pub before: BTreeMap<usize, &'static str>,
    /// The `==` / `!=` tokens, written as `,`.
    pub operators: BTreeSet<usize>,
    /// Tokens after which `)` closes the call (the right operand's last).
    pub after: BTreeSet<usize>,
}

impl Splices {
    pub fn is_empty(&self) -> bool {
        self.operators.is_empty()
    }
}

/// Tokens that may stand before a left operand or after a right one: everything that binds
/// less tightly than `==`.
fn bounds_left(t: &Tok) -> bool {
    matches!(
        t.kind,
        Kind::Punct(
            Punct::LeftParen
                | Punct::Comma
                | Punct::Semicolon
                | Punct::LeftBrace
                | Punct::RightBrace
                | Punct::Equal
                | Punct::Question
                | Punct::Colon
                | Punct::LogicalAnd
                | Punct::LogicalOr
                | Punct::LogicalXor
        )
    ) || t.is_ident("return")
}

fn bounds_right(t: &Tok) -> bool {
    matches!(
        t.kind,
        Kind::Punct(
            Punct::RightParen
                | Punct::Comma
                | Punct::Semicolon
                | Punct::Question
                | Punct::Colon
                | Punct::LogicalAnd
                | Punct::LogicalOr
                | Punct::LogicalXor
        )
    )
}

/// The index of the bracket that closes (`forward`) or opens the one at `k`.
pub(super) fn matching(toks: &[Tok], k: usize, forward: bool) -> Option<usize> {
    let mut depth = 0i32;
    let mut i = k;
    loop {
        match toks[i].kind {
            Kind::Punct(Punct::LeftParen | Punct::LeftBracket) => depth += 1,
            Kind::Punct(Punct::RightParen | Punct::RightBracket) => depth -= 1,
            _ => {}
        }
        if depth == 0 {
            return Some(i);
        }
        if forward {
            i += 1;
            if i >= toks.len() {
                return None;
            }
        } else {
            i = i.checked_sub(1)?;
        }
    }
}

/// The first token of the postfix expression that ends at `end`.
pub(super) fn operand_start(toks: &[Tok], end: usize) -> Option<usize> {
    let mut k = end;
    loop {
        let t = &toks[k];
        if t.is(Punct::RightBracket) {
            k = matching(toks, k, false)?.checked_sub(1)?;
            continue;
        }
        if t.is(Punct::RightParen) {
            // Only a call or constructor: `f(...)`.
            k = matching(toks, k, false)?.checked_sub(1)?;
            if toks[k].kind != Kind::Ident {
                return None;
            }
            continue;
        }
        if t.kind != Kind::Ident {
            return None;
        }
        match k.checked_sub(1) {
            Some(d) if toks[d].is(Punct::Dot) => k = d.checked_sub(1)?,
            _ => return Some(k),
        }
    }
}

/// The last token of the postfix expression that starts at `start`.
fn operand_end(toks: &[Tok], start: usize) -> Option<usize> {
    if toks.get(start)?.kind != Kind::Ident {
        return None;
    }
    let mut k = start;
    loop {
        match toks.get(k + 1) {
            Some(t) if t.is(Punct::LeftParen) || t.is(Punct::LeftBracket) => {
                k = matching(toks, k + 1, true)?;
            }
            Some(t) if t.is(Punct::Dot) => match toks.get(k + 2) {
                Some(m) if m.kind == Kind::Ident => k += 2,
                _ => return None,
            },
            _ => return Some(k),
        }
    }
}

/// Names declared with a struct type anywhere in the stage (`S a, b;`, `in S s`).
fn struct_variables(toks: &[Tok], structs: &BTreeMap<String, StructDef>) -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    for (k, t) in toks.iter().enumerate() {
        if !t.ident().is_some_and(|w| structs.contains_key(w)) {
            continue;
        }
        // `S a = ..., b[2], c;`: every declarator at this depth until `;` or `)`.
        let mut j = k + 1;
        while let Some(name) = toks.get(j).filter(|t| t.kind == Kind::Ident) {
            names.insert(name.text.clone());
            j += 1;
            let mut depth = 0i32;
            while let Some(t) = toks.get(j) {
                match t.kind {
                    Kind::Punct(Punct::LeftParen | Punct::LeftBracket | Punct::LeftBrace) => {
                        depth += 1
                    }
                    Kind::Punct(Punct::RightParen | Punct::RightBracket | Punct::RightBrace)
                        if depth > 0 =>
                    {
                        depth -= 1
                    }
                    Kind::Punct(Punct::Comma) if depth == 0 => break,
                    Kind::Punct(Punct::Semicolon | Punct::RightParen) if depth == 0 => break,
                    _ => {}
                }
                j += 1;
            }
            if !toks.get(j).is_some_and(|t| t.is(Punct::Comma)) {
                break;
            }
            // A parameter list's `,` starts another parameter, not a declarator.
            if toks.get(j + 1).is_some_and(|t| t.kind == Kind::Ident)
                && toks.get(j + 2).is_some_and(|t| t.kind == Kind::Ident)
            {
                break;
            }
            j += 1;
        }
    }
    names
}

/// The comparisons of structs in `toks` that can be rewritten.
pub fn comparisons(toks: &[Tok], structs: &BTreeMap<String, StructDef>) -> Splices {
    let mut splices = Splices::default();
    if structs.is_empty() {
        return splices;
    }
    let variables = struct_variables(toks, structs);
    let is_struct = |start: usize, end: usize| {
        let t = &toks[start];
        let lone = start == end && variables.contains(&t.text);
        let constructor = structs.contains_key(&t.text)
            && toks.get(start + 1).is_some_and(|n| n.is(Punct::LeftParen))
            && matching(toks, start + 1, true) == Some(end);
        lone || constructor
    };
    for (e, t) in toks.iter().enumerate() {
        let negate = match t.kind {
            Kind::Punct(Punct::EqualEqual) => false,
            Kind::Punct(Punct::NotEqual) => true,
            _ => continue,
        };
        let Some(left_end) = e.checked_sub(1) else {
            continue;
        };
        let (Some(ls), Some(re)) = (operand_start(toks, left_end), operand_end(toks, e + 1)) else {
            continue;
        };
        let bounded = ls.checked_sub(1).is_some_and(|b| bounds_left(&toks[b]))
            && toks.get(re + 1).is_some_and(bounds_right);
        if bounded && (is_struct(ls, left_end) || is_struct(e + 1, re)) {
            splices.before.insert(
                ls,
                if negate {
                    "!halfway_equal("
                } else {
                    "halfway_equal("
                },
            );
            splices.operators.insert(e);
            splices.after.insert(re);
        }
    }
    splices
}

/// `bool halfway_equal(S a, S b)` for struct `def`, or `None` when it has array members
/// (§5.7 leaves them out of `==`).
pub fn declaration(def: &StructDef, namer: &Namer) -> Option<String> {
    if def.members.iter().any(|m| m.array.is_some()) {
        return None;
    }
    let terms: Vec<String> = def
        .members
        .iter()
        .map(|m| {
            let name = namer.get(&m.name);
            if super::layout::builtin(&m.ty).is_some() {
                format!("a.{name} == b.{name}")
            } else {
                format!("halfway_equal(a.{name}, b.{name})")
            }
        })
        .collect();
    let body = if terms.is_empty() {
        "true".to_owned()
    } else {
        terms.join(" && ")
    };
    let ty = namer.get(&def.name);
    Some(format!(
        "\nbool halfway_equal({ty} a, {ty} b) {{ return {body}; }}\n"
    ))
}
