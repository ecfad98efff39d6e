//! Two-row matrix members of structs (`mat2`; GLSL 1.20's `mat3x2`, `mat4x2`). naga's GLSL
//! reader lays out every struct, local ones too, by std140, and refuses two-row matrices
//! there (gfx-rs/wgpu#4375), so such a member is stored as `matCx4`: a column keeps its index,
//! its first two rows hold the value, and in a uniform struct each column keeps its std140
//! offset (std140 gives a `matCx2` column 16 bytes, as it gives a `vec4`), so the interface map
//! lists the declared type at the same offsets.
//!
//! The lowering has no expression tree; the uses it rewrites are those the tokens settle: a
//! component `s.m[i][j]` (unchanged), a column read `s.m[i]` (`.xy` appended), a whole read
//! `s.m` (`matCx2(s.m)`, GLSL's upper-left submatrix), a whole store `s.m = e` and a struct
//! constructor's argument (`matCx4(e)`, the rest zero). A column store, a compound assignment,
//! `++`/`--`, an array of such members and a member name that is a two-row matrix in one struct
//! but not in another are located errors.

use std::collections::BTreeMap;

use pp_rs::token::Punct;

use crate::diagnostic::Diagnostic;

use super::equality::{matching, operand_start};
use super::tokens::{Kind, Tok};

/// The stored type of a struct member declared as `ty`.
pub(super) fn stored_type(ty: &str) -> &str {
    stored_matrix(ty).unwrap_or(ty)
}

/// The stored type of a two-row matrix type.
fn stored_matrix(ty: &str) -> Option<&'static str> {
    Some(match ty {
        "mat2" | "mat2x2" => "mat2x4",
        "mat3x2" => "mat3x4",
        "mat4x2" => "mat4x4",
        _ => return None,
    })
}

/// The number of columns of a two-row matrix type.
fn columns(ty: &str) -> Option<u32> {
    match ty {
        "mat2" | "mat2x2" => Some(2),
        "mat3x2" => Some(3),
        "mat4x2" => Some(4),
        _ => None,
    }
}

/// Text the rewriter writes instead of, before and after tokens, by token index.
#[derive(Debug, Default)]
pub struct Edits {
    pub replace: BTreeMap<usize, &'static str>,
    pub before: BTreeMap<usize, String>,
    pub after: BTreeMap<usize, String>,
}

impl Edits {
    fn wrap(&mut self, first: usize, last: usize, open: &str) {
        self.before.entry(first).or_default().push_str(open);
        self.after.entry(last).or_default().push(')');
    }
}

/// A struct member, one per declarator: its two-row column count, if any.
struct Member {
    name: String,
    two_row: Option<u32>,
}

fn err(file: &str, tok: &Tok, message: String, label: &str) -> Diagnostic {
    Diagnostic::error(file, message)
        .with_span(tok.span.clone())
        .with_label(label)
}

fn is_assign(t: &Tok) -> bool {
    matches!(
        t.kind,
        Kind::Punct(
            Punct::AddAssign
                | Punct::SubAssign
                | Punct::MulAssign
                | Punct::DivAssign
                | Punct::ModAssign
                | Punct::LeftShiftAssign
                | Punct::RightShiftAssign
                | Punct::AndAssign
                | Punct::XorAssign
                | Punct::OrAssign
                | Punct::Increment
                | Punct::Decrement
        )
    )
}

/// The struct definitions anywhere in the stage (local ones included): name → members in
/// order. Two-row member types are marked for replacement.
fn structs(
    file: &str,
    toks: &[Tok],
    edits: &mut Edits,
) -> Result<BTreeMap<String, Vec<Member>>, Diagnostic> {
    let mut out = BTreeMap::new();
    for k in 0..toks.len() {
        if !toks[k].is_ident("struct") {
            continue;
        }
        let (Some(name), Some(open)) = (toks.get(k + 1), toks.get(k + 2)) else {
            continue;
        };
        if name.kind != Kind::Ident || !open.is(Punct::LeftBrace) {
            continue;
        }
        let mut members = Vec::new();
        let mut j = k + 3;
        // One member declaration per `;`: qualifiers, the type, declarators.
        while j < toks.len() && !toks[j].is(Punct::RightBrace) {
            let end = (j..toks.len())
                .find(|&e| toks[e].is(Punct::Semicolon) || toks[e].is(Punct::RightBrace))
                .unwrap_or(toks.len());
            let decl = &toks[j..end];
            let Some(ty_at) = decl
                .iter()
                .position(|t| !matches!(t.text.as_str(), "lowp" | "mediump" | "highp"))
            else {
                j = end + 1;
                continue;
            };
            let ty = &decl[ty_at];
            let two_row = columns(&ty.text);
            if let Some(stored) = stored_matrix(&ty.text) {
                edits.replace.insert(j + ty_at, stored);
            }
            let mut d = ty_at + 1;
            while d < decl.len() {
                let t = &decl[d];
                if t.kind == Kind::Ident {
                    if two_row.is_some()
                        && decl.get(d + 1).is_some_and(|n| n.is(Punct::LeftBracket))
                    {
                        return Err(err(
                            file,
                            t,
                            format!("an array of `{}` members (`{}.{}`) is not supported by halfway's lowering", ty.text, name.text, t.text),
                            "naga lays out no two-row matrix in a struct",
                        ));
                    }
                    members.push(Member {
                        name: t.text.clone(),
                        two_row,
                    });
                    d += 1;
                } else if t.is(Punct::LeftBracket) {
                    d = matching(decl, d, true).map_or(decl.len(), |c| c + 1);
                } else {
                    d += 1;
                }
            }
            j = if end < toks.len() && toks[end].is(Punct::Semicolon) {
                end + 1
            } else {
                end
            };
        }
        out.insert(name.text.clone(), members);
    }
    Ok(out)
}

/// The last token of the expression that starts at `start`: before the first `;`, `,` or
/// closing bracket at its own depth.
fn expression_end(toks: &[Tok], start: usize) -> Option<usize> {
    let mut depth = 0i32;
    for (k, t) in toks.iter().enumerate().skip(start) {
        match t.kind {
            Kind::Punct(Punct::LeftParen | Punct::LeftBracket | Punct::LeftBrace) => depth += 1,
            Kind::Punct(Punct::RightParen | Punct::RightBracket | Punct::RightBrace) => {
                if depth == 0 {
                    return k.checked_sub(1).filter(|&e| e >= start);
                }
                depth -= 1;
            }
            Kind::Punct(Punct::Semicolon | Punct::Comma) if depth == 0 => {
                return k.checked_sub(1).filter(|&e| e >= start);
            }
            _ => {}
        }
    }
    None
}

/// The edits that store the stage's two-row struct members as `matCx4`.
pub fn edits(file: &str, toks: &[Tok]) -> Result<Edits, Diagnostic> {
    let mut edits = Edits::default();
    let structs = structs(file, toks, &mut edits)?;
    if edits.replace.is_empty() {
        return Ok(edits);
    }
    // Member name → its column count, or `None` where another struct's member of that name
    // is no two-row matrix.
    let mut names: BTreeMap<&str, Option<u32>> = BTreeMap::new();
    for m in structs.values().flatten() {
        let entry = names.entry(m.name.as_str()).or_insert(m.two_row);
        if *entry != m.two_row {
            *entry = None;
        }
    }
    let ambiguous = |name: &str| {
        structs
            .values()
            .flatten()
            .any(|m| m.name == name && m.two_row.is_some())
    };

    // Constructor arguments: `S(a, m, ...)` → `S(a, matCx4(m), ...)`.
    for (k, t) in toks.iter().enumerate() {
        let Some(members) = t.ident().and_then(|w| structs.get(w)) else {
            continue;
        };
        if !toks.get(k + 1).is_some_and(|n| n.is(Punct::LeftParen)) {
            continue;
        }
        let mut start = k + 2;
        for m in members {
            let Some(end) = expression_end(toks, start) else {
                break;
            };
            if let Some(c) = m.two_row {
                edits.wrap(start, end, &format!("mat{c}x4("));
            }
            if !toks.get(end + 1).is_some_and(|n| n.is(Punct::Comma)) {
                break;
            }
            start = end + 2;
        }
    }

    // Member accesses.
    for (d, dot) in toks.iter().enumerate() {
        if !dot.is(Punct::Dot) {
            continue;
        }
        let Some(n) = toks.get(d + 1).filter(|n| n.kind == Kind::Ident) else {
            continue;
        };
        let Some(&found) = names.get(n.text.as_str()) else {
            continue;
        };
        let Some(c) = found else {
            if ambiguous(&n.text) {
                return Err(err(
                    file,
                    n,
                    format!("member `{}` is a two-row matrix in one struct and not in another; halfway's lowering cannot tell which this is", n.text),
                    "rename one of the members",
                ));
            }
            continue;
        };
        let declared = if c == 2 {
            "mat2".to_owned()
        } else {
            format!("mat{c}x2")
        };
        let unsupported = |what: &str, at: &Tok| {
            err(
                file,
                at,
                format!(
                    "{what} of a `{declared}` struct member (`.{}`) is not supported by halfway's lowering",
                    n.text
                ),
                "naga lays out no two-row matrix in a struct",
            )
        };
        let next = toks.get(d + 2);
        if next.is_some_and(|t| t.is(Punct::LeftBracket)) {
            let close = matching(toks, d + 2, true).ok_or_else(|| unsupported("this use", n))?;
            match toks.get(close + 1) {
                Some(t) if t.is(Punct::LeftBracket) || t.is(Punct::Dot) => {
                    // A component or a swizzle of a column: the first two rows, as written.
                    // A swizzle store stays naga's (located) refusal, as on any matrix.
                }
                Some(t) if t.is(Punct::Equal) || is_assign(t) => {
                    return Err(unsupported("a column store", t));
                }
                _ => {
                    edits.after.entry(close).or_default().push_str(".xy");
                }
            }
        } else if next.is_some_and(|t| t.is(Punct::Equal)) {
            let rhs = d + 3;
            let end = expression_end(toks, rhs).ok_or_else(|| unsupported("this store", n))?;
            edits.wrap(rhs, end, &format!("mat{c}x4("));
        } else if let Some(t) = next.filter(|t| is_assign(t)) {
            return Err(unsupported("a compound assignment", t));
        } else {
            let start = d
                .checked_sub(1)
                .and_then(|e| operand_start(toks, e))
                .ok_or_else(|| unsupported("this read", n))?;
            edits.wrap(start, d + 1, &format!("{declared}("));
        }
    }
    Ok(edits)
}
