//! Texture lookups on the sampler uniforms the lowering splits: `texture2D(s, ..)` and the
//! other legacy lookup functions become GLSL 450's `texture(sampler2D(s_texture, s_sampler),
//! ..)`, with the sampler's dimension checked against the function's.

use pp_rs::token::Punct;

use super::Rewriter;
use crate::diagnostic::Diagnostic;
use crate::front::legacy::text_out::Out;
use crate::front::legacy::tokens::Tok;

/// Legacy lookup → (GLSL 450 function, sampler dimension it takes).
pub(super) fn lookup(name: &str) -> Option<(&'static str, &'static str)> {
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

pub(super) const SAMPLER_TYPES: &[&str] = &[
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

impl Rewriter<'_> {
    /// `texture2D(s, ...)` → `texture(sampler2D(s_texture, s_sampler), ...)`.
    pub(super) fn texture_call(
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
}
