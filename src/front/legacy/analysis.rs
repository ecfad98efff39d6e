//! One stage read and recognised: preprocessed, its globals found, the built-in outputs it
//! writes (`gl_FragColor`, `gl_FragData[n]`) and the built-in inputs that need host values
//! (`gl_FragCoord`, `gl_DepthRange`) noted before anything is written.

use std::collections::BTreeSet;

use pp_rs::token::Punct;

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::guard;
use crate::source::Stage;

use super::decl::{self, Globals};
use super::tokens::{self, Kind, Preprocessed};

/// One preprocessed, recognized stage.
pub(super) struct Analysis<'t> {
    pub(super) file: &'t str,
    pub(super) text: &'t str,
    pub(super) stage: Stage,
    pub(super) pre: Preprocessed,
    pub(super) globals: Globals,
    /// Indices of `gl_FragData[n]` used; `Some(empty)` never happens.
    pub(super) frag_data: BTreeSet<u32>,
    pub(super) frag_color: bool,
    pub(super) frag_coord: bool,
    /// `gl_DepthRange` is read (its members become uniforms the host sets).
    pub(super) depth_range: bool,
}

pub(super) fn analyze<'t>(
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
pub(super) fn scan_outputs(a: &mut Analysis<'_>) -> Result<(), Diagnostic> {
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

pub(super) fn stage_err(
    a: &Analysis<'_>,
    tok: usize,
    message: impl Into<String>,
    label: &str,
) -> Diagnostic {
    let span = a.pre.tokens.get(tok).map_or(0..0, |t| t.span.clone());
    Diagnostic::error(a.file, message)
        .with_span(span)
        .with_label(label)
}
