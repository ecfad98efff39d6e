//! Reads of uniforms stored under another type than the one declared (the [`Wrap`] rules):
//! each read is wrapped so that the expression has the declared type again.

use pp_rs::token::Punct;

use super::{Rewriter, Wrap};
use crate::diagnostic::Diagnostic;
use crate::front::legacy::text_out::Out;

impl Rewriter<'_> {
    /// Uniform stored under another type: wrap the read (with its index, if any).
    pub(super) fn wrapped(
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
}
