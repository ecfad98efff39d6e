//! The program as GL builds it: both stages compiled (GL's log as located errors), linked,
//! every active attribute bound to a location of ours, linked again, and each fed from the
//! [`Feed`](super::Feed) into a buffer of its own.

use glow::HasContext;

use super::names::{glsl_type, shape};
use super::objects::Objects;
use super::{GlDraw, GlShader};
use crate::gl::context::GlContext;
use crate::gl::log::compile_log;
use crate::Error;
use halfway::{Diagnostic, Diagnostics};

/// The linked program of `d`, in use, its attributes fed.
///
/// # Safety
/// `ctx` is current on the calling thread and `o` holds objects of `ctx` only.
pub(super) unsafe fn program(
    ctx: &GlContext,
    d: &GlDraw<'_>,
    o: &mut Objects<'_>,
) -> Result<glow::Program, Error> {
    let gl = &ctx.gl;
    // SAFETY: `ctx` is current (the contract); the shaders and program are made here and
    // recorded in `o` at once, so they are deleted however this returns.
    let program = unsafe {
        let vs = compile(gl, glow::VERTEX_SHADER, d.vertex)?;
        o.shaders.push(vs);
        let fs = compile(gl, glow::FRAGMENT_SHADER, d.fragment)?;
        o.shaders.push(fs);
        let program = gl.create_program().map_err(Error::Gl)?;
        o.programs.push(program);
        gl.attach_shader(program, vs);
        gl.attach_shader(program, fs);
        link(gl, program, d)?;
        program
    };
    // Attributes: GL names them; bind each to a location of our choosing and relink.
    // SAFETY: `program` is linked on the current context; the queries return owned data.
    let attributes: Vec<glow::ActiveAttribute> = unsafe {
        (0..gl.get_active_attributes(program))
            .filter_map(|i| gl.get_active_attribute(program, i))
            .filter(|a| !a.name.starts_with("gl_"))
            .collect()
    };
    // SAFETY: as above; binding locations takes effect at the link that follows.
    unsafe {
        for (i, a) in attributes.iter().enumerate() {
            gl.bind_attrib_location(program, i as u32, &a.name);
        }
        link(gl, program, d)?;
        gl.use_program(Some(program));
    }
    for a in &attributes {
        // SAFETY: `ctx` is current and `program` linked and in use on it.
        unsafe { feed_attribute(ctx, program, a, d, o)? };
    }
    Ok(program)
}

/// One attribute's data from the feed, in a buffer of its own at the attribute's location.
///
/// # Safety
/// `ctx` is current on the calling thread; `program` is its, linked and in use.
unsafe fn feed_attribute(
    ctx: &GlContext,
    program: glow::Program,
    a: &glow::ActiveAttribute,
    d: &GlDraw<'_>,
    o: &mut Objects<'_>,
) -> Result<(), Error> {
    let gl = &ctx.gl;
    // The feed refuses what it cannot give (an int, a matrix, an array) with its own
    // message; only float and vecN streams come back.
    let ty = match shape(a.atype) {
        Some((kind, n, c)) if a.size == 1 => glsl_type(kind, n, c),
        Some((kind, n, c)) => format!("{}[{}]", glsl_type(kind, n, c), a.size),
        None => format!("GL type {:#x}", a.atype),
    };
    let data = d.feed.attribute(&a.name, &ty);
    ctx.ensure_current()?;
    let data = data?;
    let components = data.len() as u32 / d.vertex_count.max(1);
    if !(1..=4).contains(&components) || data.len() != (components * d.vertex_count) as usize {
        return Err(Error::Interface(format!(
            "attribute `{}`: {} numbers for {} vertices of {components}",
            a.name,
            data.len(),
            d.vertex_count
        )));
    }
    // SAFETY: `program` is linked on the current context (the contract, and
    // `ensure_current` after the feed ran).
    let location = unsafe { gl.get_attrib_location(program, &a.name) }
        .ok_or_else(|| Error::Gl(format!("attribute `{}` has no location", a.name)))?;
    let bytes: Vec<u8> = data.iter().flat_map(|x| x.to_le_bytes()).collect();
    // SAFETY: the buffer is made here and recorded in `o`; `glBufferData` copies `bytes` (its
    // length given) before returning; the pointer is offset 0 into that bound buffer, which
    // holds `components` floats for each of the `vertex_count` vertices a draw fetches
    // (checked above; an index past them was refused by `draw`).
    unsafe {
        let buffer = gl.create_buffer().map_err(Error::Gl)?;
        o.buffers.push(buffer);
        gl.bind_buffer(glow::ARRAY_BUFFER, Some(buffer));
        gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, &bytes, glow::STATIC_DRAW);
        gl.enable_vertex_attrib_array(location);
        gl.vertex_attrib_pointer_f32(location, components as i32, glow::FLOAT, false, 0, 0);
    }
    Ok(())
}

/// Compiles one stage; a failure is GL's log as diagnostics located in that stage's text.
///
/// # Safety
/// `gl` is current on the calling thread.
unsafe fn compile(gl: &glow::Context, kind: u32, s: GlShader<'_>) -> Result<glow::Shader, Error> {
    // SAFETY: `gl` is current (the contract); the shader is made here, and on failure
    // deleted here, after its log was read; on success the caller records it.
    unsafe {
        let shader = gl.create_shader(kind).map_err(Error::Gl)?;
        gl.shader_source(shader, s.text);
        gl.compile_shader(shader);
        if gl.get_shader_compile_status(shader) {
            Ok(shader)
        } else {
            let log = gl.get_shader_info_log(shader);
            gl.delete_shader(shader);
            Err(Error::Shader(compile_log(s.file, s.text, &log)))
        }
    }
}

/// Links `program`; a failure is GL's log as a diagnostic on the pair.
///
/// # Safety
/// `gl` is current on the calling thread and `program` is its.
unsafe fn link(gl: &glow::Context, program: glow::Program, d: &GlDraw<'_>) -> Result<(), Error> {
    // SAFETY: `gl` is current and `program` is its (the contract).
    let linked = unsafe {
        gl.link_program(program);
        gl.get_program_link_status(program)
    };
    if linked {
        return Ok(());
    }
    // SAFETY: as above; the log is returned as an owned string.
    let log = unsafe { gl.get_program_info_log(program) };
    Err(Error::Shader(Diagnostics(vec![Diagnostic::error(
        d.fragment.file,
        format!(
            "GL cannot link {} with {}: {}",
            d.vertex.file,
            d.fragment.file,
            log.trim()
        ),
    )])))
}
