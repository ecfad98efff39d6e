//! One offscreen GL draw from source text: compile and link the shaders as GL reads them,
//! feed every active attribute and uniform GL reports (by name, through GL's own interface:
//! `glGetActiveAttrib` / `glBindAttribLocation`, `glGetActiveUniform` / `glGetUniformLocation`,
//! for uniform blocks the offsets GL gives, and for each sampler the feed's texture on a unit
//! of its own), draw into a framebuffer object per colour
//! target, and read the pixels back top row first, like the Vulkan runner.
//!
//! Nothing here reads halfway's interface map: what a name means is the [`Feed`]'s business,
//! so that a GL draw is an independent check of the translation.
//!
//! One file per step, in the order they run (with `objects`, what a draw made, and `names`,
//! what GL reports of a name): `program` (compile, link, attributes bound and
//! fed), `uniforms` (every active uniform from the feed, the default block and uniform
//! blocks), `textures` (a sampler's texture on its unit), `targets` (a framebuffer per
//! target, the timed draws, the readback).
//!
//! Every GL call here assumes the same thing: this draw's context is current on the calling
//! thread, so that the names it passes are that context's objects. [`draw`] makes sure of it
//! on entry and again after each call into the [`Feed`] (`GlContext::ensure_current`); a
//! `GlContext` is neither `Send` nor `Sync`, so no other thread holds it meanwhile.

mod names;
mod objects;
mod program;
mod targets;
mod textures;
mod uniforms;

use glow::HasContext;

use super::context::{Api, GlContext};
use crate::feed::Feed;
use crate::vulkan::draw::{Format, Topology};
use crate::Error;
use objects::Objects;

/// A shader as GL compiles it: its file name (for diagnostics) and its text.
#[derive(Clone, Copy, Debug)]
pub struct GlShader<'a> {
    /// The name diagnostics give (GL's log is located in it).
    pub file: &'a str,
    /// The source as GL compiles it.
    pub text: &'a str,
}

/// Everything one draw needs.
pub struct GlDraw<'a> {
    /// The vertex shader.
    pub vertex: GlShader<'a>,
    /// The fragment shader.
    pub fragment: GlShader<'a>,
    /// The values for attributes and uniforms, by name.
    pub feed: &'a dyn Feed,
    /// Names as a uniform block reports them carry the block's instance first
    /// (`_group_0_binding_0_vs.lightPos` in naga's GLSL); `true` strips that first component
    /// before asking the feed.
    pub strip_block_instance: bool,
    /// Vertices to draw.
    pub vertex_count: u32,
    /// Indices into the vertex streams; `None` draws them in order.
    pub indices: Option<&'a [u32]>,
    /// Triangles or points.
    pub topology: Topology,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// Colour targets, one draw each, with their clear colours.
    pub targets: &'a [(Format, [f32; 4])],
    /// A depth buffer cleared to 1 with a LESS test, as the Vulkan runner's.
    pub depth: bool,
}

/// The targets' pixels, tightly packed rows, top row first (GL's bottom-left origin undone).
#[derive(Clone, Debug)]
pub struct GlOutput {
    /// The bytes of each render target, row 0 at the top (as the Vulkan runner's).
    pub targets: Vec<Vec<u8>>,
    /// GPU time of the first target's draw from `GL_TIME_ELAPSED` queries
    /// (EXT_disjoint_timer_query / ARB_timer_query), where the context has them.
    pub gpu_ms: Option<f64>,
    /// Host wall time of the first target's first draw through `glFinish`: what one draw of
    /// a fresh program costs, Mesa's just-in-time compile of its machine code included (the
    /// Vulkan runner's single draw is the same measure).
    pub first_ms: f64,
    /// The same draw again, through `glFinish`: the draw alone.
    pub again_ms: f64,
}

/// Compiles, links, feeds and draws `d`; one draw per target.
pub fn draw(ctx: &GlContext, d: &GlDraw<'_>) -> Result<GlOutput, Error> {
    ctx.ensure_current()?;
    if let Some(i) = d
        .indices
        .and_then(|idx| idx.iter().find(|&&i| i >= d.vertex_count))
    {
        // GL fetches attributes at the indices without a bounds check (no robust context).
        return Err(Error::Interface(format!(
            "index {i} names a vertex past the {} the draw feeds",
            d.vertex_count
        )));
    }
    let gl = &ctx.gl;
    let mut o = Objects::new(gl);
    // SAFETY: the context is current (made so above); the objects are made on it and
    // recorded in `o`, which outlives every use.
    let program = unsafe { program::program(ctx, d, &mut o)? };
    if ctx.api == Api::Gl {
        // GL ES 3 (Mesa's ES contexts are 3.2) filters across cube faces always, as Vulkan
        // does; desktop GL only on request.
        // SAFETY: a capability switch on the current context.
        unsafe { gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS) };
    }
    // SAFETY: the context is current (`program` leaves it so); `program` is its, linked and
    // in use.
    unsafe { uniforms::feed_uniforms(ctx, program, d, &mut o)? };
    if let Some(indices) = d.indices {
        let bytes: Vec<u8> = indices.iter().flat_map(|x| x.to_le_bytes()).collect();
        // SAFETY: the context is current; the buffer is made here and recorded in `o`, and
        // `glBufferData` copies `bytes` (its length given) before returning.
        unsafe {
            let buffer = gl.create_buffer().map_err(Error::Gl)?;
            o.buffers.push(buffer);
            gl.bind_buffer(glow::ELEMENT_ARRAY_BUFFER, Some(buffer));
            gl.buffer_data_u8_slice(glow::ELEMENT_ARRAY_BUFFER, &bytes, glow::STATIC_DRAW);
        }
    }
    // SAFETY: the context is current (`feed_uniforms` leaves it so), with the program in use,
    // the attributes fed and the index buffer bound, as `draw_targets` needs.
    unsafe { targets::draw_targets(ctx, d, &mut o) }
}
