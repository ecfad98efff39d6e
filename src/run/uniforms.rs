//! Scene + [`InterfaceMap`] → the bytes a runner uploads: uniform buffers and vertex streams.
//!
//! The interface map is the only source of layout: offsets, sizes, types, sets, bindings and
//! attribute locations all come from it, so that a change in the lowering (or a shader with
//! another layout, like the HLSL cbuffers) needs no change here. What this module knows is
//! the *meaning* of a name: which scene value `lightPos` or `light.diffusePower` stands for.
//! A member with no meaning is an error, never a silent zero.

use crate::interface::{Attribute, InterfaceMap, UniformBlock, UniformMember};
use crate::scene::math::{self, Mat4};
use crate::scene::mesh::Mesh;
use crate::scene::Scene;

use super::Error;

/// The clip-space depth range the program's vertex shader expects in its `projection`
/// uniform. The scene's projection is GL's; a D3D-style shader needs z in [0, w].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClipDepth {
    /// GL: z in [−w, w]. The legacy lowering remaps it to [0, w] inside the shader.
    MinusOneToOne,
    /// D3D, WebGPU, Vulkan: z in [0, w]. The host remaps the projection.
    ZeroToOne,
}

/// A uniform value, before it is laid out.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// Float scalar or vector components.
    Floats(Vec<f64>),
    Int(i32),
    /// A matrix, column-major; the member's type says how much of it the shader holds.
    Matrix(Mat4),
}

/// One uniform buffer, ready to upload.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UniformBuffer {
    pub name: String,
    pub set: u32,
    pub binding: u32,
    pub bytes: Vec<u8>,
}

/// Which mesh stream feeds a vertex attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stream {
    Position,
    Normal,
}

/// One vertex attribute's data: `components` f32 per vertex, tightly packed.
#[derive(Clone, Debug, PartialEq)]
pub struct VertexStream {
    pub location: u32,
    pub components: u32,
    pub data: Vec<f32>,
}

/// The projection `clip` asks for: GL's, or GL's with z remapped to [0, w]
/// (z' = (z + w) / 2).
pub fn projection(scene: &Scene, clip: ClipDepth) -> Mat4 {
    let gl = scene.projection();
    match clip {
        ClipDepth::MinusOneToOne => gl,
        ClipDepth::ZeroToOne => {
            let remap = [
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 1.0, 0.0, 0.0],
                [0.0, 0.0, 0.5, 0.0],
                [0.0, 0.0, 0.5, 1.0],
            ];
            math::mul(&remap, &gl)
        }
    }
}

/// The scene value a uniform member named `name` stands for (the canonical GLSL names, the
/// HLSL cbuffer names, and the members the legacy lowering adds). The scene's model matrix is
/// the identity, so `modelview` is the view matrix.
pub fn value(scene: &Scene, name: &str, clip: ClipDepth) -> Option<Value> {
    let floats = |v: &[f64]| Some(Value::Floats(v.to_vec()));
    let (light, material) = (&scene.light, &scene.material);
    match name {
        "projection" => Some(Value::Matrix(projection(scene, clip))),
        "modelview" => Some(Value::Matrix(scene.view())),
        "normalMat" => Some(Value::Matrix(math::normal_matrix(&scene.view()))),
        "lightPos" | "light.position" => floats(&light.position),
        "lightColor" | "light.diffuseColor" | "light.specularColor" => floats(&light.color),
        "lightPower" | "light.diffusePower" => floats(&[light.power]),
        "light.specularPower" => floats(&[light.specular_power]),
        "ambientColor" => floats(&material.ambient),
        "diffuseColor" | "diffuseMaterial" => floats(&material.diffuse),
        "specColor" | "specularMaterial" => floats(&material.specular),
        "shininess" | "specularHardness" => floats(&[material.shininess]),
        "screenGamma" => floats(&[material.screen_gamma]),
        "mode" => Some(Value::Int(material.specular_model.mode())),
        "halfway_viewportHeight" => floats(&[scene.height as f64]),
        _ => None,
    }
}

/// The uniform blocks of a program: each block once, keyed by (set, binding). Both stages of
/// a legacy pair share one block; the two stages must agree on its layout.
pub fn program_blocks(stages: &[&InterfaceMap]) -> Result<Vec<UniformBlock>, Error> {
    let mut blocks: Vec<UniformBlock> = Vec::new();
    for map in stages {
        for block in &map.uniform_blocks {
            match blocks
                .iter_mut()
                .find(|b| (b.set, b.binding) == (block.set, block.binding))
            {
                None => blocks.push(block.clone()),
                Some(known) => {
                    for member in &block.members {
                        match known.members.iter().find(|m| m.name == member.name) {
                            Some(m) if m.offset == member.offset && m.ty == member.ty => {}
                            Some(m) => {
                                return Err(Error::Interface(format!(
                                    "the stages disagree on uniform `{}` in set {} binding {}: offset {} ({}) vs {} ({})",
                                    member.name, block.set, block.binding, m.offset, m.ty, member.offset, member.ty
                                )))
                            }
                            None => known.members.push(member.clone()),
                        }
                    }
                    known.size = known.size.max(block.size);
                }
            }
        }
    }
    blocks.sort_by_key(|b| (b.set, b.binding));
    Ok(blocks)
}

/// Lays out every block's members from the scene.
pub fn uniform_buffers(
    scene: &Scene,
    blocks: &[UniformBlock],
    clip: ClipDepth,
) -> Result<Vec<UniformBuffer>, Error> {
    blocks
        .iter()
        .map(|block| {
            let mut bytes = vec![0u8; block.size as usize];
            for member in &block.members {
                let value = match (value(scene, &member.name, clip), initializer(member)) {
                    (Some(v), _) => v,
                    (None, Some(default)) => Value::Floats(default),
                    (None, None) => {
                        let note = member.note.as_deref().map(|n| format!(" ({n})")).unwrap_or_default();
                        return Err(Error::Interface(format!(
                            "uniform `{}` of block `{}`{note} has no value in the scene: the runner knows the canonical shaders' uniforms only",
                            member.name, block.name
                        )));
                    }
                };
                write_member(&mut bytes, member, &value)?;
            }
            Ok(UniformBuffer { name: block.name.clone(), set: block.set, binding: block.binding, bytes })
        })
        .collect()
}

/// A GLSL 1.20 initializer's components, flattened (matrices column by column), read through
/// JSON so that any numeric form the interface map stores it in works.
fn initializer(member: &UniformMember) -> Option<Vec<f64>> {
    fn numbers(v: &serde_json::Value, out: &mut Vec<f64>) -> Option<()> {
        match v {
            serde_json::Value::Number(n) => out.push(n.as_f64()?),
            serde_json::Value::Bool(b) => out.push(*b as u8 as f64),
            serde_json::Value::Array(items) => items.iter().try_for_each(|i| numbers(i, out))?,
            _ => return None,
        }
        Some(())
    }
    let json = serde_json::to_value(member.default.as_ref()?).ok()?;
    let mut out = Vec::new();
    numbers(&json, &mut out)?;
    Some(out)
}

/// Writes one member at its offset, in the form its type names.
fn write_member(bytes: &mut [u8], member: &UniformMember, value: &Value) -> Result<(), Error> {
    let bad =
        |why: &str| Error::Interface(format!("uniform `{}` ({}): {why}", member.name, member.ty));
    if member.array_len.is_some() {
        return Err(bad("arrays have no scene value"));
    }
    let base = member.offset as usize;
    if base + member.size as usize > bytes.len() {
        return Err(bad("the member lies outside its block"));
    }
    let mut put = |at: usize, word: [u8; 4]| bytes[base + at..base + at + 4].copy_from_slice(&word);
    let ty = member.ty.as_str();
    match (ty, value) {
        ("int" | "uint" | "bool", Value::Int(i)) => put(0, i.to_le_bytes()),
        ("int" | "bool", Value::Floats(f)) if f.len() == 1 => put(0, (f[0] as i32).to_le_bytes()),
        ("uint", Value::Floats(f)) if f.len() == 1 => put(0, (f[0] as u32).to_le_bytes()),
        ("float" | "vec2" | "vec3" | "vec4", Value::Floats(f)) => {
            let n = if ty == "float" {
                1
            } else {
                ty[3..].parse::<usize>().unwrap_or(0)
            };
            if f.len() != n {
                return Err(bad(&format!("the scene gives {} components", f.len())));
            }
            for (i, x) in f.iter().enumerate() {
                put(4 * i, (*x as f32).to_le_bytes());
            }
        }
        (_, Value::Matrix(m)) if ty.starts_with("mat") => {
            let (cols, rows) = matrix_shape(ty).ok_or_else(|| bad("unknown matrix type"))?;
            // Column stride from the map itself: std140 pads every column to 16 bytes, WGSL
            // packs mat2x2 columns at 8; size / columns is right for both.
            let stride = (member.size / cols) as usize;
            if cols > 4 || rows > 4 {
                return Err(bad("matrices have at most 4 columns and rows"));
            }
            for (c, column) in m.iter().take(cols as usize).enumerate() {
                for (r, x) in column.iter().take(rows as usize).enumerate() {
                    put(c * stride + 4 * r, (*x as f32).to_le_bytes());
                }
            }
        }
        _ => return Err(bad("the scene's value does not fit this type")),
    }
    Ok(())
}

/// `mat4` → (4, 4), `mat3x4` → (3, 4).
fn matrix_shape(ty: &str) -> Option<(u32, u32)> {
    let dims = ty.strip_prefix("mat")?;
    let (c, r) = dims.split_once('x').unwrap_or((dims, dims));
    Some((c.parse().ok()?, r.parse().ok()?))
}

/// Which stream an attribute name means: a name containing `normal` takes normals, one
/// containing `pos` positions (`inputPosition`, `position`, HLSL's `input.position`,
/// WGSL's `pos`); case does not matter.
pub fn stream_of(name: &str) -> Option<Stream> {
    let lower = name.to_ascii_lowercase();
    if lower.contains("normal") {
        Some(Stream::Normal)
    } else if lower.contains("pos") {
        Some(Stream::Position)
    } else {
        None
    }
}

/// The vertex streams for `attributes`, from `mesh`.
pub fn vertex_streams(mesh: &Mesh, attributes: &[Attribute]) -> Result<Vec<VertexStream>, Error> {
    attributes
        .iter()
        .map(|a| {
            let stream = stream_of(&a.name).ok_or_else(|| {
                Error::Interface(format!(
                    "vertex attribute `{}` is neither a position nor a normal",
                    a.name
                ))
            })?;
            let components = match a.ty.as_str() {
                "vec3" => 3,
                "vec4" => 4,
                other => {
                    return Err(Error::Interface(format!(
                        "vertex attribute `{}` has type {other}; expected vec3 or vec4",
                        a.name
                    )))
                }
            };
            let source = match stream {
                Stream::Position => &mesh.positions,
                Stream::Normal => &mesh.normals,
            };
            // A vec4 position gets w = 1, a vec4 normal w = 0, as the canonical shaders'
            // vec4(p, 1.0) / vec4(n, 0.0) would.
            let w = if stream == Stream::Position { 1.0 } else { 0.0 };
            let data = source
                .iter()
                .flat_map(|v| {
                    let mut x = v.to_vec();
                    if components == 4 {
                        x.push(w);
                    }
                    x
                })
                .collect();
            Ok(VertexStream {
                location: a.location,
                components,
                data,
            })
        })
        .collect()
}
