//! Function prototypes and definitions, and the order naga needs them in.
//!
//! ESSL 1.00 §6.1 lets a shader declare a function with a prototype, call it, and define it
//! later (the conformance shaders do this constantly). naga's GLSL front end creates the
//! function at its prototype and fills in the body at the definition, so a caller defined
//! in between refers to a function that comes later in the module, which its validator
//! refuses ("depends on ... which has not been processed yet", or an internal index error).
//! So when a stage has prototypes, the lowering drops them and writes every function
//! definition after the functions it calls, and all of them after the other globals (a
//! function sees only the globals declared before it, so moving it later changes no name it
//! uses). Recursion is not allowed (§6.1), so the calls form a DAG; a cycle through
//! overloads of one name falls back to source order.

use std::collections::BTreeSet;
use std::ops::Range;

use pp_rs::token::Punct;

use super::decl::{Item, ItemKind};
use super::tokens::{Kind, Tok};

/// What a global construct is, as far as function order goes.
#[derive(Debug, PartialEq, Eq)]
enum Role {
    /// `float f(in float x);`
    Prototype,
    /// `float f(float x) { ... }`: its name and the names it calls.
    Definition {
        name: String,
        calls: BTreeSet<String>,
    },
    Other,
}

fn role(toks: &[Tok], range: Range<usize>) -> Role {
    let t = &toks[range];
    if t.first().is_none_or(|t| t.is_ident("struct")) {
        return Role::Other;
    }
    // The header: `[qualifiers] type name (`, with no `=` or `{` before the parenthesis.
    let Some(open) = t
        .iter()
        .position(|t| t.is(Punct::LeftParen) || t.is(Punct::Equal) || t.is(Punct::LeftBrace))
    else {
        return Role::Other;
    };
    if !t[open].is(Punct::LeftParen)
        || open < 2
        || t[open - 1].kind != Kind::Ident
        || t[open - 2].kind != Kind::Ident
    {
        return Role::Other;
    }
    let mut depth = 0usize;
    let Some(close) = (open..t.len()).find(|&k| {
        if t[k].is(Punct::LeftParen) {
            depth += 1;
        } else if t[k].is(Punct::RightParen) {
            depth -= 1;
            return depth == 0;
        }
        false
    }) else {
        return Role::Other;
    };
    match t.get(close + 1) {
        Some(next) if next.is(Punct::Semicolon) && close + 2 == t.len() => Role::Prototype,
        Some(next) if next.is(Punct::LeftBrace) => Role::Definition {
            name: t[open - 1].text.clone(),
            calls: (close + 2..t.len())
                .filter(|&k| {
                    t[k].kind == Kind::Ident
                        && t.get(k + 1).is_some_and(|n| n.is(Punct::LeftParen))
                        && !t[k - 1].is(Punct::Dot)
                })
                .map(|k| t[k].text.clone())
                .collect(),
        },
        _ => Role::Other,
    }
}

/// The items to write, in order: all of them as they stand when the stage has no prototype;
/// else the prototypes left out and the definitions after the other items, callees first.
pub(super) fn order(toks: &[Tok], items: &[Item]) -> Vec<usize> {
    let roles: Vec<Role> = items
        .iter()
        .map(|it| match it.kind {
            ItemKind::Other { .. } => role(toks, it.tokens.clone()),
            _ => Role::Other,
        })
        .collect();
    if !roles.contains(&Role::Prototype) {
        return (0..items.len()).collect();
    }
    let mut order: Vec<usize> = (0..items.len())
        .filter(|&i| roles[i] == Role::Other)
        .collect();
    // 0: not visited, 1: in progress, 2: written.
    let mut state = vec![0u8; items.len()];
    for i in 0..items.len() {
        visit(i, &roles, &mut state, &mut order);
    }
    order
}

/// Writes definition `i` after the definitions it calls (depth first).
fn visit(i: usize, roles: &[Role], state: &mut [u8], order: &mut Vec<usize>) {
    let Role::Definition { calls, .. } = &roles[i] else {
        return;
    };
    if state[i] != 0 {
        return;
    }
    state[i] = 1;
    for (k, callee) in roles.iter().enumerate() {
        if let Role::Definition { name, .. } = callee {
            if k != i && calls.contains(name) {
                visit(k, roles, state, order);
            }
        }
    }
    state[i] = 2;
    order.push(i);
}
