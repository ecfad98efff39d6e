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
//! One file per step, in the order they run: `program` (compile, link, attributes bound and
//! fed), `uniforms` (every active uniform from the feed, the default block and uniform
//! blocks), `textures` (a sampler's texture on its unit), `targets` (a framebuffer per
//! target, the timed draws, the readback).
//!
//! Every GL call here assumes the same thing: this draw's context is current on the calling
//! thread, so that the names it passes are that context's objects. [`draw`] makes sure of it
//! on entry and again after each call into the [`Feed`] (`GlContext::ensure_current`); a
//! `GlContext` is neither `Send` nor `Sync`, so no other thread holds it meanwhile.

mod program;
mod targets;
mod textures;
mod uniforms;

use glow::HasContext;

use super::context::{Api, GlContext};
use crate::texture::{Texture, TextureKind};
use crate::uniforms::Value;
use crate::vulkan::draw::{Format, Topology};
use crate::Error;
use halfway::diagnostic::{Diagnostic, Diagnostics};

/// A shader as GL compiles it: its file name (for diagnostics) and its text.
#[derive(Clone, Copy, Debug)]
pub struct GlShader<'a> {
    /// The name diagnostics give (GL's log is located in it).
    pub file: &'a str,
    /// The source as GL compiles it.
    pub text: &'a str,
}

/// What the names in a program mean. GL reports the names; the feed answers with data.
pub trait Feed {
    /// Per-vertex data for attribute `name`, `components` f32 per vertex, or why there is
    /// none.
    fn attribute(&self, name: &str, components: u32) -> Result<Vec<f32>, String>;
    /// The value of uniform `name` as the source spells it (`lightPos`, `light.position`,
    /// `lights[1].color`; an array without its `[0]`).
    fn uniform(&self, name: &str) -> Option<Value>;
    /// The texture sampler uniform `name` of `kind` samples.
    fn texture(&self, name: &str, kind: TextureKind) -> Texture;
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

/// A located error about `name`, pointing at it in whichever shader declares it.
fn located(d: &GlDraw<'_>, name: &str, message: String) -> Error {
    let base = name.split(['[', '.']).next().unwrap_or(name);
    let found = [d.vertex, d.fragment]
        .into_iter()
        .find_map(|s| crate::locate::first_word(s.text, base).map(|span| (s, span)));
    let diag = match found {
        Some((s, span)) => Diagnostic::error(s.file, message).with_span(span),
        None => Diagnostic::error(d.fragment.file, message),
    };
    Error::Shader(Diagnostics(vec![diag]))
}

/// The GL objects of one draw, deleted on drop.
struct Objects<'g> {
    gl: &'g glow::Context,
    shaders: Vec<glow::Shader>,
    programs: Vec<glow::Program>,
    buffers: Vec<glow::Buffer>,
    renderbuffers: Vec<glow::Renderbuffer>,
    framebuffers: Vec<glow::Framebuffer>,
    queries: Vec<glow::Query>,
    textures: Vec<glow::Texture>,
}

impl<'g> Objects<'g> {
    fn new(gl: &'g glow::Context) -> Self {
        Objects {
            gl,
            shaders: Vec::new(),
            programs: Vec::new(),
            buffers: Vec::new(),
            renderbuffers: Vec::new(),
            framebuffers: Vec::new(),
            queries: Vec::new(),
            textures: Vec::new(),
        }
    }
}

impl Drop for Objects<'_> {
    fn drop(&mut self) {
        // SAFETY: every object was made by this draw on this context, which is current (the
        // draw's invariant) and finished with them (`glFinish` or an error came first); each
        // is deleted once. Deleting takes names, not memory: a name GL did not know would be
        // a GL error, nothing worse.
        unsafe {
            self.gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            self.shaders.iter().for_each(|o| self.gl.delete_shader(*o));
            self.programs
                .iter()
                .for_each(|o| self.gl.delete_program(*o));
            self.buffers.iter().for_each(|o| self.gl.delete_buffer(*o));
            self.renderbuffers
                .iter()
                .for_each(|o| self.gl.delete_renderbuffer(*o));
            self.framebuffers
                .iter()
                .for_each(|o| self.gl.delete_framebuffer(*o));
            self.queries.iter().for_each(|o| self.gl.delete_query(*o));
            self.textures
                .iter()
                .for_each(|o| self.gl.delete_texture(*o));
        }
    }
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
