//! One offscreen draw, described by data: shaders, vertex streams, uniform buffers, colour
//! targets. The scene render, the varying capture and the probe are all this one function
//! with different descriptions, so that they share every Vulkan rule they must keep.
//!
//! A draw is made in the order Vulkan needs its parts, one file per part: `pipeline` (the
//! shader modules, later the timed pipeline), `desc` (set layouts, pipeline layout, the sets
//! written), `textures` (images, uploads, samplers), `targets` (colour and depth images,
//! render pass, framebuffer), `record` (vertex, index and readback buffers and the command
//! buffer), `batch` ([`Batch`]: submitted as often as asked).

mod batch;
mod desc;
mod pipeline;
mod record;
mod targets;
mod textures;

pub use batch::{Batch, Timing};

use ash::vk;

use super::buffers::Resources;
use super::Gpu;
use crate::texture::Texture;
use crate::uniforms::{UniformBuffer, VertexStream};
use crate::{vk_check, Error};
use batch::Prepared;

/// A colour target's format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// 8-bit UNORM: what a display shows.
    Rgba8Unorm,
    /// The framebuffer encodes linear → sRGB on store.
    Rgba8Srgb,
    /// 32-bit floats: the shader's values unquantized, for NaN/Inf checks and sub-code error.
    Rgba32Float,
}

impl Format {
    fn vk(self) -> vk::Format {
        match self {
            Format::Rgba8Unorm => vk::Format::R8G8B8A8_UNORM,
            Format::Rgba8Srgb => vk::Format::R8G8B8A8_SRGB,
            Format::Rgba32Float => vk::Format::R32G32B32A32_SFLOAT,
        }
    }

    /// Bytes of one pixel, for reading targets back.
    pub fn bytes_per_pixel(self) -> usize {
        match self {
            Format::Rgba8Unorm | Format::Rgba8Srgb => 4,
            Format::Rgba32Float => 16,
        }
    }
}

/// SPIR-V and the entry point to run.
#[derive(Clone, Copy, Debug)]
pub struct Shader<'a> {
    /// The module's words: valid SPIR-V, which Vulkan does not check (halfway's writer
    /// makes them after naga's validator; a [`CompiledStage`](crate::CompiledStage) holds them).
    pub spirv: &'a [u32],
    /// The entry point's name in the module.
    pub entry: &'a str,
}

impl<'a> From<&'a crate::program::CompiledStage> for Shader<'a> {
    fn from(stage: &'a crate::program::CompiledStage) -> Self {
        Shader {
            spirv: &stage.spirv,
            entry: &stage.entry,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
/// What the vertices make.
pub enum Topology {
    /// A triangle list.
    Triangles,
    /// One pixel per vertex; the vertex shader must write `PointSize`.
    Points,
}

/// A texture bound to a legacy sampler's split pair (README "The interface map"): the image
/// with its whole mip chain at `texture_binding`, a linear, mipmapped sampler (repeating for
/// 2-D, clamped to the edge for a cube, as the GL runner sets them) at `sampler_binding`.
#[derive(Clone, Copy, Debug)]
pub struct TextureBinding<'a> {
    /// Descriptor set of both halves.
    pub set: u32,
    /// Binding of the sampled image.
    pub texture_binding: u32,
    /// Binding of the sampler.
    pub sampler_binding: u32,
    /// The texels.
    pub texture: &'a Texture,
}

/// Everything one draw needs.
#[derive(Clone, Debug)]
pub struct Draw<'a> {
    /// The vertex stage.
    pub vertex: Shader<'a>,
    /// The fragment stage.
    pub fragment: Shader<'a>,
    /// One buffer per vertex attribute, at its location.
    pub streams: &'a [VertexStream],
    /// Vertices to draw.
    pub vertex_count: u32,
    /// Indices into the streams; `None` draws them in order.
    pub indices: Option<&'a [u32]>,
    /// Triangles or points.
    pub topology: Topology,
    /// The uniform buffers, each at its set and binding.
    pub uniforms: &'a [UniformBuffer],
    /// The textures of legacy samplers.
    pub textures: &'a [TextureBinding<'a>],
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// Colour targets at locations 0, 1, ... with their clear colours.
    pub targets: &'a [(Format, [f32; 4])],
    /// A D32 depth buffer, cleared to 1, LESS test.
    pub depth: bool,
}

/// The targets' pixels, tightly packed rows, top row first.
#[derive(Clone, Debug)]
pub struct DrawOutput {
    /// The bytes of each colour target, row 0 at the top.
    pub targets: Vec<Vec<u8>>,
    /// GPU time from timestamp queries, where the device has them.
    pub gpu_ms: Option<f64>,
    /// Host time of the submission and wait.
    pub submit_ms: f64,
}

/// Records, submits and reads back one draw; waits for it to finish.
pub fn draw(gpu: &mut Gpu, d: &Draw<'_>) -> Result<DrawOutput, Error> {
    let mut batch = prepare(gpu, std::slice::from_ref(d))?;
    let timing = batch.submit(0)?;
    Ok(DrawOutput {
        targets: batch.targets(0)?,
        gpu_ms: timing.gpu_ms,
        submit_ms: timing.submit_ms,
    })
}

/// Creates every resource and pipeline of `draws` and records their command buffers.
pub fn prepare<'g>(gpu: &'g mut Gpu, draws: &[Draw<'_>]) -> Result<Batch<'g>, Error> {
    let gpu: &'g Gpu = gpu;
    let draws = draws
        .iter()
        .map(|d| prepare_one(gpu, d))
        .collect::<Result<_, _>>()?;
    Ok(Batch { draws })
}

/// Refuses a description whose draw would read past what it hands over: a stream of other
/// than 1 to 4 floats per vertex, one shorter than the vertices the draw fetches (all of
/// `vertex_count`, or up to the largest index), or a texture whose levels do not hold what
/// its size says. The device is not asked for robustBufferAccess, so Vulkan would leave such
/// a fetch or copy undefined.
fn check_bounds(d: &Draw<'_>) -> Result<(), Error> {
    let vertices = match d.indices {
        Some(indices) => indices.iter().max().map_or(0, |&i| i as usize + 1),
        None => d.vertex_count as usize,
    };
    for s in d.streams {
        if !(1..=4).contains(&s.components) {
            return Err(Error::Interface(format!(
                "the vertex stream at location {} has {} floats per vertex; 1 to 4 can be fed",
                s.location, s.components
            )));
        }
        if s.data.len() < vertices * s.components as usize {
            return Err(Error::Interface(format!(
                "the vertex stream at location {} holds {} floats; the draw reads {vertices} vertices of {}",
                s.location,
                s.data.len(),
                s.components
            )));
        }
    }
    for t in d.textures {
        t.texture.check().map_err(Error::Interface)?;
    }
    Ok(())
}

/// Makes every object of one draw, in the order Vulkan needs them, and records its command
/// buffer.
fn prepare_one<'g>(gpu: &'g Gpu, d: &Draw<'_>) -> Result<Prepared<'g>, Error> {
    check_bounds(d)?;
    let mut r = Resources::new(gpu);
    let modules = pipeline::shader_modules(&mut r, d)?;
    let bindings = desc::bindings(&mut r, d)?;
    let targets = targets::targets(&mut r, d)?;
    let (pipeline, pipeline_ms) =
        pipeline::pipeline(&mut r, d, modules, bindings.layout, targets.render_pass)?;
    let buffers = record::buffers(&mut r, d)?;
    let (cmd, queries) = record::command_buffer(&mut r)?;
    let recording = record::Recording {
        cmd,
        uploads: &bindings.uploads,
        queries,
        render_pass: targets.render_pass,
        framebuffer: targets.framebuffer,
        pipeline,
        layout: bindings.layout,
        sets: &bindings.sets,
        images: &targets.images,
        buffers: &buffers,
    };
    // SAFETY: every handle in `recording` was made above on `gpu.device` for `d`, and `r`
    // holds them all beside the command buffer (a `Prepared` keeps both); `cmd` was just
    // allocated from a pool of its own.
    unsafe { record::record(&gpu.device, d, &recording)? };
    // SAFETY: a plain unsignalled fence on this device, tracked by `r`.
    let fence = vk_check("vkCreateFence", unsafe {
        gpu.device
            .create_fence(&vk::FenceCreateInfo::default(), None)
    })?;
    r.fences.push(fence);
    Ok(Prepared {
        r,
        cmd,
        fence,
        queries,
        readback: buffers.readback,
        submitted: false,
        pipeline_ms,
    })
}
