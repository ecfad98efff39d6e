//! `halfway render --backend gl`: a canonical program drawn by GL itself, twice over:
//!
//! - the **original** legacy source (ESSL 1.00, no `#version`) as GL ES 2 compiles it;
//! - every **GLSL output** halfway writes for it (ES 3.00, ES 3.10, desktop 3.30, 4.50),
//!   as GL compiles those: the GLSL target's own proof;
//!
//! each against the f64 reference on identical inputs (shaded at the varyings lavapipe's
//! capture recorded: the same rasteriser on both sides) and against lavapipe's render of
//! halfway's SPIR-V, pixel for pixel.

use serde::Serialize;

use super::context::Api;
use super::draw::GlShader;
use super::render::{render, GlFrame};
use crate::accuracy::Measured;
use crate::compare::{self, Metrics};
use crate::feed::{Geometry, SceneFeed};
use crate::image::Image;
use crate::program::{program_name, CompiledProgram};
use crate::scene::mesh::scene_mesh;
use crate::scene::{Program, Scene};
use crate::{Error, RenderStats};
use halfway::GlslVersion;
use halfway::{Output, Target};

/// One GL draw of the program and how it compares.
#[derive(Clone, Debug, Serialize)]
pub struct GlRow {
    /// `original` or the GLSL output's dialect (`glsl es 3.00`, ...).
    pub source: String,
    /// The GL API the context offered.
    pub api: Api,
    /// Against the f64 reference on identical inputs (the pixels lavapipe's capture covered).
    pub vs_reference: Metrics,
    /// Against lavapipe's render of halfway's SPIR-V, every pixel.
    pub vs_lavapipe: Metrics,
    /// GL's draw timings.
    pub stats: RenderStats,
    /// The draw repeated (no first-draw compile), wall time through `glFinish`.
    pub again_ms: f64,
    #[serde(skip)]
    /// GL's image, for the heatmap.
    pub image: Image<u8>,
}

/// The GL side of a canonical render.
#[derive(Clone, Debug, Serialize)]
pub struct GlReport {
    /// GL's `GL_RENDERER`.
    pub renderer: String,
    /// GL's `GL_VERSION`.
    pub version: String,
    /// One row per canonical program drawn.
    pub rows: Vec<GlRow>,
}

/// The dialects of the GLSL back end, as rows name them.
pub const OUTPUTS: [(GlslVersion, &str); 4] = [
    (GlslVersion::Es300, "glsl es 3.00 output"),
    (GlslVersion::Es310, "glsl es 3.10 output"),
    (GlslVersion::Desktop330, "glsl 3.30 output"),
    (GlslVersion::Desktop450, "glsl 4.50 output"),
];

fn text(parsed: &halfway::Parsed, target: Target) -> Result<String, Error> {
    match halfway::write(parsed, target)? {
        Output::Text(t) => Ok(t),
        Output::SpirV(_) => Err(Error::Interface("the GLSL back end wrote SPIR-V".into())),
    }
}

/// Draws `program` (whose lavapipe render and reference `measured` holds) in GL: the
/// original legacy pair where the program has one (the HLSL program has none), then every
/// GLSL output.
pub fn measure(
    program: &CompiledProgram,
    model: Program,
    measured: &Measured,
    scene: &Scene,
) -> Result<GlReport, Error> {
    let geometry = Geometry::new(scene_mesh(scene));
    let feed = SceneFeed::new(scene, program.clip).with_geometry(&geometry);
    let lavapipe = measured.frame.unorm.to_unit();
    let row = |source: &str, frame: GlFrame| GlRow {
        source: source.to_owned(),
        api: frame.api,
        vs_reference: compare::compare_unorm8(
            &frame.unorm,
            &measured.reference,
            Some(&measured.covered),
        ),
        vs_lavapipe: compare::compare_unorm8(&frame.unorm, &lavapipe, None),
        stats: frame.stats,
        again_ms: frame.again_ms,
        image: frame.unorm,
    };
    let mut rows = Vec::new();
    let (mut renderer, mut version) = (String::new(), String::new());
    let original = halfway::shaders::PROGRAMS
        .iter()
        .find(|(n, _, _)| *n == program_name(model));
    if let Some((_, v, f)) = original {
        let find = |name: &str| {
            halfway::shaders::find(name)
                .map(|c| c.source())
                .ok_or_else(|| Error::Interface(format!("canonical shader {name} is missing")))
        };
        let (vs, fs) = (find(v)?, find(f)?);
        let (vt, ft) = (vs.text()?, fs.text()?);
        let frame = render(
            GlShader {
                file: &vs.name,
                text: vt,
            },
            GlShader {
                file: &fs.name,
                text: ft,
            },
            &feed,
            false,
            &geometry,
            scene,
        )?;
        renderer.clone_from(&frame.renderer);
        version.clone_from(&frame.version);
        rows.push(row("original", frame));
    }
    let feed = feed.with_glsl_aliases(&program.vertex.interface().attributes);
    for (dialect, name) in OUTPUTS {
        let vt = text(&program.vertex.parsed, Target::Glsl(dialect))?;
        let ft = text(&program.fragment.parsed, Target::Glsl(dialect))?;
        let (vfile, ffile) = (
            format!("{}.vert ({name})", program.name),
            format!("{}.frag ({name})", program.name),
        );
        let frame = render(
            GlShader {
                file: &vfile,
                text: &vt,
            },
            GlShader {
                file: &ffile,
                text: &ft,
            },
            &feed,
            true,
            &geometry,
            scene,
        )?;
        if renderer.is_empty() {
            renderer.clone_from(&frame.renderer);
            version.clone_from(&frame.version);
        }
        rows.push(row(name, frame));
    }
    Ok(GlReport {
        renderer,
        version,
        rows,
    })
}
