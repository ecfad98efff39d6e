//! What GL reports of an active attribute or uniform, made usable: the shape of its type,
//! and an error about it located where the source declares it.

use super::GlDraw;
use crate::Error;
use halfway::{Diagnostic, Diagnostics};

/// A GL type as `glGetActive*` reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Kind {
    Float,
    Int,
    Uint,
    Bool,
    Sampler,
}

/// (kind, components per column, columns) of a GL type enum.
pub(super) fn shape(ty: u32) -> Option<(Kind, u32, u32)> {
    Some(match ty {
        glow::FLOAT => (Kind::Float, 1, 1),
        glow::FLOAT_VEC2 => (Kind::Float, 2, 1),
        glow::FLOAT_VEC3 => (Kind::Float, 3, 1),
        glow::FLOAT_VEC4 => (Kind::Float, 4, 1),
        glow::INT => (Kind::Int, 1, 1),
        glow::INT_VEC2 => (Kind::Int, 2, 1),
        glow::INT_VEC3 => (Kind::Int, 3, 1),
        glow::INT_VEC4 => (Kind::Int, 4, 1),
        glow::UNSIGNED_INT => (Kind::Uint, 1, 1),
        glow::UNSIGNED_INT_VEC2 => (Kind::Uint, 2, 1),
        glow::UNSIGNED_INT_VEC3 => (Kind::Uint, 3, 1),
        glow::UNSIGNED_INT_VEC4 => (Kind::Uint, 4, 1),
        glow::BOOL => (Kind::Bool, 1, 1),
        glow::BOOL_VEC2 => (Kind::Bool, 2, 1),
        glow::BOOL_VEC3 => (Kind::Bool, 3, 1),
        glow::BOOL_VEC4 => (Kind::Bool, 4, 1),
        glow::FLOAT_MAT2 => (Kind::Float, 2, 2),
        glow::FLOAT_MAT3 => (Kind::Float, 3, 3),
        glow::FLOAT_MAT4 => (Kind::Float, 4, 4),
        glow::SAMPLER_2D | glow::SAMPLER_CUBE => (Kind::Sampler, 1, 1),
        _ => return None,
    })
}

/// The GLSL name of a shape ([`shape`]), as the feed and the interface map spell types
/// (`vec3`, `mat4`, `ivec2`, `bool`); a sampler has none the feed asks about.
pub(super) fn glsl_type(kind: Kind, components: u32, columns: u32) -> String {
    let prefix = match kind {
        Kind::Float => "",
        Kind::Int => "i",
        Kind::Uint => "u",
        Kind::Bool => "b",
        Kind::Sampler => return "sampler".into(),
    };
    match (components, columns) {
        (1, _) => match kind {
            Kind::Int => "int".into(),
            Kind::Uint => "uint".into(),
            Kind::Bool => "bool".into(),
            _ => "float".into(),
        },
        (n, 1) => format!("{prefix}vec{n}"),
        (n, c) if n == c => format!("mat{n}"),
        (n, c) => format!("mat{c}x{n}"),
    }
}

/// A located error about `name`, pointing at it in whichever shader declares it.
pub(super) fn located(d: &GlDraw<'_>, name: &str, message: String) -> Error {
    let base = name.split(['[', '.']).next().unwrap_or(name);
    let found = [d.vertex, d.fragment]
        .into_iter()
        .find_map(|s| crate::locate::first_word(s.text, base).map(|span| (s, span)));
    let diag = match found {
        Some((s, span)) => Diagnostic::error(s.file, message).with_span(span),
        None => Diagnostic::error(d.fragment.file, message),
    };
    Error::Shader(Diagnostics(vec![diag]))
}
