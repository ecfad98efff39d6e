//! The runners' own helper shaders, written as GLSL 450 from an interface map and compiled
//! by halfway's translator (naga's GLSL front end, the same SPIR-V writer as everything
//! else), so that they follow the same conventions as the shaders they stand beside:
//!
//! - the **capture** fragment shader writes the varyings a fragment shader would receive to
//!   RGBA32F targets, plus `gl_PrimitiveID`: the reference then shades exactly the values the
//!   GPU's fragment shader got, and the comparison measures shading arithmetic only;
//! - the **probe** vertex shader places record i on pixel i as a point and passes the record's
//!   values at the fragment shader's varying locations, so that the unmodified fragment
//!   shader runs on chosen inputs.

use halfway::interface::Varying;
use halfway::FrontOptions;
use halfway::{Source, Stage};

use super::program::CompiledStage;
use super::uniforms::{stream_of, Stream};
use super::Error;

/// Components of a float varying type the helpers can carry.
fn components(v: &Varying) -> Result<u32, Error> {
    match v.ty.as_str() {
        "float" => Ok(1),
        "vec2" => Ok(2),
        "vec3" => Ok(3),
        "vec4" => Ok(4),
        other => Err(Error::Interface(format!(
            "varying `{}` has type {other}; the capture reads float vectors only",
            v.name
        ))),
    }
}

/// `vec4(x, 0, 0, 0)`-style padding of a varying named `name` with `n` components.
fn padded(name: &str, n: u32) -> String {
    match n {
        1 => format!("vec4({name}, 0.0, 0.0, 0.0)"),
        2 => format!("vec4({name}, 0.0, 0.0)"),
        3 => format!("vec4({name}, 0.0)"),
        _ => name.to_owned(),
    }
}

/// The capture fragment shader's source: output i holds varying i (zero-padded to vec4);
/// output `varyings.len()` holds `gl_PrimitiveID` in x and 1 in w. Smooth interpolation, as
/// the canonical shaders' varyings have.
pub fn capture_fragment_source(varyings: &[Varying]) -> Result<String, Error> {
    let mut s = String::from(
        "#version 450\n// halfway: captures the varyings a fragment shader receives.\n",
    );
    for (i, v) in varyings.iter().enumerate() {
        s += &format!("layout(location = {}) in {} v{i};\n", v.location, v.ty);
        s += &format!("layout(location = {i}) out vec4 o{i};\n");
    }
    let prim = varyings.len();
    s += &format!("layout(location = {prim}) out vec4 o{prim};\nvoid main() {{\n");
    for (i, v) in varyings.iter().enumerate() {
        s += &format!("    o{i} = {};\n", padded(&format!("v{i}"), components(v)?));
    }
    s += &format!("    o{prim} = vec4(float(gl_PrimitiveID), 0.0, 0.0, 1.0);\n}}\n");
    Ok(s)
}

/// The probe vertex shader's source: record i (attributes at locations 0, 1, ... in the
/// order of `varyings`) becomes a one-pixel point at pixel (i mod width, i div width), row 0
/// at the top in naga's y-up clip space, carrying the record to the fragment shader's
/// varying locations.
pub fn probe_vertex_source(varyings: &[Varying], width: u32, height: u32) -> Result<String, Error> {
    let mut s = String::from("#version 450\n// halfway: one point per probe record.\n");
    for (i, v) in varyings.iter().enumerate() {
        components(v)?;
        s += &format!("layout(location = {i}) in {} r{i};\n", v.ty);
        s += &format!("layout(location = {}) out {} v{i};\n", v.location, v.ty);
    }
    s += "void main() {\n";
    s += &format!(
        "    int i = int(gl_VertexIndex);\n    int x = i % {width};\n    int y = i / {width};\n"
    );
    s += &format!(
        "    gl_Position = vec4((2.0 * float(x) + 1.0) / {width}.0 - 1.0, 1.0 - (2.0 * float(y) + 1.0) / {height}.0, 0.5, 1.0);\n"
    );
    s += "    gl_PointSize = 1.0;\n";
    for i in 0..varyings.len() {
        s += &format!("    v{i} = r{i};\n");
    }
    s += "}\n";
    Ok(s)
}

/// Compiles a helper through the translator.
pub fn compile(name: &str, text: &str, stage: Stage) -> Result<CompiledStage, Error> {
    let source = Source::new(name, text);
    let parsed = halfway::parse(&source, &FrontOptions::new().stage(stage))?;
    CompiledStage::new(parsed, stage)
}

/// What a probe record gives each varying: the stream its name means (`normalInterp`,
/// HLSL's `normal` → the normal; `vertPos`, `viewPos` → the position).
pub fn varying_streams(varyings: &[Varying]) -> Result<Vec<Stream>, Error> {
    varyings
        .iter()
        .map(|v| {
            stream_of(&v.name).ok_or_else(|| {
                Error::Interface(format!(
                    "varying `{}` is neither a normal nor a position",
                    v.name
                ))
            })
        })
        .collect()
}
