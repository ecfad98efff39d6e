//! std140 layout of the gathered uniform block, and interface locations.
//!
//! The host fills the block from the interface map's offsets, so they must be std140 exactly
//! as naga lays the block out. The rules (OpenGL 4.5 §7.6.2.2): scalars align to 4; vec2 to 8;
//! vec3 and vec4 to 16 (vec3 is 12 bytes); a matrix is an array of its columns; array elements
//! and structs align to 16 and round their size up to it.

use std::collections::BTreeMap;

use crate::interface::UniformMember;

use super::decl::{Member, StructDef};

/// A built-in GLSL type: scalar kind and shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Builtin {
    /// `f` float, `i` int, `b` bool.
    pub kind: char,
    /// Columns (1 for scalars and vectors).
    pub columns: u32,
    /// Rows: components of a vector, 1 for scalars.
    pub rows: u32,
}

pub fn builtin(ty: &str) -> Option<Builtin> {
    let b = |kind, columns, rows| {
        Some(Builtin {
            kind,
            columns,
            rows,
        })
    };
    match ty {
        "float" => b('f', 1, 1),
        "int" => b('i', 1, 1),
        "bool" => b('b', 1, 1),
        "vec2" => b('f', 1, 2),
        "vec3" => b('f', 1, 3),
        "vec4" => b('f', 1, 4),
        "ivec2" => b('i', 1, 2),
        "ivec3" => b('i', 1, 3),
        "ivec4" => b('i', 1, 4),
        "bvec2" => b('b', 1, 2),
        "bvec3" => b('b', 1, 3),
        "bvec4" => b('b', 1, 4),
        "mat2" | "mat2x2" => b('f', 2, 2),
        "mat3" | "mat3x3" => b('f', 3, 3),
        "mat4" | "mat4x4" => b('f', 4, 4),
        "mat2x3" => b('f', 2, 3),
        "mat2x4" => b('f', 2, 4),
        "mat3x2" => b('f', 3, 2),
        "mat3x4" => b('f', 3, 4),
        "mat4x2" => b('f', 4, 2),
        "mat4x3" => b('f', 4, 3),
        _ => None,
    }
}

/// Sampler types the lowering splits into texture + sampler: (texture type, lookup suffix).
pub fn sampler(ty: &str) -> Option<(&'static str, &'static str)> {
    match ty {
        "sampler2D" => Some(("texture2D", "2D")),
        "samplerCube" => Some(("textureCube", "Cube")),
        "sampler1D" => Some(("texture1D", "1D")),
        "sampler3D" => Some(("texture3D", "3D")),
        _ => None,
    }
}

/// Interface locations one value of `ty` takes (a matrix one per column).
pub fn locations(ty: &str) -> Option<u32> {
    builtin(ty).filter(|b| b.kind == 'f').map(|b| b.columns)
}

fn round_up(value: u32, align: u32) -> u32 {
    value.div_ceil(align) * align
}

/// (alignment, size) of a value of `ty`, std140.
pub fn std140(ty: &str, structs: &BTreeMap<String, StructDef>) -> Result<(u32, u32), String> {
    std140_depth(ty, structs, 0)
}

fn std140_depth(
    ty: &str,
    structs: &BTreeMap<String, StructDef>,
    depth: u32,
) -> Result<(u32, u32), String> {
    if let Some(b) = builtin(ty) {
        let vector = |rows: u32| match rows {
            1 => (4, 4),
            2 => (8, 8),
            3 => (16, 12),
            _ => (16, 16),
        };
        return Ok(if b.columns == 1 {
            vector(b.rows)
        } else {
            // Columns are array elements: aligned and strided to 16.
            (16, 16 * b.columns)
        });
    }
    let def = structs
        .get(ty)
        .ok_or_else(|| format!("unknown type `{ty}`"))?;
    if depth > 16 {
        return Err(format!("struct `{ty}` nests too deeply"));
    }
    let mut offset = 0;
    let mut align = 16;
    for m in &def.members {
        let (a, size) = member_std140(m, structs, depth + 1)?;
        align = align.max(a);
        offset = round_up(offset, a) + size;
    }
    Ok((align, round_up(offset, align)))
}

fn member_std140(
    m: &Member,
    structs: &BTreeMap<String, StructDef>,
    depth: u32,
) -> Result<(u32, u32), String> {
    let (align, size) = std140_depth(&m.ty, structs, depth)?;
    Ok(match m.array {
        Some(n) => {
            let (align, stride) = array(align, size);
            (align, stride * n)
        }
        None => (align, size),
    })
}

/// (alignment, stride) of array elements of that alignment and size.
fn array(align: u32, size: u32) -> (u32, u32) {
    let align = align.max(16);
    (align, round_up(size, align))
}

/// One top-level member of the block, as declared.
#[derive(Clone, Debug)]
pub struct BlockEntry {
    pub name: String,
    pub ty: String,
    pub array: Option<u32>,
    pub precision: Option<crate::interface::QualifierPrecision>,
    pub default: Option<Vec<f64>>,
    pub note: Option<String>,
}

/// Lays out the block: the interface members (flattened, struct members as `s.m`) and the
/// block's size.
pub fn block(
    entries: &[BlockEntry],
    structs: &BTreeMap<String, StructDef>,
) -> Result<(Vec<UniformMember>, u32), String> {
    let mut members = Vec::new();
    let mut offset = 0;
    for e in entries {
        let (align, size) = std140(&e.ty, structs)?;
        let (align, total, stride) = match e.array {
            Some(n) => {
                let (align, stride) = array(align, size);
                (align, stride * n, Some(stride))
            }
            None => (align, size, None),
        };
        offset = round_up(offset, align);
        if structs.contains_key(&e.ty) {
            let count = e.array.unwrap_or(1);
            for i in 0..count {
                let prefix = match e.array {
                    Some(_) => format!("{}[{i}]", e.name),
                    None => e.name.clone(),
                };
                flatten_struct(
                    &prefix,
                    &e.ty,
                    offset + i * stride.unwrap_or(0),
                    structs,
                    &mut members,
                )?;
            }
        } else {
            members.push(UniformMember {
                name: e.name.clone(),
                offset,
                size: total,
                ty: e.ty.clone(),
                array_len: e.array,
                array_stride: stride,
                precision: e.precision,
                default: e.default.as_ref().map(|v| serde_json::json!(v)),
                note: e.note.clone(),
            });
        }
        offset += total;
    }
    Ok((members, round_up(offset, 16)))
}

fn flatten_struct(
    prefix: &str,
    ty: &str,
    base: u32,
    structs: &BTreeMap<String, StructDef>,
    out: &mut Vec<UniformMember>,
) -> Result<(), String> {
    let def = structs
        .get(ty)
        .ok_or_else(|| format!("unknown type `{ty}`"))?;
    let mut offset = 0;
    for m in &def.members {
        let (align, size) = std140(&m.ty, structs)?;
        let (align, total, stride) = match m.array {
            Some(n) => {
                let (align, stride) = array(align, size);
                (align, stride * n, Some(stride))
            }
            None => (align, size, None),
        };
        offset = round_up(offset, align);
        let name = format!("{prefix}.{}", m.name);
        if structs.contains_key(&m.ty) {
            for i in 0..m.array.unwrap_or(1) {
                let inner = match m.array {
                    Some(_) => format!("{name}[{i}]"),
                    None => name.clone(),
                };
                flatten_struct(
                    &inner,
                    &m.ty,
                    base + offset + i * stride.unwrap_or(0),
                    structs,
                    out,
                )?;
            }
        } else {
            out.push(UniformMember {
                name,
                offset: base + offset,
                size: total,
                ty: m.ty.clone(),
                array_len: m.array,
                array_stride: stride,
                precision: None,
                default: None,
                note: None,
            });
        }
        offset += total;
    }
    Ok(())
}

/// (alignment, size) as naga's GLSL reader lays `ty` out in a std140 block: like std140, but
/// a struct aligns only to its largest member and rounds its size only to that.
fn naga_std140(
    ty: &str,
    structs: &BTreeMap<String, StructDef>,
    depth: u32,
) -> Result<(u32, u32), String> {
    let Some(def) = structs.get(ty) else {
        return std140_depth(ty, structs, depth);
    };
    if depth > 16 {
        return Err(format!("struct `{ty}` nests too deeply"));
    }
    let mut offset = 0;
    let mut align = 1;
    for m in &def.members {
        let (a, size) = naga_std140(&m.ty, structs, depth + 1)?;
        let (a, size) = match m.array {
            Some(n) => {
                let (a, stride) = array(a, size);
                (a, stride * n)
            }
            None => (a, size),
        };
        align = align.max(a);
        offset = round_up(offset, a) + size;
    }
    Ok((align, round_up(offset, align)))
}

/// Checks that naga lays out the members of struct `ty` (and of the structs inside it) at
/// their std140 offsets; padding can fix the block's own members but not a struct's.
fn check_struct(ty: &str, structs: &BTreeMap<String, StructDef>, depth: u32) -> Result<(), String> {
    let Some(def) = structs.get(ty) else {
        return Ok(());
    };
    if depth > 16 {
        return Err(format!("struct `{ty}` nests too deeply"));
    }
    let (mut ours, mut naga) = (0, 0);
    for m in &def.members {
        let (a, size) = std140_depth(&m.ty, structs, depth + 1)?;
        let (na, nsize) = naga_std140(&m.ty, structs, depth + 1)?;
        let ((a, size), (na, nsize)) = match m.array {
            Some(n) => {
                let ((a, s), (na, ns)) = (array(a, size), array(na, nsize));
                ((a, s * n), (na, ns * n))
            }
            None => ((a, size), (na, nsize)),
        };
        ours = round_up(ours, a);
        naga = round_up(naga, na);
        if ours != naga || size != nsize {
            return Err(format!(
                "member `{}` of struct `{ty}` would not be at its std140 offset in naga; halfway's lowering does not support this uniform struct layout",
                m.name
            ));
        }
        check_struct(&m.ty, structs, depth + 1)?;
        ours += size;
        naga += nsize;
    }
    Ok(())
}

/// Checks that naga lays out every struct the block holds as std140 does. (A struct entry
/// itself is stored as a one-element array, which naga aligns and strides to 16 like std140;
/// the members of a struct cannot be fixed that way.)
pub fn check_naga_layout(
    entries: &[BlockEntry],
    structs: &BTreeMap<String, StructDef>,
) -> Result<(), String> {
    for e in entries {
        check_struct(&e.ty, structs, 0)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(name: &str, ty: &str, array: Option<u32>) -> BlockEntry {
        BlockEntry {
            name: name.into(),
            ty: ty.into(),
            array,
            precision: None,
            default: None,
            note: None,
        }
    }

    #[test]
    fn std140_offsets() {
        let entries = [
            entry("a", "float", None),
            entry("b", "vec3", None),
            entry("c", "float", None),
            entry("m", "mat3", None),
            entry("v", "vec2", Some(3)),
            entry("d", "vec2", None),
        ];
        let (members, size) = block(&entries, &BTreeMap::new()).unwrap();
        let offsets: Vec<u32> = members.iter().map(|m| m.offset).collect();
        assert_eq!(offsets, [0, 16, 28, 32, 80, 128]);
        assert_eq!(members[3].size, 48);
        assert_eq!(members[4].array_stride, Some(16));
        assert_eq!(members[4].size, 48);
        assert_eq!(size, 144);
    }
}
