//! The scene drawn with a program, and the capture pass that records what its fragment
//! stage receives.

use std::time::Instant;

use super::draw::{draw, Draw, Format, Shader, TextureBinding, Topology};
use super::Gpu;
use crate::capture;
use crate::feed::{Geometry, SceneFeed};
use crate::image::Image;
use crate::program::{CompiledProgram, CompiledStage};
use crate::scene::mesh::{scene_mesh, Mesh};
use crate::scene::Scene;
use crate::uniforms::{self, ClipDepth, UniformBuffer, VertexStream};
use crate::{Error, RenderStats};
use halfway::interface::Varying;
use halfway::Stage;

/// One render of the scene.
#[derive(Clone, Debug)]
pub struct Frame {
    /// The RGBA8 UNORM attachment: what a PNG shows.
    pub unorm: Image<u8>,
    /// The RGBA32F attachment: the fragment shader's output unclamped and unquantized.
    pub float: Image<f32>,
    /// The RGBA8 SRGB attachment, when asked for.
    pub srgb: Option<Image<u8>>,
    /// Timings of the UNORM pass (the one a user would draw), wall time of the whole call.
    pub stats: RenderStats,
    /// Validation messages raised during the call.
    pub messages: Vec<String>,
}

/// The vertex streams and uniform buffers of a scene draw with `vertex`, the uniforms laid
/// out for every interface in `interfaces`: the scene's feed ([`crate::feed`]), so that the
/// ash and wgpu runners, bench, stress and `smoke::Program` feed a program alike.
pub(crate) fn scene_inputs(
    vertex: &CompiledStage,
    interfaces: &[&halfway::InterfaceMap],
    scene: &Scene,
    clip: ClipDepth,
) -> Result<(Mesh, Vec<VertexStream>, Vec<UniformBuffer>), Error> {
    let geometry = Geometry::new(scene_mesh(scene));
    let feed = SceneFeed::new(scene, clip).with_geometry(&geometry);
    let streams = feed.vertex_streams(&vertex.interface().attributes)?;
    let blocks = uniforms::program_blocks(interfaces)?;
    let buffers = feed.uniform_buffers(&blocks)?;
    Ok((geometry.mesh, streams, buffers))
}

fn clear(scene: &Scene) -> [f32; 4] {
    scene.background.map(|c| c as f32)
}

/// Renders `scene` with `program` into RGBA8 UNORM and RGBA32F targets (and RGBA8 SRGB when
/// `srgb`).
///
/// One draw per target format: the fragment shader has one output, and a pipeline writes an
/// output to the attachment at the same location, so each format is its own draw of the same
/// pipeline state. Rasterization is deterministic, so the draws cover the same pixels.
pub fn render(
    gpu: &mut Gpu,
    program: &CompiledProgram,
    scene: &Scene,
    srgb: bool,
) -> Result<Frame, Error> {
    let started = Instant::now();
    scene.check("scene")?;
    let (mesh, streams, buffers) =
        scene_inputs(&program.vertex, &program.interfaces(), scene, program.clip)?;
    let textures = SceneFeed::new(scene, program.clip).textures(&program.interfaces())?;
    let bindings: Vec<TextureBinding<'_>> = textures
        .iter()
        .map(|(s, texture)| TextureBinding {
            set: s.set,
            texture_binding: s.texture_binding,
            sampler_binding: s.sampler_binding,
            texture,
        })
        .collect();
    let mut formats = vec![Format::Rgba8Unorm, Format::Rgba32Float];
    if srgb {
        formats.push(Format::Rgba8Srgb);
    }
    let mut outputs = Vec::new();
    let mut stats = RenderStats::default();
    for (i, format) in formats.iter().enumerate() {
        let targets = [(*format, clear(scene))];
        let out = draw(
            gpu,
            &Draw {
                vertex: Shader::from(&program.vertex),
                fragment: Shader::from(&program.fragment),
                streams: &streams,
                vertex_count: mesh.positions.len() as u32,
                indices: (!mesh.indices.is_empty()).then_some(&mesh.indices[..]),
                topology: if mesh.indices.is_empty() {
                    Topology::Points
                } else {
                    Topology::Triangles
                },
                uniforms: &buffers,
                textures: &bindings,
                width: scene.width,
                height: scene.height,
                targets: &targets,
                depth: true,
            },
        )?;
        if i == 0 {
            stats.gpu_ms = out.gpu_ms;
            stats.submit_ms = out.submit_ms;
        }
        outputs.extend(out.targets);
    }
    stats.wall_ms = started.elapsed().as_secs_f64() * 1e3;
    let (w, h) = (scene.width, scene.height);
    Ok(Frame {
        unorm: unorm_image(&outputs[0], w, h),
        float: float_image(&outputs[1], w, h),
        srgb: outputs.get(2).map(|b| unorm_image(b, w, h)),
        stats,
        messages: gpu.take_messages(),
    })
}

/// What one capture pass recorded.
#[derive(Clone, Debug)]
pub struct Capture {
    /// The varyings read, as the interface map names them.
    pub varyings: Vec<Varying>,
    /// Per varying: the values the fragment stage received (zero-padded to 4), per pixel.
    pub values: Vec<Image<f32>>,
    /// Per pixel: the triangle drawn there (its index in the index buffer / 3), or `None`
    /// for the background.
    pub primitive: Vec<Option<u32>>,
    /// The draw's timings.
    pub stats: RenderStats,
    /// Validation messages.
    pub messages: Vec<String>,
}

impl Capture {
    /// The capture of the varying whose name means `stream`.
    pub fn stream(&self, stream: uniforms::Stream) -> Option<&Image<f32>> {
        let i = self
            .varyings
            .iter()
            .position(|v| uniforms::stream_of(&v.name) == Some(stream))?;
        self.values.get(i)
    }
}

/// Draws `scene` with `vertex` and the capture fragment shader for `varyings` (the locations
/// a fragment shader reads, from its interface map). Uniforms are laid out for `vertex`'s
/// interface alone: the capture shader has none.
pub fn capture(
    gpu: &mut Gpu,
    vertex: &CompiledStage,
    varyings: &[Varying],
    scene: &Scene,
    clip: ClipDepth,
) -> Result<Capture, Error> {
    let started = Instant::now();
    scene.check("scene")?;
    if !gpu.primitive_id {
        return Err(Error::NoDevice(
            "the capture pass needs gl_PrimitiveID, and the device has no geometryShader feature"
                .into(),
        ));
    }
    let frag = capture::compile(
        "halfway-capture.frag",
        &capture::capture_fragment_source(varyings)?,
        Stage::Fragment,
    )?;
    let (mesh, streams, buffers) = scene_inputs(vertex, &[vertex.interface()], scene, clip)?;
    let mut targets: Vec<(Format, [f32; 4])> = varyings
        .iter()
        .map(|_| (Format::Rgba32Float, [0.0; 4]))
        .collect();
    targets.push((Format::Rgba32Float, [-1.0, 0.0, 0.0, 0.0]));
    let out = draw(
        gpu,
        &Draw {
            vertex: Shader::from(vertex),
            fragment: Shader::from(&frag),
            streams: &streams,
            vertex_count: mesh.positions.len() as u32,
            indices: Some(&mesh.indices),
            topology: Topology::Triangles,
            uniforms: &buffers,
            textures: &[],
            width: scene.width,
            height: scene.height,
            targets: &targets,
            depth: true,
        },
    )?;
    let (w, h) = (scene.width, scene.height);
    let mut images: Vec<Image<f32>> = out.targets.iter().map(|b| float_image(b, w, h)).collect();
    let prim_image = images.pop().unwrap_or_else(|| Image::new(w, h));
    let primitive = prim_image
        .pixels
        .iter()
        .map(|p| (p[0] >= 0.0).then_some(p[0] as u32))
        .collect();
    Ok(Capture {
        varyings: varyings.to_vec(),
        values: images,
        primitive,
        stats: RenderStats {
            gpu_ms: out.gpu_ms,
            submit_ms: out.submit_ms,
            wall_ms: started.elapsed().as_secs_f64() * 1e3,
        },
        messages: gpu.take_messages(),
    })
}

pub(crate) fn unorm_image(bytes: &[u8], width: u32, height: u32) -> Image<u8> {
    Image {
        width,
        height,
        pixels: bytes
            .chunks_exact(4)
            .map(|p| [p[0], p[1], p[2], p[3]])
            .collect(),
    }
}

pub(crate) fn float_image(bytes: &[u8], width: u32, height: u32) -> Image<f32> {
    let f = |b: &[u8]| f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
    Image {
        width,
        height,
        pixels: bytes
            .chunks_exact(16)
            .map(|p| [f(&p[0..4]), f(&p[4..8]), f(&p[8..12]), f(&p[12..16])])
            .collect(),
    }
}
