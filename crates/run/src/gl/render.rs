//! A scene drawn in GL with a vertex/fragment pair of source texts, into the same RGBA8 and
//! RGBA32F targets as the Vulkan runner's scene render.

use std::time::Instant;

use super::context::{Api, GlContext};
use super::draw::{draw, GlDraw, GlShader};
use crate::feed::Feed;
use crate::feed::Geometry;
use crate::image::Image;
use crate::scene::Scene;
use crate::vulkan::draw::{Format, Topology};
use crate::vulkan::render::{float_image, unorm_image};
use crate::{Error, RenderStats};

/// One GL render.
#[derive(Clone, Debug)]
pub struct GlFrame {
    /// The 8-bit image.
    pub unorm: Image<u8>,
    /// The float image (NaN and infinity survive in it).
    pub float: Image<f32>,
    /// `gpu_ms` from GL timer queries around the repeated draw where the context has them
    /// (llvmpipe's do not cover its rasterizer threads: see the README), `submit_ms` the wall
    /// time of the first UNORM draw through `glFinish` (as the Vulkan runner's single draw),
    /// `wall_ms` the whole call (context included).
    pub stats: RenderStats,
    /// The same draw repeated, through `glFinish`: the draw without Mesa's first-draw compile.
    pub again_ms: f64,
    /// The GL API the context offered.
    pub api: Api,
    /// GL's `GL_RENDERER`.
    pub renderer: String,
    /// GL's `GL_VERSION`.
    pub version: String,
}

/// Indexed triangles, or points for a geometry without indices.
pub fn topology(geometry: &Geometry) -> Topology {
    if geometry.mesh.indices.is_empty() {
        Topology::Points
    } else {
        Topology::Triangles
    }
}

/// The context both sources need: the newer of the two dialects.
pub fn api_for(vertex: &str, fragment: &str) -> Api {
    match (Api::for_source(vertex), Api::for_source(fragment)) {
        (Api::Gl, _) | (_, Api::Gl) => Api::Gl,
        (Api::Gles3, _) | (_, Api::Gles3) => Api::Gles3,
        _ => Api::Gles2,
    }
}

/// Draws `geometry` (indexed triangles, or points where it has no indices; depth-tested)
/// with the pair in a fresh context of the dialect the sources need, cleared to the scene's
/// background.
pub fn render(
    vertex: GlShader<'_>,
    fragment: GlShader<'_>,
    feed: &dyn Feed,
    strip_block_instance: bool,
    geometry: &Geometry,
    scene: &Scene,
) -> Result<GlFrame, Error> {
    let started = Instant::now();
    scene.check("scene")?;
    let ctx = GlContext::new(api_for(vertex.text, fragment.text))?;
    let clear = scene.background.map(|c| c as f32);
    let targets = [(Format::Rgba8Unorm, clear), (Format::Rgba32Float, clear)];
    let out = draw(
        &ctx,
        &GlDraw {
            vertex,
            fragment,
            feed,
            strip_block_instance,
            vertex_count: geometry.vertex_count(),
            indices: (!geometry.mesh.indices.is_empty()).then_some(&geometry.mesh.indices[..]),
            topology: topology(geometry),
            width: scene.width,
            height: scene.height,
            targets: &targets,
            depth: true,
        },
    )?;
    let (w, h) = (scene.width, scene.height);
    Ok(GlFrame {
        unorm: unorm_image(&out.targets[0], w, h),
        float: float_image(&out.targets[1], w, h),
        stats: RenderStats {
            gpu_ms: out.gpu_ms,
            submit_ms: out.first_ms,
            wall_ms: started.elapsed().as_secs_f64() * 1e3,
        },
        again_ms: out.again_ms,
        api: ctx.api,
        renderer: ctx.renderer.clone(),
        version: ctx.version.clone(),
    })
}
