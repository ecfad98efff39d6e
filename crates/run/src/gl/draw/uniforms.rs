//! Every active uniform from the [`Feed`](super::Feed): samplers get a texture on a unit of
//! their own, the default block's values go through `glUniform*`, and uniform blocks through
//! a buffer laid out at the offsets and strides GL reports.

use glow::HasContext;

use super::names::{glsl_type, located, shape, Kind};
use super::objects::Objects;
use super::textures::bind_texture;
use super::GlDraw;
use crate::gl::context::GlContext;
use crate::texture::TextureKind;
use crate::uniforms::Value;
use crate::Error;

/// Flattens a value to `count` numbers in GL's order for a uniform of `columns` columns of
/// `components` (matrices column-major, taken from the top-left of a 4×4).
fn numbers(value: &Value, components: u32, columns: u32, count: usize) -> Option<Vec<f64>> {
    let out = match value {
        Value::Floats(f) => f.clone(),
        Value::Int(i) => vec![*i as f64],
        Value::Matrix(m) if columns > 1 => m
            .iter()
            .take(columns as usize)
            .flat_map(|c| c.iter().take(components as usize).copied())
            .collect(),
        Value::Matrix(_) => return None,
    };
    (out.len() == count).then_some(out)
}

/// Where GL puts each active uniform, by uniform index: its block (−1 for the default
/// block), and within a block its offset and strides in bytes.
struct Layout {
    block: Vec<i32>,
    offset: Vec<i32>,
    array_stride: Vec<i32>,
    matrix_stride: Vec<i32>,
}

/// One active uniform's type as GL reports it, and the name the feed knows it by.
struct Uniform<'a> {
    /// The name GL gives (`lights[0].color`, `block.member`).
    gl_name: &'a str,
    /// The name asked of the feed: without `[0]`, and without the block's instance where
    /// the draw says so.
    name: String,
    kind: Kind,
    components: u32,
    columns: u32,
    /// Array elements (1 for a plain uniform).
    size: usize,
}

/// Sets every active uniform of `program` from the feed.
///
/// # Safety
/// `ctx` is current on the calling thread; `program` is its, linked and in use.
pub(super) unsafe fn feed_uniforms(
    ctx: &GlContext,
    program: glow::Program,
    d: &GlDraw<'_>,
    o: &mut Objects<'_>,
) -> Result<(), Error> {
    let gl = &ctx.gl;
    // SAFETY: queries on the linked program of the current context (the contract); each
    // returns owned data, one entry per index in `all`.
    let (count, layout, mut block_bytes) = unsafe {
        let count = gl.get_active_uniforms(program);
        let all: Vec<u32> = (0..count).collect();
        let param = |p| gl.get_active_uniforms_parameter(program, &all, p);
        let layout = Layout {
            block: param(glow::UNIFORM_BLOCK_INDEX),
            offset: param(glow::UNIFORM_OFFSET),
            array_stride: param(glow::UNIFORM_ARRAY_STRIDE),
            matrix_stride: param(glow::UNIFORM_MATRIX_STRIDE),
        };
        let blocks = gl.get_program_parameter_i32(program, glow::ACTIVE_UNIFORM_BLOCKS) as u32;
        let block_bytes: Vec<Vec<u8>> = (0..blocks)
            .map(|b| {
                let size = gl.get_active_uniform_block_parameter_i32(
                    program,
                    b,
                    glow::UNIFORM_BLOCK_DATA_SIZE,
                );
                vec![0u8; size.max(0) as usize]
            })
            .collect();
        (count, layout, block_bytes)
    };
    let mut units = 0u32;
    for i in 0..count {
        // SAFETY: `i` is below the program's active uniform count, on the current context.
        let Some(u) = (unsafe { gl.get_active_uniform(program, i) }) else {
            continue;
        };
        if u.name.starts_with("gl_") {
            continue;
        }
        let block = layout.block[i as usize];
        let mut name = u.name.strip_suffix("[0]").unwrap_or(&u.name).to_owned();
        if block >= 0 && d.strip_block_instance {
            if let Some((_, rest)) = name.split_once('.') {
                name = rest.to_owned();
            }
        }
        let (kind, components, columns) = shape(u.utype).ok_or_else(|| {
            located(
                d,
                &name,
                format!(
                    "uniform `{name}` has a type the GL runner cannot feed ({:#x})",
                    u.utype
                ),
            )
        })?;
        let uniform = Uniform {
            gl_name: &u.name,
            name,
            kind,
            components,
            columns,
            size: u.size as usize,
        };
        if kind == Kind::Sampler {
            // SAFETY: `ctx` is current and `program` linked and in use on it (the contract).
            unsafe { feed_sampler(ctx, program, &uniform, u.utype, units, d, o)? };
            units += 1;
            continue;
        }
        let Some(values) = value(ctx, &uniform, d)? else {
            // Left at its initial value, as the feed says (it noted why).
            continue;
        };
        if block >= 0 {
            let bytes = &mut block_bytes[block as usize];
            write_member(bytes, &layout, i as usize, &uniform, &values)?;
            continue;
        }
        // SAFETY: `value` left `ctx` current; `program` is its, linked and in use.
        unsafe { set_default(gl, program, &uniform, &values)? };
    }
    // SAFETY: `ctx` is current (`value` and `feed_sampler` leave it so), `program` is its.
    unsafe { upload_blocks(gl, program, &block_bytes, o) }
}

/// Binds the feed's texture for a sampler uniform on texture unit `unit`.
///
/// # Safety
/// `ctx` is current on the calling thread; `program` is its, linked and in use.
unsafe fn feed_sampler(
    ctx: &GlContext,
    program: glow::Program,
    u: &Uniform<'_>,
    utype: u32,
    unit: u32,
    d: &GlDraw<'_>,
    o: &mut Objects<'_>,
) -> Result<(), Error> {
    let name = &u.name;
    let texture_kind = if utype == glow::SAMPLER_CUBE {
        TextureKind::Cube
    } else {
        TextureKind::TwoD
    };
    if u.size != 1 {
        return Err(located(
            d,
            name,
            format!("uniform `{name}`: the GL runner binds no arrays of samplers"),
        ));
    }
    let texture = d.feed.texture(name, texture_kind);
    ctx.ensure_current()?;
    let gl = &ctx.gl;
    // SAFETY: `ctx` is current again after the feed ran, and `o` holds its objects.
    unsafe { bind_texture(gl, o, unit, &texture)? };
    // SAFETY: `program` is in use on the current context; a location it reports, or none
    // (then GL ignores the call).
    unsafe {
        gl.uniform_1_i32(
            gl.get_uniform_location(program, u.gl_name).as_ref(),
            unit as i32,
        )
    };
    Ok(())
}

/// The feed's numbers for a non-sampler uniform, as many as its type and size take, or
/// `None` where the feed leaves it at its initial value; the context is current again when
/// this returns.
fn value(ctx: &GlContext, u: &Uniform<'_>, d: &GlDraw<'_>) -> Result<Option<Vec<f64>>, Error> {
    let name = &u.name;
    let want = (u.components * u.columns) as usize * u.size;
    let element = glsl_type(u.kind, u.components, u.columns);
    let ty = if u.size > 1 {
        format!("{element}[{}]", u.size)
    } else {
        element
    };
    let value = d.feed.uniform(name, &ty);
    ctx.ensure_current()?;
    let Some(value) = value? else {
        return Ok(None);
    };
    numbers(&value, u.components, u.columns, want)
        .map(Some)
        .ok_or_else(|| {
            located(
                d,
                name,
                format!("uniform `{name}` needs {want} numbers; the value given does not fit"),
            )
        })
}

/// Writes a block member's numbers into its block's bytes at the offset and strides GL
/// reported for uniform `index`; a member that lies outside its block is an error.
fn write_member(
    bytes: &mut [u8],
    layout: &Layout,
    index: usize,
    u: &Uniform<'_>,
    values: &[f64],
) -> Result<(), Error> {
    let per = (u.components * u.columns) as usize;
    let base = layout.offset[index] as usize;
    let (astride, mstride) = (
        layout.array_stride[index] as usize,
        layout.matrix_stride[index] as usize,
    );
    for (e, element) in values.chunks(per).enumerate() {
        for (c, column) in element.chunks(u.components as usize).enumerate() {
            for (r, x) in column.iter().enumerate() {
                let at = base + e * astride + c * mstride + 4 * r;
                let word = match u.kind {
                    Kind::Float => (*x as f32).to_le_bytes(),
                    Kind::Int => (*x as i32).to_le_bytes(),
                    Kind::Uint | Kind::Bool | Kind::Sampler => (*x as u32).to_le_bytes(),
                };
                let slot = bytes.get_mut(at..at + 4).ok_or_else(|| {
                    Error::Gl(format!("uniform `{}` lies outside its block", u.name))
                })?;
                slot.copy_from_slice(&word);
            }
        }
    }
    Ok(())
}

/// Sets a default-block uniform through the `glUniform*` call of its type.
///
/// # Safety
/// `gl` is current on the calling thread; `program` is its, linked and in use.
unsafe fn set_default(
    gl: &glow::Context,
    program: glow::Program,
    u: &Uniform<'_>,
    values: &[f64],
) -> Result<(), Error> {
    // SAFETY: `program` is linked on the current context (the contract).
    let location = unsafe { gl.get_uniform_location(program, u.gl_name) };
    let loc = location.as_ref();
    let f: Vec<f32> = values.iter().map(|x| *x as f32).collect();
    let n: Vec<i32> = values.iter().map(|x| *x as i32).collect();
    // SAFETY: `program` is in use on the current context; glow passes each slice's length
    // over the type's components as the count, so GL reads `values.len()` numbers, which
    // `value` made exactly the uniform's components × columns × array size.
    unsafe {
        match (u.kind, u.components, u.columns) {
            (Kind::Float, 1, 1) => gl.uniform_1_f32_slice(loc, &f),
            (Kind::Float, 2, 1) => gl.uniform_2_f32_slice(loc, &f),
            (Kind::Float, 3, 1) => gl.uniform_3_f32_slice(loc, &f),
            (Kind::Float, 4, 1) => gl.uniform_4_f32_slice(loc, &f),
            (Kind::Float, 2, 2) => gl.uniform_matrix_2_f32_slice(loc, false, &f),
            (Kind::Float, 3, 3) => gl.uniform_matrix_3_f32_slice(loc, false, &f),
            (Kind::Float, 4, 4) => gl.uniform_matrix_4_f32_slice(loc, false, &f),
            (Kind::Uint, c, 1) => {
                let w: Vec<u32> = values.iter().map(|x| *x as u32).collect();
                match c {
                    1 => gl.uniform_1_u32_slice(loc, &w),
                    2 => gl.uniform_2_u32_slice(loc, &w),
                    3 => gl.uniform_3_u32_slice(loc, &w),
                    _ => gl.uniform_4_u32_slice(loc, &w),
                }
            }
            (_, 1, 1) => gl.uniform_1_i32_slice(loc, &n),
            (_, 2, 1) => gl.uniform_2_i32_slice(loc, &n),
            (_, 3, 1) => gl.uniform_3_i32_slice(loc, &n),
            (_, _, 1) => gl.uniform_4_i32_slice(loc, &n),
            _ => return Err(Error::Gl(format!("uniform `{}`: unexpected shape", u.name))),
        }
    }
    Ok(())
}

/// One buffer per uniform block, holding its bytes, bound at the block's own index.
///
/// # Safety
/// `gl` is current on the calling thread; `program` is its.
unsafe fn upload_blocks(
    gl: &glow::Context,
    program: glow::Program,
    block_bytes: &[Vec<u8>],
    o: &mut Objects<'_>,
) -> Result<(), Error> {
    for (b, bytes) in block_bytes.iter().enumerate() {
        // SAFETY: the buffer is made here and recorded in `o`; `glBufferData` copies `bytes`
        // (its length given, the block's data size as GL reported it) before returning;
        // `b` is one of the program's active block indices.
        unsafe {
            let buffer = gl.create_buffer().map_err(Error::Gl)?;
            o.buffers.push(buffer);
            gl.bind_buffer(glow::UNIFORM_BUFFER, Some(buffer));
            gl.buffer_data_u8_slice(glow::UNIFORM_BUFFER, bytes, glow::STATIC_DRAW);
            gl.bind_buffer_base(glow::UNIFORM_BUFFER, b as u32, Some(buffer));
            gl.uniform_block_binding(program, b as u32, b as u32);
        }
    }
    Ok(())
}
