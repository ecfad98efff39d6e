//! The vertex shader for `halfway crosscheck FRAG`: a full-screen quad whose varyings are the
//! fragment shader's own, each fed the quad's texture coordinate (0..1 across the image,
//! y up as in GL): `vec2` gets it whole, `float` its x, `vec3`/`vec4` it padded with 0 (and
//! w = 1). For points it also writes `gl_PointSize` = 16. It is ESSL 1.00 source, so GL compiles it as written and halfway lowers it like
//! any other legacy vertex shader.

use halfway::interface::Varying;
use halfway::Diagnostic;

/// The file name diagnostics give the generated shader.
pub const NAME: &str = "<full-screen quad>.vert";

/// The quad vertex shader for a fragment shader reading `varyings`, in the fragment shader's
/// dialect (its `#version`, if any; desktop GLSL 1.10/1.20 takes no precision qualifiers).
pub fn vertex_source(
    fragment_file: &str,
    fragment_text: &str,
    varyings: &[Varying],
    points: bool,
) -> Result<String, Diagnostic> {
    let version = halfway::VersionDirective::find(fragment_text);
    let (header, precision) = match version {
        None => (String::new(), "highp "),
        Some(v) if v.es => (format!("#version {}\n", v.number), "highp "),
        Some(v) => (format!("#version {}\n", v.number), ""),
    };
    let mut decls = String::new();
    let mut body = String::new();
    for v in varyings {
        let value = match v.ty.as_str() {
            "float" => "quad_uv.x",
            "vec2" => "quad_uv",
            "vec3" => "vec3(quad_uv, 0.0)",
            "vec4" => "vec4(quad_uv, 0.0, 1.0)",
            other => {
                return Err(Diagnostic::error(
                    fragment_file,
                    format!(
                        "varying `{}` has type {other}: the full-screen quad feeds float and vecN varyings only; give a vertex shader too",
                        v.name
                    ),
                ))
            }
        };
        decls += &format!("varying {precision}{} {};\n", v.ty, v.name);
        body += &format!("    {} = {value};\n", v.name);
    }
    let size = if points {
        "    gl_PointSize = 16.0;\n"
    } else {
        ""
    };
    Ok(format!(
        "{header}// halfway crosscheck: full-screen quad\nattribute vec2 quad_position;\n{decls}\
         void main() {{\n    vec2 quad_uv = quad_position * 0.5 + 0.5;\n{body}    gl_Position = vec4(quad_position, 0.0, 1.0);\n{size}}}\n"
    ))
}
