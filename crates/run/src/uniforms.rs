//! Scene + [`InterfaceMap`] → the bytes a runner uploads: uniform buffers laid out at the
//! interface map's offsets.
//!
//! The interface map is the only source of layout: offsets, sizes, types, sets, bindings and
//! attribute locations all come from it, so that a change in the lowering (or a shader with
//! another layout, like the HLSL cbuffers) needs no change here. What a name *means* is the
//! feed's business ([`crate::feed`]); this module holds the canonical programs' names
//! ([`value`]) that the feed asks, and the writer of the values it gives.

use crate::scene::math::{self, Mat4};
use crate::scene::Scene;
use halfway::interface::{InterfaceMap, UniformBlock, UniformMember};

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
    /// An int scalar (the `mode` switch), written as the member's int, uint or bool.
    Int(i32),
    /// A matrix, column-major; the member's type says how much of it the shader holds.
    Matrix(Mat4),
}

/// One uniform buffer, ready to upload.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UniformBuffer {
    /// The block's name, as a debug label for the buffer.
    pub name: String,
    /// Descriptor set (WGSL `@group`) it is bound in.
    pub set: u32,
    /// Binding within the set.
    pub binding: u32,
    /// The block's bytes, `size` of them, laid out at the interface map's offsets.
    pub bytes: Vec<u8>,
}

/// Which stream a canonical program's varying carries (the capture and probe passes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stream {
    /// The mesh's positions (w = 1 for a vec4 attribute).
    Position,
    /// The mesh's normals (w = 0 for a vec4 attribute).
    Normal,
}

/// One vertex attribute's data: `components` f32 per vertex, tightly packed.
#[derive(Clone, Debug, PartialEq)]
pub struct VertexStream {
    /// The attribute's shader location, from the interface map.
    pub location: u32,
    /// Floats per vertex: 1 to 4.
    pub components: u32,
    /// `components` × vertex count floats, vertex after vertex.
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

/// The scene value a uniform member named `name` stands for: the user's value where the
/// scene has one ([`Scene::uniforms`]), else the canonical GLSL names, the HLSL cbuffer
/// names, and the members the legacy lowering adds. The scene's model matrix is
/// the identity, so `modelview` is the view matrix.
pub fn value(scene: &Scene, name: &str, clip: ClipDepth) -> Option<Value> {
    let floats = |v: &[f64]| Some(Value::Floats(v.to_vec()));
    if let Some(given) = scene.uniforms.get(name) {
        return floats(given);
    }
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
        // gl_DepthRange as GL starts it (glDepthRange(0, 1)); the lowering's own uniforms.
        "halfway_DepthRange_near" => floats(&[0.0]),
        "halfway_DepthRange_far" | "halfway_DepthRange_diff" => floats(&[1.0]),
        _ => None,
    }
}

/// The inverse of [`value`] for the canonical GLSL names the scene holds as numbers: puts
/// `numbers` into the scene field behind `name`, so that the f64 reference (which shades the
/// scene's fields) draws what the GPU draws. The matrices (set by the camera) and the
/// lowering's members are not the scene's to take; the error says what is.
pub fn set_value(scene: &mut Scene, name: &str, numbers: &[f64]) -> Result<(), String> {
    let three = |n: &[f64]| -> Result<[f64; 3], String> {
        n.try_into()
            .map_err(|_| format!("`{name}` takes 3 numbers, not {}", n.len()))
    };
    let one = |n: &[f64]| match n {
        [x] => Ok(*x),
        _ => Err(format!("`{name}` takes 1 number, not {}", n.len())),
    };
    let (light, material) = (&mut scene.light, &mut scene.material);
    match name {
        "lightPos" => light.position = three(numbers)?,
        "lightColor" => light.color = three(numbers)?,
        "lightPower" => light.power = one(numbers)?,
        "ambientColor" => material.ambient = three(numbers)?,
        "diffuseColor" => material.diffuse = three(numbers)?,
        "specColor" => material.specular = three(numbers)?,
        "shininess" => material.shininess = one(numbers)?,
        "screenGamma" => material.screen_gamma = one(numbers)?,
        "mode" => {
            material.specular_model = match one(numbers)? {
                0.0 => crate::scene::Specular::BlinnPhong,
                1.0 => crate::scene::Specular::Phong,
                other => return Err(format!("`mode` is 0 (Blinn–Phong) or 1 (Phong), not {other}")),
            }
        }
        _ => {
            return Err(format!(
                "`{name}` is not a value the scene holds: the camera sets the matrices; the scene holds lightPos, lightColor, lightPower, ambientColor, diffuseColor, specColor, shininess, screenGamma and mode"
            ))
        }
    }
    Ok(())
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

/// Lays out every block's members from the scene's values for the canonical programs'
/// names ([`value`]): for the programs halfway ships, where a member with no value is a bug
/// of the runner, an error, never a silent zero. A user's program goes through the feed
/// ([`crate::feed::SceneFeed::uniform_buffers`]).
pub fn uniform_buffers(
    scene: &Scene,
    blocks: &[UniformBlock],
    clip: ClipDepth,
) -> Result<Vec<UniformBuffer>, Error> {
    uniform_buffers_with(blocks, &|member| match value(scene, &member.name, clip) {
        Some(v) => Ok(Some(v)),
        None if initializer(member).is_some() => Ok(None),
        None => {
            let note = member
                .note
                .as_deref()
                .map(|n| format!(" ({n})"))
                .unwrap_or_default();
            Err(Error::Interface(format!(
                "uniform `{}`{note} has no value in the scene: the runner knows the canonical shaders' uniforms only",
                member.name
            )))
        }
    })
}

/// Lays out every block's members with the values `lookup` gives; where it gives none, a
/// member takes its GLSL 1.20 initializer, else stays 0 (GL's initial value).
pub fn uniform_buffers_with(
    blocks: &[UniformBlock],
    lookup: &dyn Fn(&UniformMember) -> Result<Option<Value>, Error>,
) -> Result<Vec<UniformBuffer>, Error> {
    blocks
        .iter()
        .map(|block| {
            let mut bytes = vec![0u8; block.size as usize];
            for member in &block.members {
                let value = match (lookup(member)?, initializer(member)) {
                    (Some(v), _) => v,
                    (None, Some(default)) => Value::Floats(default),
                    (None, None) => continue,
                };
                write_member(&mut bytes, member, &value)?;
            }
            Ok(UniformBuffer {
                name: block.name.clone(),
                set: block.set,
                binding: block.binding,
                bytes,
            })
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

/// Writes one member at its offset, in the form its type names. An array takes its
/// elements' numbers one after another (`Value::Floats` of length × components), each
/// element at the map's array stride.
fn write_member(bytes: &mut [u8], member: &UniformMember, value: &Value) -> Result<(), Error> {
    let bad =
        |why: &str| Error::Interface(format!("uniform `{}` ({}): {why}", member.name, member.ty));
    let base = member.offset as usize;
    if base + member.size as usize > bytes.len() {
        return Err(bad("the member lies outside its block"));
    }
    let Some(len) = member.array_len else {
        return write_element(&mut bytes[base..], member, member.size, value);
    };
    let (Value::Floats(all), Some(stride)) = (value, member.array_stride) else {
        return Err(bad("an array takes a list of numbers"));
    };
    if len == 0 || all.len() % len as usize != 0 {
        return Err(bad(&format!(
            "{} numbers do not split into {len} elements",
            all.len()
        )));
    }
    let per = all.len() / len as usize;
    for (i, element) in all.chunks(per).enumerate() {
        let at = base + i * stride as usize;
        let element = if member.ty.starts_with("mat") {
            let (cols, rows) =
                matrix_shape(&member.ty).ok_or_else(|| bad("unknown matrix type"))?;
            if element.len() != (cols * rows) as usize {
                return Err(bad("a matrix element takes columns × rows numbers"));
            }
            let mut m = [[0.0; 4]; 4];
            for (c, column) in element.chunks(rows as usize).enumerate() {
                m[c][..column.len()].copy_from_slice(column);
            }
            Value::Matrix(m)
        } else {
            Value::Floats(element.to_vec())
        };
        write_element(&mut bytes[at..], member, stride, &element)?;
    }
    Ok(())
}

/// Reads one member back from a block's bytes, as `write_member` lays it out: its
/// components in order (matrices column by column, array elements one after another), ints
/// and bools as their values. A host that fills a block itself (a `#[repr(C)]` struct from
/// `halfway::build`) hands its bytes to the runners this way, by name like any other value,
/// so every runner gets them and a struct that puts a value elsewhere than the map shows.
pub fn read_member(bytes: &[u8], member: &UniformMember) -> Result<Vec<f64>, Error> {
    let bad =
        |why: &str| Error::Interface(format!("uniform `{}` ({}): {why}", member.name, member.ty));
    let word = |at: usize| {
        bytes
            .get(at..at + 4)
            .map(|w| [w[0], w[1], w[2], w[3]])
            .ok_or_else(|| bad("the member lies outside the block's bytes"))
    };
    let ty = member.ty.as_str();
    let element = |at: usize, size: u32, out: &mut Vec<f64>| -> Result<(), Error> {
        if let Some((kind, n)) = vector_shape(ty) {
            for i in 0..n {
                let w = word(at + 4 * i)?;
                out.push(match kind {
                    'f' => f32::from_le_bytes(w) as f64,
                    'u' => u32::from_le_bytes(w) as f64,
                    _ => i32::from_le_bytes(w) as f64,
                });
            }
            return Ok(());
        }
        let (cols, rows) = matrix_shape(ty).ok_or_else(|| bad("unknown type"))?;
        let stride = (size / cols) as usize;
        for c in 0..cols as usize {
            for r in 0..rows as usize {
                out.push(f32::from_le_bytes(word(at + c * stride + 4 * r)?) as f64);
            }
        }
        Ok(())
    };
    let base = member.offset as usize;
    let mut out = Vec::new();
    match (member.array_len, member.array_stride) {
        (Some(len), Some(stride)) => {
            for i in 0..len as usize {
                element(base + i * stride as usize, stride, &mut out)?;
            }
        }
        _ => element(base, member.size, &mut out)?,
    }
    Ok(out)
}

/// Writes one value of `member`'s element type at the start of `bytes`; `size` is the
/// element's size in the block (a matrix's column stride is size / columns).
fn write_element(
    bytes: &mut [u8],
    member: &UniformMember,
    size: u32,
    value: &Value,
) -> Result<(), Error> {
    let bad =
        |why: &str| Error::Interface(format!("uniform `{}` ({}): {why}", member.name, member.ty));
    let mut put = |at: usize, word: [u8; 4]| match bytes.get_mut(at..at + 4) {
        Some(slot) => {
            slot.copy_from_slice(&word);
            Ok(())
        }
        None => Err(bad("the member lies outside its block")),
    };
    let ty = member.ty.as_str();
    match (vector_shape(ty), value) {
        (Some((kind, 1)), Value::Int(i)) if kind != 'f' => put(0, i.to_le_bytes())?,
        (Some((kind, n)), Value::Floats(f)) => {
            if f.len() != n {
                return Err(bad(&format!("the scene gives {} components", f.len())));
            }
            for (i, x) in f.iter().enumerate() {
                let word = match kind {
                    'f' => (*x as f32).to_le_bytes(),
                    'u' => (*x as u32).to_le_bytes(),
                    // int, and bool as std140 stores it: a 32-bit 0 or 1.
                    _ => (*x as i32).to_le_bytes(),
                };
                put(4 * i, word)?;
            }
        }
        (_, Value::Floats(f)) if ty.starts_with("mat") => {
            let (cols, rows) = matrix_shape(ty).ok_or_else(|| bad("unknown matrix type"))?;
            if f.len() != (cols * rows) as usize {
                return Err(bad(&format!("the scene gives {} numbers", f.len())));
            }
            let mut m = [[0.0; 4]; 4];
            for (c, column) in f.chunks(rows as usize).enumerate() {
                m[c][..column.len()].copy_from_slice(column);
            }
            return write_element(bytes, member, size, &Value::Matrix(m));
        }
        (_, Value::Matrix(m)) if ty.starts_with("mat") => {
            let (cols, rows) = matrix_shape(ty).ok_or_else(|| bad("unknown matrix type"))?;
            // Column stride from the map itself: std140 pads every column to 16 bytes, WGSL
            // packs mat2x2 columns at 8; size / columns is right for both.
            let stride = (size / cols) as usize;
            if cols > 4 || rows > 4 {
                return Err(bad("matrices have at most 4 columns and rows"));
            }
            for (c, column) in m.iter().take(cols as usize).enumerate() {
                for (r, x) in column.iter().take(rows as usize).enumerate() {
                    put(c * stride + 4 * r, (*x as f32).to_le_bytes())?;
                }
            }
        }
        _ => return Err(bad("the scene's value does not fit this type")),
    }
    Ok(())
}

/// `float` → ('f', 1), `ivec3` → ('i', 3), `bvec2` → ('b', 2), `uint` → ('u', 1); `None`
/// for anything else.
pub(crate) fn vector_shape(ty: &str) -> Option<(char, usize)> {
    let (kind, rest) = match ty {
        "float" => return Some(('f', 1)),
        "int" => return Some(('i', 1)),
        "uint" => return Some(('u', 1)),
        "bool" => return Some(('b', 1)),
        _ if ty.starts_with("vec") => ('f', &ty[3..]),
        _ if ty.len() > 4 && ty[1..].starts_with("vec") => (ty.as_bytes()[0] as char, &ty[4..]),
        _ => return None,
    };
    let n = rest.parse::<usize>().ok()?;
    (matches!(kind, 'f' | 'i' | 'u' | 'b') && (2..=4).contains(&n)).then_some((kind, n))
}

/// `mat4` → (4, 4), `mat3x4` → (3, 4).
pub(crate) fn matrix_shape(ty: &str) -> Option<(u32, u32)> {
    let dims = ty.strip_prefix("mat")?;
    let (c, r) = dims.split_once('x').unwrap_or((dims, dims));
    Some((c.parse().ok()?, r.parse().ok()?))
}

/// Which stream a canonical program's varying carries (`normalInterp`, HLSL's `normal` → the
/// normal; `vertPos`, `viewPos` → the position), by the feed's spellings
/// ([`crate::feed::Stream::guess`]).
pub fn stream_of(name: &str) -> Option<Stream> {
    match crate::feed::Stream::guess(name)? {
        crate::feed::Stream::Position => Some(Stream::Position),
        crate::feed::Stream::Normal => Some(Stream::Normal),
        _ => None,
    }
}
