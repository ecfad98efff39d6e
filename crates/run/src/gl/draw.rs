//! One offscreen GL draw from source text: compile and link the shaders as GL reads them,
//! feed every active attribute and uniform GL reports (by name, through GL's own interface:
//! `glGetActiveAttrib` / `glBindAttribLocation`, `glGetActiveUniform` / `glGetUniformLocation`,
//! for uniform blocks the offsets GL gives, and for each sampler the feed's texture on a unit
//! of its own), draw into a framebuffer object per colour
//! target, and read the pixels back top row first, like the Vulkan runner.
//!
//! Nothing here reads halfway's interface map: what a name means is the [`Feed`]'s business,
//! so that a GL draw is an independent check of the translation.

use std::ops::Range;
use std::time::Instant;

use glow::HasContext;

use super::context::{Api, GlContext};
use super::log::compile_log;
use crate::texture::{Texture, TextureKind};
use crate::uniforms::Value;
use crate::vulkan::draw::{Format, Topology};
use crate::Error;
use halfway::{Diagnostic, Diagnostics};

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

/// A GL type as `glGetActive*` reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Float,
    Int,
    Uint,
    Bool,
    Sampler,
}

/// (kind, components per column, columns) of a GL type enum.
fn shape(ty: u32) -> Option<(Kind, u32, u32)> {
    Some(match ty {
        glow::FLOAT => (Kind::Float, 1, 1),
        glow::FLOAT_VEC2 => (Kind::Float, 2, 1),
        glow::FLOAT_VEC3 => (Kind::Float, 3, 1),
        glow::FLOAT_VEC4 => (Kind::Float, 4, 1),
        glow::INT => (Kind::Int, 1, 1),
        glow::INT_VEC2 => (Kind::Int, 2, 1),
        glow::INT_VEC3 => (Kind::Int, 3, 1),
        glow::INT_VEC4 => (Kind::Int, 4, 1),
        glow::UNSIGNED_INT => (Kind::Uint, 1, 1),
        glow::UNSIGNED_INT_VEC2 => (Kind::Uint, 2, 1),
        glow::UNSIGNED_INT_VEC3 => (Kind::Uint, 3, 1),
        glow::UNSIGNED_INT_VEC4 => (Kind::Uint, 4, 1),
        glow::BOOL => (Kind::Bool, 1, 1),
        glow::BOOL_VEC2 => (Kind::Bool, 2, 1),
        glow::BOOL_VEC3 => (Kind::Bool, 3, 1),
        glow::BOOL_VEC4 => (Kind::Bool, 4, 1),
        glow::FLOAT_MAT2 => (Kind::Float, 2, 2),
        glow::FLOAT_MAT3 => (Kind::Float, 3, 3),
        glow::FLOAT_MAT4 => (Kind::Float, 4, 4),
        glow::SAMPLER_2D | glow::SAMPLER_CUBE => (Kind::Sampler, 1, 1),
        _ => return None,
    })
}

/// The byte range of the first whole-word `name` in `text` outside comments: where a
/// located error about an attribute or uniform points (its declaration comes first).
pub fn locate(text: &str, name: &str) -> Option<Range<usize>> {
    let bytes = text.as_bytes();
    let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let mut i = 0;
    while i < bytes.len() {
        if text[i..].starts_with("//") {
            i += text[i..].find('\n').unwrap_or(text.len() - i);
        } else if text[i..].starts_with("/*") {
            i += text[i..].find("*/").map_or(text.len() - i, |e| e + 2);
        } else if text[i..].starts_with(name)
            && (i == 0 || !word(bytes[i - 1]))
            && bytes.get(i + name.len()).is_none_or(|b| !word(*b))
        {
            return Some(i..i + name.len());
        } else {
            i += text[i..].chars().next().map_or(1, char::len_utf8);
        }
    }
    None
}

/// A located error about `name`, pointing at it in whichever shader declares it.
fn located(d: &GlDraw<'_>, name: &str, message: String) -> Error {
    let base = name.split(['[', '.']).next().unwrap_or(name);
    let found = [d.vertex, d.fragment]
        .into_iter()
        .find_map(|s| locate(s.text, base).map(|span| (s, span)));
    let diag = match found {
        Some((s, span)) => Diagnostic::error(s.file, message).with_span(span),
        None => Diagnostic::error(d.fragment.file, message),
    };
    Error::Shader(Diagnostics(vec![diag]))
}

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

/// Compiles one stage; a failure is GL's log as diagnostics located in that stage's text.
unsafe fn compile(gl: &glow::Context, kind: u32, s: GlShader<'_>) -> Result<glow::Shader, Error> {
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

unsafe fn link(gl: &glow::Context, program: glow::Program, d: &GlDraw<'_>) -> Result<(), Error> {
    gl.link_program(program);
    if gl.get_program_link_status(program) {
        Ok(())
    } else {
        let log = gl.get_program_info_log(program);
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

impl Drop for Objects<'_> {
    fn drop(&mut self) {
        // SAFETY: every object was created on this context, which is still current.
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
    let gl = &ctx.gl;
    let mut o = Objects {
        gl,
        shaders: Vec::new(),
        programs: Vec::new(),
        buffers: Vec::new(),
        renderbuffers: Vec::new(),
        framebuffers: Vec::new(),
        queries: Vec::new(),
        textures: Vec::new(),
    };
    // SAFETY: the context is current on this thread (GlContext is not Send); every object
    // used is created here and outlives its uses; slices passed to GL hold the sizes given.
    unsafe {
        let vs = compile(gl, glow::VERTEX_SHADER, d.vertex)?;
        o.shaders.push(vs);
        let fs = compile(gl, glow::FRAGMENT_SHADER, d.fragment)?;
        o.shaders.push(fs);
        let program = gl.create_program().map_err(Error::Gl)?;
        o.programs.push(program);
        gl.attach_shader(program, vs);
        gl.attach_shader(program, fs);
        link(gl, program, d)?;

        // Attributes: GL names them; bind each to a location of our choosing and relink.
        let attributes: Vec<glow::ActiveAttribute> = (0..gl.get_active_attributes(program))
            .filter_map(|i| gl.get_active_attribute(program, i))
            .filter(|a| !a.name.starts_with("gl_"))
            .collect();
        for (i, a) in attributes.iter().enumerate() {
            gl.bind_attrib_location(program, i as u32, &a.name);
        }
        link(gl, program, d)?;
        gl.use_program(Some(program));
        for a in &attributes {
            let components = match shape(a.atype) {
                Some((Kind::Float, n, 1)) if a.size == 1 => n,
                _ => {
                    return Err(located(
                        d,
                        &a.name,
                        format!(
                            "attribute `{}`: only float and vecN attributes can be fed",
                            a.name
                        ),
                    ))
                }
            };
            let data = d.feed.attribute(&a.name, components).map_err(|why| {
                located(
                    d,
                    &a.name,
                    format!("cannot feed attribute `{}`: {why}", a.name),
                )
            })?;
            if data.len() != (components * d.vertex_count) as usize {
                return Err(Error::Interface(format!(
                    "attribute `{}`: {} numbers for {} vertices of {components}",
                    a.name,
                    data.len(),
                    d.vertex_count
                )));
            }
            let location = gl
                .get_attrib_location(program, &a.name)
                .ok_or_else(|| Error::Gl(format!("attribute `{}` has no location", a.name)))?;
            let buffer = gl.create_buffer().map_err(Error::Gl)?;
            o.buffers.push(buffer);
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(buffer));
            let bytes: Vec<u8> = data.iter().flat_map(|x| x.to_le_bytes()).collect();
            gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, &bytes, glow::STATIC_DRAW);
            gl.enable_vertex_attrib_array(location);
            gl.vertex_attrib_pointer_f32(location, components as i32, glow::FLOAT, false, 0, 0);
        }

        if ctx.api == Api::Gl {
            // GL ES 3 (Mesa's ES contexts are 3.2) filters across cube faces always, as Vulkan
            // does; desktop GL only on request.
            gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS);
        }
        feed_uniforms(gl, program, d, &mut o)?;

        if let Some(indices) = d.indices {
            let buffer = gl.create_buffer().map_err(Error::Gl)?;
            o.buffers.push(buffer);
            gl.bind_buffer(glow::ELEMENT_ARRAY_BUFFER, Some(buffer));
            let bytes: Vec<u8> = indices.iter().flat_map(|x| x.to_le_bytes()).collect();
            gl.buffer_data_u8_slice(glow::ELEMENT_ARRAY_BUFFER, &bytes, glow::STATIC_DRAW);
        }

        let timer = ctx.has_extension("GL_EXT_disjoint_timer_query")
            || ctx.has_extension("GL_ARB_timer_query");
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
            let fb = gl.create_framebuffer().map_err(Error::Gl)?;
            o.framebuffers.push(fb);
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fb));
            let color = gl.create_renderbuffer().map_err(Error::Gl)?;
            o.renderbuffers.push(color);
            gl.bind_renderbuffer(glow::RENDERBUFFER, Some(color));
            let (w, h) = (d.width as i32, d.height as i32);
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
            let status = gl.check_framebuffer_status(glow::FRAMEBUFFER);
            if status != glow::FRAMEBUFFER_COMPLETE {
                return Err(Error::Gl(format!(
                    "the {format:?} framebuffer is incomplete (status {status:#x}) on {}",
                    ctx.version
                )));
            }
            gl.viewport(0, 0, w, h);
            gl.clear_color(clear[0], clear[1], clear[2], clear[3]);
            gl.clear_depth_f32(1.0);
            gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
            if d.depth {
                gl.enable(glow::DEPTH_TEST);
                gl.depth_func(glow::LESS);
            } else {
                gl.disable(glow::DEPTH_TEST);
            }
            let mode = match d.topology {
                Topology::Triangles => glow::TRIANGLES,
                Topology::Points => glow::POINTS,
            };
            let draw_call = || match d.indices {
                Some(idx) => gl.draw_elements(mode, idx.len() as i32, glow::UNSIGNED_INT, 0),
                None => gl.draw_arrays(mode, 0, d.vertex_count as i32),
            };
            if i == 0 {
                // Mesa compiles the shaders' machine code at the first draw, not at link
                // time: time it, then draw again, so that both costs are known.
                let first = Instant::now();
                draw_call();
                gl.finish();
                out.first_ms = first.elapsed().as_secs_f64() * 1e3;
                gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
            }
            let query = if timer && i == 0 {
                let q = gl.create_query().map_err(Error::Gl)?;
                o.queries.push(q);
                gl.begin_query(glow::TIME_ELAPSED, q);
                Some(q)
            } else {
                None
            };
            let started = Instant::now();
            draw_call();
            if query.is_some() {
                gl.end_query(glow::TIME_ELAPSED);
            }
            gl.finish();
            if i == 0 {
                out.again_ms = started.elapsed().as_secs_f64() * 1e3;
                if let Some(q) = query {
                    let ns = gl.get_query_parameter_u64(q, glow::QUERY_RESULT);
                    out.gpu_ms = Some(ns as f64 * 1e-6);
                }
            }
            let row = d.width as usize * bpp;
            let mut pixels = vec![0u8; row * d.height as usize];
            gl.read_pixels(
                0,
                0,
                w,
                h,
                glow::RGBA,
                ty,
                glow::PixelPackData::Slice(Some(&mut pixels)),
            );
            let error = gl.get_error();
            if error != glow::NO_ERROR {
                return Err(Error::Gl(format!(
                    "GL error {error:#x} during the {format:?} draw"
                )));
            }
            // GL's row 0 is the bottom row; the runners' images start at the top.
            let flipped: Vec<u8> = pixels.chunks_exact(row).rev().flatten().copied().collect();
            out.targets.push(flipped);
        }
        Ok(out)
    }
}

/// Sets every active uniform from the feed: the default block through `glUniform*`, uniform
/// blocks through a buffer laid out at the offsets and strides GL reports.
unsafe fn feed_uniforms(
    gl: &glow::Context,
    program: glow::Program,
    d: &GlDraw<'_>,
    o: &mut Objects<'_>,
) -> Result<(), Error> {
    let count = gl.get_active_uniforms(program);
    let all: Vec<u32> = (0..count).collect();
    let param = |p| gl.get_active_uniforms_parameter(program, &all, p);
    let (block, offset, array_stride, matrix_stride) = (
        param(glow::UNIFORM_BLOCK_INDEX),
        param(glow::UNIFORM_OFFSET),
        param(glow::UNIFORM_ARRAY_STRIDE),
        param(glow::UNIFORM_MATRIX_STRIDE),
    );
    let blocks = gl.get_program_parameter_i32(program, glow::ACTIVE_UNIFORM_BLOCKS) as u32;
    let mut units = 0u32;
    let mut block_bytes: Vec<Vec<u8>> = (0..blocks)
        .map(|b| {
            let size = gl.get_active_uniform_block_parameter_i32(
                program,
                b,
                glow::UNIFORM_BLOCK_DATA_SIZE,
            );
            vec![0u8; size.max(0) as usize]
        })
        .collect();
    for i in 0..count {
        let Some(u) = gl.get_active_uniform(program, i) else {
            continue;
        };
        if u.name.starts_with("gl_") {
            continue;
        }
        let in_block = block[i as usize] >= 0;
        let mut name = u.name.strip_suffix("[0]").unwrap_or(&u.name).to_owned();
        if in_block && d.strip_block_instance {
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
        if kind == Kind::Sampler {
            let texture_kind = if u.utype == glow::SAMPLER_CUBE {
                TextureKind::Cube
            } else {
                TextureKind::TwoD
            };
            if u.size != 1 {
                return Err(located(
                    d,
                    &name,
                    format!("uniform `{name}`: the GL runner binds no arrays of samplers"),
                ));
            }
            bind_texture(gl, o, units, &d.feed.texture(&name, texture_kind))?;
            gl.uniform_1_i32(
                gl.get_uniform_location(program, &u.name).as_ref(),
                units as i32,
            );
            units += 1;
            continue;
        }
        let per = (components * columns) as usize;
        let want = per * u.size as usize;
        let value = d.feed.uniform(&name).ok_or_else(|| {
            located(d, &name, format!("uniform `{name}` has no value: give it one in the uniforms file, or use a canonical name"))
        })?;
        let values = numbers(&value, components, columns, want).ok_or_else(|| {
            located(
                d,
                &name,
                format!("uniform `{name}` needs {want} numbers; the value given does not fit"),
            )
        })?;
        if in_block {
            let bytes = &mut block_bytes[block[i as usize] as usize];
            let base = offset[i as usize] as usize;
            let (astride, mstride) = (
                array_stride[i as usize] as usize,
                matrix_stride[i as usize] as usize,
            );
            for (e, element) in values.chunks(per).enumerate() {
                for (c, column) in element.chunks(components as usize).enumerate() {
                    for (r, x) in column.iter().enumerate() {
                        let at = base + e * astride + c * mstride + 4 * r;
                        let word = match kind {
                            Kind::Float => (*x as f32).to_le_bytes(),
                            Kind::Int => (*x as i32).to_le_bytes(),
                            Kind::Uint | Kind::Bool | Kind::Sampler => (*x as u32).to_le_bytes(),
                        };
                        let slot = bytes.get_mut(at..at + 4).ok_or_else(|| {
                            Error::Gl(format!("uniform `{name}` lies outside its block"))
                        })?;
                        slot.copy_from_slice(&word);
                    }
                }
            }
            continue;
        }
        let location = gl.get_uniform_location(program, &u.name);
        let loc = location.as_ref();
        let f: Vec<f32> = values.iter().map(|x| *x as f32).collect();
        let n: Vec<i32> = values.iter().map(|x| *x as i32).collect();
        match (kind, components, columns) {
            (Kind::Float, 1, 1) => gl.uniform_1_f32_slice(loc, &f),
            (Kind::Float, 2, 1) => gl.uniform_2_f32_slice(loc, &f),
            (Kind::Float, 3, 1) => gl.uniform_3_f32_slice(loc, &f),
            (Kind::Float, 4, 1) => gl.uniform_4_f32_slice(loc, &f),
            (Kind::Float, 2, 2) => gl.uniform_matrix_2_f32_slice(loc, false, &f),
            (Kind::Float, 3, 3) => gl.uniform_matrix_3_f32_slice(loc, false, &f),
            (Kind::Float, 4, 4) => gl.uniform_matrix_4_f32_slice(loc, false, &f),
            (Kind::Uint, c, 1) => {
                let u: Vec<u32> = values.iter().map(|x| *x as u32).collect();
                match c {
                    1 => gl.uniform_1_u32_slice(loc, &u),
                    2 => gl.uniform_2_u32_slice(loc, &u),
                    3 => gl.uniform_3_u32_slice(loc, &u),
                    _ => gl.uniform_4_u32_slice(loc, &u),
                }
            }
            (_, 1, 1) => gl.uniform_1_i32_slice(loc, &n),
            (_, 2, 1) => gl.uniform_2_i32_slice(loc, &n),
            (_, 3, 1) => gl.uniform_3_i32_slice(loc, &n),
            (_, _, 1) => gl.uniform_4_i32_slice(loc, &n),
            _ => return Err(Error::Gl(format!("uniform `{name}`: unexpected shape"))),
        }
    }
    for (b, bytes) in block_bytes.iter().enumerate() {
        let buffer = gl.create_buffer().map_err(Error::Gl)?;
        o.buffers.push(buffer);
        gl.bind_buffer(glow::UNIFORM_BUFFER, Some(buffer));
        gl.buffer_data_u8_slice(glow::UNIFORM_BUFFER, bytes, glow::STATIC_DRAW);
        gl.bind_buffer_base(glow::UNIFORM_BUFFER, b as u32, Some(buffer));
        gl.uniform_block_binding(program, b as u32, b as u32);
    }
    Ok(())
}

/// Uploads `texture` with its mip chain into a new texture object on `unit`: linear and
/// mipmapped, repeating for 2-D (GL's default) and clamped to the edge for a cube: the same
/// sampling the Vulkan runner sets up.
unsafe fn bind_texture(
    gl: &glow::Context,
    o: &mut Objects<'_>,
    unit: u32,
    texture: &Texture,
) -> Result<(), Error> {
    let object = gl.create_texture().map_err(Error::Gl)?;
    o.textures.push(object);
    let (target, wrap) = match texture.kind {
        TextureKind::TwoD => (glow::TEXTURE_2D, glow::REPEAT),
        TextureKind::Cube => (glow::TEXTURE_CUBE_MAP, glow::CLAMP_TO_EDGE),
    };
    gl.active_texture(glow::TEXTURE0 + unit);
    gl.bind_texture(target, Some(object));
    gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
    for (level, faces) in texture.levels.iter().enumerate() {
        let size = texture.level_size(level as u32) as i32;
        for (face, pixels) in faces.iter().enumerate() {
            let image = match texture.kind {
                TextureKind::TwoD => glow::TEXTURE_2D,
                TextureKind::Cube => glow::TEXTURE_CUBE_MAP_POSITIVE_X + face as u32,
            };
            // Unsized RGBA: what GL ES 2.0 accepts; ES 3 and desktop GL make it RGBA8.
            gl.tex_image_2d(
                image,
                level as i32,
                glow::RGBA as i32,
                size,
                size,
                0,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelUnpackData::Slice(Some(pixels)),
            );
        }
    }
    let linear = glow::LINEAR as i32;
    gl.tex_parameter_i32(
        target,
        glow::TEXTURE_MIN_FILTER,
        glow::LINEAR_MIPMAP_LINEAR as i32,
    );
    gl.tex_parameter_i32(target, glow::TEXTURE_MAG_FILTER, linear);
    gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_S, wrap as i32);
    gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_T, wrap as i32);
    let error = gl.get_error();
    if error != glow::NO_ERROR {
        return Err(Error::Gl(format!(
            "GL error {error:#x} uploading a {:?} texture",
            texture.kind
        )));
    }
    Ok(())
}
