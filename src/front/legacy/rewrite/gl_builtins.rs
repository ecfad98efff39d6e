//! The `gl_` names: the built-in variables of the legacy dialects as GLSL 450 has them (or as
//! the lowering declares them: `gl_FragColor`, `gl_FragData`, `gl_DepthRange`, a flipped
//! `gl_FragCoord`), the built-in constants as their values, and located refusals for what a
//! stage lacks or the compatibility profile alone has.

use pp_rs::token::Punct;

use super::Rewriter;
use crate::diagnostic::Diagnostic;
use crate::front::legacy::limits::builtin_constant;
use crate::front::legacy::lowered::DEPTH_RANGE;
use crate::front::legacy::text_out::Out;
use crate::front::legacy::tokens::Dialect;
use crate::source::Stage;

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

impl Rewriter<'_> {
    /// Rewrites the `gl_` name at `i`; returns the index after what it consumed.
    pub(super) fn builtin(
        &mut self,
        i: usize,
        end: usize,
        out: &mut Out<'_>,
    ) -> Result<usize, Diagnostic> {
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
                        out.token(tok, &format!("{DEPTH_RANGE}_{m}"));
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
