//! Probe mode: the program's unmodified fragment shader on chosen inputs.
//!
//! Each record is one point primitive on its own pixel of an RGBA32F target. A point's
//! fragments take the vertex's values as they are (there is nothing to interpolate), so the
//! fragment shader receives exactly the record, rounded to f32 as every varying is; degenerate,
//! grazing, huge and tiny inputs reach the real shader on the real driver.

use std::time::Instant;

use super::draw::{draw, Draw, Format, Shader, Topology};
use super::render::float_image;
use super::Gpu;
use crate::capture;
use crate::program::CompiledProgram;
use crate::reference::ShadingInputs;
use crate::scene::Scene;
use crate::uniforms::{self, Stream, VertexStream};
use crate::{Error, RenderStats};
use halfway::Stage;

/// The widest probe target; more records wrap to further rows.
const MAX_WIDTH: u32 = 1024;

/// The fragment shader's outputs, one per record, and what the draw cost.
#[derive(Clone, Debug)]
pub struct Probe {
    /// The shaded colour of each record, in order.
    pub colors: Vec<[f32; 4]>,
    /// The draw's timings.
    pub stats: RenderStats,
    /// Validation messages.
    pub messages: Vec<String>,
}

/// A record as the GPU receives it: each component rounded to f32. Compare the reference
/// on these, so that the comparison measures the shader and not the upload.
pub fn as_uploaded(record: &ShadingInputs) -> ShadingInputs {
    let r = |v: [f64; 3]| v.map(|x| x as f32 as f64);
    ShadingInputs {
        normal_interp: r(record.normal_interp),
        vert_pos: r(record.vert_pos),
    }
}

/// Runs `program`'s fragment shader once per record, with the scene's light and material.
pub fn probe(
    gpu: &mut Gpu,
    program: &CompiledProgram,
    records: &[ShadingInputs],
    scene: &Scene,
) -> Result<Probe, Error> {
    let started = Instant::now();
    if records.is_empty() {
        return Ok(Probe {
            colors: Vec::new(),
            stats: RenderStats::default(),
            messages: gpu.take_messages(),
        });
    }
    let n = u32::try_from(records.len())
        .map_err(|_| Error::Interface("too many probe records".into()))?;
    let width = n.min(MAX_WIDTH);
    let height = n.div_ceil(width);
    let varyings = &program.fragment.interface().varyings;
    let kinds = capture::varying_streams(varyings)?;
    let vertex = capture::compile(
        "halfway-probe.vert",
        &capture::probe_vertex_source(varyings, width, height)?,
        Stage::Vertex,
    )?;
    let streams: Vec<VertexStream> = varyings
        .iter()
        .zip(&kinds)
        .enumerate()
        .map(|(i, (v, kind))| {
            let take = |r: &ShadingInputs| match kind {
                Stream::Normal => r.normal_interp,
                Stream::Position => r.vert_pos,
            };
            let components = if v.ty == "vec4" { 4 } else { 3 };
            let data = records
                .iter()
                .flat_map(|r| {
                    let mut x: Vec<f32> = take(r).iter().map(|c| *c as f32).collect();
                    if components == 4 {
                        x.push(if *kind == Stream::Position { 1.0 } else { 0.0 });
                    }
                    x
                })
                .collect();
            if v.ty != "vec3" && v.ty != "vec4" {
                return Err(Error::Interface(format!(
                    "varying `{}` is {}; a probe record holds vec3s",
                    v.name, v.ty
                )));
            }
            Ok(VertexStream {
                location: i as u32,
                components,
                data,
            })
        })
        .collect::<Result<_, _>>()?;
    let blocks = uniforms::program_blocks(&[program.fragment.interface()])?;
    let buffers = uniforms::uniform_buffers(scene, &blocks, program.clip)?;
    let targets = [(Format::Rgba32Float, [0.0f32; 4])];
    let out = draw(
        gpu,
        &Draw {
            vertex: Shader::from(&vertex),
            fragment: Shader::from(&program.fragment),
            streams: &streams,
            vertex_count: n,
            indices: None,
            topology: Topology::Points,
            uniforms: &buffers,
            textures: &[],
            width,
            height,
            targets: &targets,
            depth: false,
        },
    )?;
    let image = float_image(&out.targets[0], width, height);
    Ok(Probe {
        colors: image.pixels[..records.len()].to_vec(),
        stats: RenderStats {
            gpu_ms: out.gpu_ms,
            submit_ms: out.submit_ms,
            wall_ms: started.elapsed().as_secs_f64() * 1e3,
        },
        messages: gpu.take_messages(),
    })
}
