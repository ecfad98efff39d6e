//! The draws themselves: per colour target a framebuffer object (with a depth renderbuffer
//! where asked), cleared and drawn, the first target's draw timed, and its pixels read back
//! top row first.

use std::time::Instant;

use glow::HasContext;

use super::objects::Objects;
use super::{GlDraw, GlOutput};
use crate::gl::context::GlContext;
use crate::vulkan::draw::{Format, Topology};
use crate::Error;

/// Draws `d` once per target (the first one twice, timed) and reads every target back.
///
/// # Safety
/// `ctx` is current on the calling thread, with the draw's program in use, its attributes
/// fed from buffers of `vertex_count` vertices, and (where `d` has indices) its index buffer
/// bound, every index below `vertex_count`.
pub(super) unsafe fn draw_targets(
    ctx: &GlContext,
    d: &GlDraw<'_>,
    o: &mut Objects<'_>,
) -> Result<GlOutput, Error> {
    let timer =
        ctx.has_extension("GL_EXT_disjoint_timer_query") || ctx.has_extension("GL_ARB_timer_query");
    let mut out = GlOutput {
        targets: Vec::new(),
        gpu_ms: None,
        first_ms: 0.0,
        again_ms: 0.0,
    };
    for (i, (format, clear)) in d.targets.iter().enumerate() {
        let (internal, ty, bpp) = match format {
            Format::Rgba8Unorm => (glow::RGBA8, glow::UNSIGNED_BYTE, 4),
            Format::Rgba32Float => (glow::RGBA32F, glow::FLOAT, 16),
            Format::Rgba8Srgb => {
                return Err(Error::Gl("the GL runner draws no sRGB targets".into()))
            }
        };
        // SAFETY: `ctx` is current (the contract) and `o` holds its objects.
        unsafe { framebuffer(ctx, d, o, *format, internal)? };
        // SAFETY: as above, with the program, attributes and indices the contract gives and
        // the complete framebuffer just bound.
        unsafe { draw_timed(ctx, d, o, *clear, i == 0, timer, &mut out)? };
        // SAFETY: as above; the draws finished (`glFinish`).
        let pixels = unsafe { read_back(&ctx.gl, d, *format, ty, bpp)? };
        out.targets.push(pixels);
    }
    Ok(out)
}

/// A framebuffer of one colour renderbuffer of `internal` format (and a depth one where
/// the draw has depth), bound and complete.
///
/// # Safety
/// `ctx` is current on the calling thread and `o` holds objects of it only.
unsafe fn framebuffer(
    ctx: &GlContext,
    d: &GlDraw<'_>,
    o: &mut Objects<'_>,
    format: Format,
    internal: u32,
) -> Result<(), Error> {
    let gl = &ctx.gl;
    let (w, h) = (d.width as i32, d.height as i32);
    // SAFETY: `gl` is current (the contract); each object is made here and recorded in `o`
    // before it is attached.
    let status = unsafe {
        let fb = gl.create_framebuffer().map_err(Error::Gl)?;
        o.framebuffers.push(fb);
        gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fb));
        let color = gl.create_renderbuffer().map_err(Error::Gl)?;
        o.renderbuffers.push(color);
        gl.bind_renderbuffer(glow::RENDERBUFFER, Some(color));
        gl.renderbuffer_storage(glow::RENDERBUFFER, internal, w, h);
        gl.framebuffer_renderbuffer(
            glow::FRAMEBUFFER,
            glow::COLOR_ATTACHMENT0,
            glow::RENDERBUFFER,
            Some(color),
        );
        if d.depth {
            let depth = gl.create_renderbuffer().map_err(Error::Gl)?;
            o.renderbuffers.push(depth);
            gl.bind_renderbuffer(glow::RENDERBUFFER, Some(depth));
            gl.renderbuffer_storage(glow::RENDERBUFFER, glow::DEPTH_COMPONENT32F, w, h);
            gl.framebuffer_renderbuffer(
                glow::FRAMEBUFFER,
                glow::DEPTH_ATTACHMENT,
                glow::RENDERBUFFER,
                Some(depth),
            );
        }
        gl.check_framebuffer_status(glow::FRAMEBUFFER)
    };
    if status != glow::FRAMEBUFFER_COMPLETE {
        return Err(Error::Gl(format!(
            "the {format:?} framebuffer is incomplete (status {status:#x}) on {}",
            ctx.version
        )));
    }
    Ok(())
}

/// Clears the bound framebuffer and draws into it. For the first target Mesa's
/// just-in-time compile is timed apart: one draw through `glFinish`, cleared, then the draw
/// again, timed by the host and (with `timer`) by a `GL_TIME_ELAPSED` query.
///
/// # Safety
/// As [`draw_targets`]'s, with a complete framebuffer bound.
unsafe fn draw_timed(
    ctx: &GlContext,
    d: &GlDraw<'_>,
    o: &mut Objects<'_>,
    clear: [f32; 4],
    first: bool,
    timer: bool,
    out: &mut GlOutput,
) -> Result<(), Error> {
    let gl = &ctx.gl;
    // SAFETY: state setting on the current context (the contract).
    unsafe {
        gl.viewport(0, 0, d.width as i32, d.height as i32);
        gl.clear_color(clear[0], clear[1], clear[2], clear[3]);
        gl.clear_depth_f32(1.0);
        gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
        if d.depth {
            gl.enable(glow::DEPTH_TEST);
            gl.depth_func(glow::LESS);
        } else {
            gl.disable(glow::DEPTH_TEST);
        }
    }
    let mode = match d.topology {
        Topology::Triangles => glow::TRIANGLES,
        Topology::Points => glow::POINTS,
    };
    // SAFETY: the contract: every enabled attribute reads from a bound buffer of
    // `vertex_count` vertices, and an indexed draw reads `indices.len()` u32 indices from
    // offset 0 of the bound index buffer, each below `vertex_count`.
    let draw_call = || unsafe {
        match d.indices {
            Some(idx) => gl.draw_elements(mode, idx.len() as i32, glow::UNSIGNED_INT, 0),
            None => gl.draw_arrays(mode, 0, d.vertex_count as i32),
        }
    };
    if first {
        // Mesa compiles the shaders' machine code at the first draw, not at link time: time
        // it, then draw again, so that both costs are known.
        let started = Instant::now();
        draw_call();
        // SAFETY: plain commands on the current context.
        unsafe { gl.finish() };
        out.first_ms = started.elapsed().as_secs_f64() * 1e3;
        // SAFETY: as above.
        unsafe { gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT) };
    }
    let query = if timer && first {
        // SAFETY: the query is made here and recorded in `o`; no other `TIME_ELAPSED` query
        // is active (each ends before the next begins).
        unsafe {
            let q = gl.create_query().map_err(Error::Gl)?;
            o.queries.push(q);
            gl.begin_query(glow::TIME_ELAPSED, q);
            Some(q)
        }
    } else {
        None
    };
    let started = Instant::now();
    draw_call();
    // SAFETY: ends the query begun above, if any; plain commands on the current context.
    unsafe {
        if query.is_some() {
            gl.end_query(glow::TIME_ELAPSED);
        }
        gl.finish();
    }
    if first {
        out.again_ms = started.elapsed().as_secs_f64() * 1e3;
        if let Some(q) = query {
            // SAFETY: the query has ended; reading its result waits for it.
            let ns = unsafe { gl.get_query_parameter_u64(q, glow::QUERY_RESULT) };
            out.gpu_ms = Some(ns as f64 * 1e-6);
        }
    }
    Ok(())
}

/// The bound framebuffer's pixels, top row first (GL's row 0 is the bottom one).
///
/// # Safety
/// `gl` is current on the calling thread, with a framebuffer of `d`'s size and `format`
/// bound.
unsafe fn read_back(
    gl: &glow::Context,
    d: &GlDraw<'_>,
    format: Format,
    ty: u32,
    bpp: usize,
) -> Result<Vec<u8>, Error> {
    let row = d.width as usize * bpp;
    let mut pixels = vec![0u8; row * d.height as usize];
    // SAFETY: GL writes width × height pixels of `bpp` bytes into `pixels`, which holds
    // exactly that many: rows of `row` bytes, a multiple of 4, so the default pack alignment
    // adds no padding; no pixel-pack buffer is bound (the runner binds none), so the slice
    // is written as memory, not taken as an offset.
    let error = unsafe {
        gl.read_pixels(
            0,
            0,
            d.width as i32,
            d.height as i32,
            glow::RGBA,
            ty,
            glow::PixelPackData::Slice(Some(&mut pixels)),
        );
        gl.get_error()
    };
    if error != glow::NO_ERROR {
        return Err(Error::Gl(format!(
            "GL error {error:#x} during the {format:?} draw"
        )));
    }
    Ok(pixels.chunks_exact(row).rev().flatten().copied().collect())
}
