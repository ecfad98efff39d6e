//! `halfway crosscheck`: any legacy shader pair (or a lone fragment shader on a full-screen
//! quad) drawn twice — by Mesa's GL from its *original source* (GL's compiler, GL's own
//! interface feeding it) and by lavapipe from halfway's translation (through each front end)
//! — and the two images compared with the metrics of `render --compare`. Both drivers share
//! llvmpipe's rasteriser and LLVM code generator, so the difference is what the translation
//! changed. This is the test of the lowering for shaders the f64 reference has no model of.
//!
//! Both sides are fed by the one feed ([`crate::feed`]) from the same scene, geometry and
//! feed file (`--feed`, shared with `render --vert/--frag`, `smoke` and `bench`).
//!
//! - [`quad`]: the vertex shader a lone fragment shader is drawn with.

pub mod quad;

use serde::Serialize;

use crate::compare::{self, Metrics, Stored};
use crate::feed::{FeedFile, Geometry, SceneFeed};
use crate::gl::{self, Api, GlShader};
use crate::image::Image;
use crate::program::CompiledProgram;
use crate::scene::mesh::scene_mesh;
use crate::scene::Scene;
use crate::uniforms::{self, ClipDepth};
use crate::vulkan::draw::{self as vk_draw, Draw, Format, Shader, TextureBinding};
use crate::vulkan::render::unorm_image;
use crate::vulkan::{Gpu, GpuOptions};
use crate::{Error, RenderStats};
use halfway::{Diagnostic, FrontOptions, Via};
use halfway::{Source, Stage};

/// What to cross-check.
#[derive(Clone, Debug)]
pub struct Request {
    /// The vertex shader; `None` draws `fragment` on the full-screen quad.
    pub vertex: Option<Source>,
    /// The fragment shader (legacy GLSL, which GL compiles as written).
    pub fragment: Source,
    /// Image size, background, and for a vertex shader the mesh, camera, light and material
    /// behind the canonical uniform names.
    pub scene: Scene,
    /// The feed file (`--feed`): uniform values and roles, attribute streams; its values win
    /// over the scene's, and it takes the place of `scene.feed`. It is checked against the program's interface before anything is
    /// drawn: a name the program does not have is an error at the file's key, not a value
    /// silently dropped.
    pub feed: FeedFile,
    /// Draw points (a 4 × 4 grid in clip space, `gl_PointSize` from the vertex shader; the
    /// full-screen quad's shader writes 16) instead of triangles.
    pub points: bool,
    /// The largest difference in 8-bit codes that still passes.
    pub tolerance_lsb: u32,
    /// The Vulkan device (default: lavapipe).
    pub device: Option<String>,
    /// Runs the Vulkan draws with the validation layer on.
    pub validation: bool,
}

/// One front end's translation drawn on lavapipe against GL's drawing of the original.
#[derive(Clone, Debug, Serialize)]
pub struct PathReport {
    /// `naga` or `glslang`.
    pub via: &'static str,
    /// The lavapipe image against GL's, every pixel (RGB).
    pub metrics: Metrics,
    /// The Vulkan draw's timings; `wall_ms` covers the translation too.
    pub stats: RenderStats,
    /// Validation-layer messages of the Vulkan draw.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub messages: Vec<String>,
    #[serde(skip)]
    /// The lavapipe image, for a heatmap against GL's.
    pub image: Image<u8>,
}

/// The outcome.
#[derive(Clone, Debug, Serialize)]
pub struct CrosscheckReport {
    /// The vertex shader's name (or the quad's).
    pub vertex: String,
    /// The fragment shader's name.
    pub fragment: String,
    /// GL's `GL_RENDERER`: which implementation the oracle was.
    pub gl_renderer: String,
    /// GL's `GL_VERSION`.
    pub gl_version: String,
    /// The GL API the context offered (ES 2 or ES 3).
    pub gl_api: Api,
    /// GL's draw timings.
    pub gl_stats: RenderStats,
    /// The Vulkan device the translation ran on.
    pub vulkan_device: String,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The tolerance the paths were held to.
    pub tolerance_lsb: u32,
    /// One entry per front end that translated the pair.
    pub paths: Vec<PathReport>,
    /// Every path within the tolerance, no NaN or Inf, no validation message.
    pub passed: bool,
    /// What the feed guessed or left at its initial value, and the feed file's warnings,
    /// located in the shaders or the file.
    pub notes: Vec<Diagnostic>,
    /// GL's image of the original.
    #[serde(skip)]
    pub gl_image: Image<u8>,
    /// The worst path's difference from GL's image (4 LSB full scale).
    #[serde(skip)]
    pub heatmap: Image<u8>,
}

/// The front ends this build has: naga's GLSL reader always, glslang with its feature.
pub fn front_ends() -> Vec<Via> {
    let mut v = vec![Via::Naga];
    if cfg!(feature = "glslang") {
        v.push(Via::Glslang);
    }
    v
}

fn via_name(via: Via) -> &'static str {
    match via {
        Via::Naga => "naga",
        Via::Glslang => "glslang",
    }
}

/// Draws the pair in GL and on lavapipe (once per front end) and compares.
pub fn crosscheck(request: &Request) -> Result<CrosscheckReport, Error> {
    let mut gpu = Gpu::new(&GpuOptions {
        device: request.device.clone(),
        validation: request.validation,
    })?;
    crosscheck_on(&mut gpu, request)
}

/// [`crosscheck`] on an open Vulkan device (`request.device` and `validation` are the
/// caller's business then): for callers that check many shaders.
pub fn crosscheck_on(gpu: &mut Gpu, request: &Request) -> Result<CrosscheckReport, Error> {
    let scene = &request.scene;
    scene.check("scene")?;
    let fragment = &request.fragment;
    let fragment_text = fragment.text()?;
    let (vertex, geometry) = match &request.vertex {
        Some(v) if request.points => (v.clone(), Geometry::point_grid(4)),
        Some(v) => (v.clone(), Geometry::new(scene_mesh(scene))),
        None => {
            let parsed = halfway::parse(fragment, &FrontOptions::new().stage(Stage::Fragment))?;
            let text = quad::vertex_source(
                &fragment.name,
                fragment_text,
                &parsed.interface().varyings,
                request.points,
            )?;
            let geometry = if request.points {
                Geometry::point_grid(4)
            } else {
                Geometry::full_screen_quad()
            };
            (Source::new(quad::NAME, text), geometry)
        }
    };
    let vertex_text = vertex.text()?;
    // Every translation first: the feed file is checked against the program's interface
    // before either side draws.
    let mut programs = Vec::new();
    for via in front_ends() {
        let started = std::time::Instant::now();
        let (v, f) = halfway::parse_pair(&vertex, fragment, &FrontOptions::new().via(via))?;
        let program = CompiledProgram::new(&fragment.name, v, f, ClipDepth::MinusOneToOne)?;
        programs.push((via, program, started.elapsed()));
    }
    let mut notes = Vec::new();
    if let Some((_, program, _)) = programs.first() {
        let blocks = uniforms::program_blocks(&program.interfaces())?;
        notes = request
            .feed
            .check(&blocks, &program.vertex.interface().attributes)?;
    }
    let scene = &Scene {
        feed: request.feed.clone(),
        ..scene.clone()
    };
    let feed = SceneFeed::new(scene, ClipDepth::MinusOneToOne)
        .with_geometry(&geometry)
        .with_sources(&[&vertex, fragment]);
    let frame = gl::render(
        GlShader {
            file: &vertex.name,
            text: vertex_text,
        },
        GlShader {
            file: &fragment.name,
            text: fragment_text,
        },
        &feed,
        false,
        &geometry,
        scene,
    )?;
    let truth = frame.unorm.to_unit();

    let clear = scene.background.map(|c| c as f32);
    let mut paths = Vec::new();
    for (via, program, translated) in programs {
        let path = draw_translation(
            gpu,
            request,
            &feed,
            &geometry,
            (via, &program),
            clear,
            &truth,
        )?;
        paths.push(PathReport {
            stats: RenderStats {
                wall_ms: path.stats.wall_ms + translated.as_secs_f64() * 1e3,
                ..path.stats
            },
            ..path
        });
    }
    let worst = paths
        .iter()
        .max_by_key(|p| p.metrics.max_lsb)
        .ok_or_else(|| Error::Interface("no front end drew anything".into()))?;
    let heatmap = compare::heatmap(Stored::Unorm8(&worst.image), &truth, None, 4);
    // Both sides draw 8-bit targets, which cannot hold a NaN or an Inf (`compare`'s module
    // documentation): the match is the codes and the validation layer's silence.
    let passed = paths
        .iter()
        .all(|p| p.metrics.max_lsb <= request.tolerance_lsb && p.messages.is_empty());
    Ok(CrosscheckReport {
        vertex: vertex.name.clone(),
        fragment: fragment.name.clone(),
        gl_renderer: frame.renderer.clone(),
        gl_version: frame.version.clone(),
        gl_api: frame.api,
        gl_stats: frame.stats,
        vulkan_device: gpu.name.clone(),
        width: scene.width,
        height: scene.height,
        tolerance_lsb: request.tolerance_lsb,
        paths,
        passed,
        notes: [notes, feed.notes()].concat(),
        gl_image: frame.unorm,
        heatmap,
    })
}

/// One translation drawn on lavapipe with the feed, against GL's image `truth`; its wall
/// time is the draw's.
fn draw_translation(
    gpu: &mut Gpu,
    request: &Request,
    feed: &SceneFeed<'_>,
    geometry: &Geometry,
    (via, program): (Via, &CompiledProgram),
    clear: [f32; 4],
    truth: &Image<f64>,
) -> Result<PathReport, Error> {
    let started = std::time::Instant::now();
    let scene = &request.scene;
    let textures = feed.textures(&program.interfaces())?;
    let bindings: Vec<TextureBinding<'_>> = textures
        .iter()
        .map(|(s, texture)| TextureBinding {
            set: s.set,
            texture_binding: s.texture_binding,
            sampler_binding: s.sampler_binding,
            texture,
        })
        .collect();
    let streams = feed.vertex_streams(&program.vertex.interface().attributes)?;
    let blocks = uniforms::program_blocks(&program.interfaces())?;
    let buffers = feed.uniform_buffers(&blocks)?;
    let out = vk_draw::draw(
        gpu,
        &Draw {
            vertex: Shader::from(&program.vertex),
            fragment: Shader::from(&program.fragment),
            streams: &streams,
            vertex_count: geometry.vertex_count(),
            indices: (!geometry.mesh.indices.is_empty()).then_some(&geometry.mesh.indices[..]),
            topology: gl::render::topology(geometry),
            uniforms: &buffers,
            textures: &bindings,
            width: scene.width,
            height: scene.height,
            targets: &[(Format::Rgba8Unorm, clear)],
            depth: true,
        },
    )?;
    let image = unorm_image(&out.targets[0], scene.width, scene.height);
    Ok(PathReport {
        via: via_name(via),
        metrics: compare::compare_unorm8(&image, truth, None),
        stats: RenderStats {
            gpu_ms: out.gpu_ms,
            submit_ms: out.submit_ms,
            wall_ms: started.elapsed().as_secs_f64() * 1e3,
        },
        messages: gpu.take_messages(),
        image,
    })
}

impl CrosscheckReport {
    /// The lines `halfway crosscheck` prints.
    pub fn summary(&self) -> String {
        let mut s = format!(
            "{} + {}, {}x{}: GL {} ({}, {}) vs {}\n",
            self.vertex,
            self.fragment,
            self.width,
            self.height,
            self.gl_api.name(),
            self.gl_renderer,
            self.gl_version,
            self.vulkan_device
        );
        for p in &self.paths {
            let m = &p.metrics;
            s += &format!(
                "via {}: {} pixels, {:.4}% within 1 LSB, {:.4}% exact, max {} LSB, PSNR {:.1} dB, NaN/Inf {} (8-bit targets){}\n",
                p.via,
                m.pixels_compared,
                100.0 * m.share_within_1_lsb,
                100.0 * m.share_exact,
                m.max_lsb,
                m.psnr_db,
                m.nan_inf(),
                if p.messages.is_empty() { String::new() } else { format!(", {} validation messages", p.messages.len()) }
            );
        }
        s += &format!(
            "{} (tolerance {} LSB)\n",
            if self.passed { "match" } else { "MISMATCH" },
            self.tolerance_lsb
        );
        s
    }
}
