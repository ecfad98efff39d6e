//! Stage and type rules of `attribute`, `varying` and `uniform` declarations (ESSL 1.00 §4.3).

use crate::diagnostic::Diagnostic;
use crate::source::Stage;

use super::analysis::{stage_err, Analysis};
use super::decl::{InterfaceDecl, Storage};
use super::layout;

/// Stage and type rules of one interface declaration.
pub(super) fn check_decl(a: &Analysis<'_>, d: &InterfaceDecl) -> Result<(), Diagnostic> {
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

pub(super) const SAMPLER_LIKE: &[&str] = &[
    "sampler1DShadow",
    "sampler2DShadow",
    "sampler2DRect",
    "sampler2DRectShadow",
    "samplerExternalOES",
];
