//! A uniform block of the interface map as a `#[repr(C)]` Rust struct: each member at the
//! map's offset, with explicit padding between members, so that the struct is
//! `bytemuck::Pod` and its bytes are the buffer's bytes.
//!
//! The layout is the map's (std140 for legacy GLSL, what the source declared otherwise); the
//! Rust side only has to say how many bytes each member's type takes. std140 pads some
//! types (OpenGL 4.5 §7.6.2.2): a matrix's columns and an array's scalar or vector elements
//! are 16 bytes apart, which the Rust types here spell out as `[f32; 4]` columns and
//! elements (the value in the first components).

use heck::ToSnakeCase;

use crate::interface::{UniformBlock, UniformMember};

/// One field of the generated struct.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Field {
    /// A member of the block.
    Member {
        /// The Rust field name (snake case of the source name).
        name: String,
        /// The Rust type (`[f32; 3]`, `[[f32; 4]; 4]`, `i32`).
        ty: String,
        /// Byte offset in the block, from the interface map.
        offset: u32,
        /// The member as the map lists it (for the doc comment).
        source: UniformMember,
    },
    /// Padding: `len` bytes the shader does not read.
    Padding {
        /// Byte offset in the block.
        offset: u32,
        /// Length in bytes.
        len: u32,
    },
}

/// A uniform block laid out as Rust fields, in offset order, covering the block's size.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Struct {
    /// The fields, members and padding, in offset order.
    pub fields: Vec<Field>,
    /// The block's size in bytes (the struct's `size_of`).
    pub size: u32,
}

/// Lays out `block`, or says which member no Rust type fits.
pub fn layout(block: &UniformBlock) -> Result<Struct, String> {
    let mut members: Vec<&UniformMember> = block.members.iter().collect();
    members.sort_by_key(|m| m.offset);
    let mut fields = Vec::new();
    let mut names: Vec<String> = Vec::new();
    let mut cursor = 0;
    for m in members {
        let (ty, size) = member_type(m)?;
        if m.offset < cursor {
            return Err(format!(
                "uniform `{}` at offset {} overlaps the member before it",
                m.name, m.offset
            ));
        }
        if m.offset > cursor {
            fields.push(Field::Padding {
                offset: cursor,
                len: m.offset - cursor,
            });
        }
        let name = field_name(&m.name);
        if names.contains(&name) {
            return Err(format!(
                "two uniforms of block `{}` become the Rust field `{name}`",
                block.name
            ));
        }
        names.push(name.clone());
        fields.push(Field::Member {
            name,
            ty,
            offset: m.offset,
            source: m.clone(),
        });
        cursor = m.offset + size;
    }
    if cursor > block.size {
        return Err(format!(
            "the members of block `{}` end at byte {cursor}, past its size {}",
            block.name, block.size
        ));
    }
    if cursor < block.size {
        fields.push(Field::Padding {
            offset: cursor,
            len: block.size - cursor,
        });
    }
    Ok(Struct {
        fields,
        size: block.size,
    })
}

/// The snake-case Rust name of a uniform (`lightPos` → `light_pos`, `light.position` →
/// `light_position`), with `_` after a Rust keyword.
pub fn field_name(source: &str) -> String {
    let name = source.to_snake_case();
    let name = if name.starts_with(|c: char| c.is_ascii_digit()) || name.is_empty() {
        format!("m_{name}")
    } else {
        name
    };
    if KEYWORDS.contains(&name.as_str()) {
        format!("{name}_")
    } else {
        name
    }
}

/// Rust's strict and reserved keywords (the Rust Reference, "Keywords"), which a GLSL name
/// may be.
const KEYWORDS: &[&str] = &[
    "as", "break", "const", "continue", "crate", "else", "enum", "extern", "false", "fn", "for",
    "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return",
    "self", "static", "struct", "super", "trait", "true", "type", "unsafe", "use", "where",
    "while", "async", "await", "dyn", "abstract", "become", "box", "do", "final", "macro",
    "override", "priv", "typeof", "unsized", "virtual", "yield", "try", "gen",
];

/// The Rust type of a member and the bytes it covers.
fn member_type(m: &UniformMember) -> Result<(String, u32), String> {
    let unsupported = || {
        format!(
            "uniform `{}` of type `{}{}`: halfway::build has no Rust type for it",
            m.name,
            m.ty,
            m.array_len.map(|n| format!("[{n}]")).unwrap_or_default()
        )
    };
    let Some(len) = m.array_len else {
        if m.array_stride.is_some() {
            return Err(unsupported());
        }
        return value_type(&m.ty, m.size).ok_or_else(unsupported);
    };
    let stride = m.array_stride.ok_or_else(unsupported)?;
    // An element's own size: a matrix's as the whole array's stride says, a vector's or
    // scalar's unpadded.
    let (elem, elem_size) = match value_type(&m.ty, stride) {
        Some((ty, size)) if size == stride => (ty, size),
        _ => {
            let (scalar, count) = vector(&m.ty).ok_or_else(unsupported)?;
            if stride != 16 || count * 4 > 16 {
                return Err(unsupported());
            }
            // The element in the first components of a 16-byte slot.
            (format!("[{scalar}; 4]"), 16)
        }
    };
    Ok((format!("[{elem}; {len}]"), elem_size * len))
}

/// A scalar, vector or matrix type taking `size` bytes in the block.
fn value_type(ty: &str, size: u32) -> Option<(String, u32)> {
    if let Some((scalar, count)) = vector(ty) {
        let own = count * 4;
        return match count {
            1 => Some((scalar.to_owned(), own)),
            _ => Some((format!("[{scalar}; {count}]"), own)),
        };
    }
    let dims = ty.strip_prefix("mat")?;
    let (columns, rows) = match dims.split_once('x') {
        Some((c, r)) => (c.parse::<u32>().ok()?, r.parse::<u32>().ok()?),
        None => {
            let n = dims.parse::<u32>().ok()?;
            (n, n)
        }
    };
    if !(2..=4).contains(&columns) || !(2..=4).contains(&rows) || size % columns != 0 {
        return None;
    }
    match size / columns {
        stride if stride == rows * 4 => Some((format!("[[f32; {rows}]; {columns}]"), size)),
        16 => Some((format!("[[f32; 4]; {columns}]"), size)),
        _ => None,
    }
}

/// `float` → (`f32`, 1), `ivec3` → (`i32`, 3), `bool` → (`u32`, 1): GLSL's 32-bit scalars
/// (a `bool` in a uniform block is 32 bits, zero for false).
fn vector(ty: &str) -> Option<(&'static str, u32)> {
    let scalar = |prefix: &str| match prefix {
        "" => Some("f32"),
        "i" => Some("i32"),
        "u" | "b" => Some("u32"),
        _ => None,
    };
    match ty {
        "float" => return Some(("f32", 1)),
        "int" => return Some(("i32", 1)),
        "uint" | "bool" => return Some(("u32", 1)),
        _ => {}
    }
    let (prefix, count) = ty.split_once("vec")?;
    let count: u32 = count.parse().ok()?;
    (2..=4)
        .contains(&count)
        .then_some(())
        .and(scalar(prefix).map(|s| (s, count)))
}
