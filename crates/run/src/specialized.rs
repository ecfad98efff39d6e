//! A program specialised to its scene: the scene's values for the uniforms it fixes (every
//! uniform it sets, less its `dynamic` list, plus its `[constants]` table) through
//! [`halfway::specialize`](mod@halfway::specialize), and the pair compiled for the runners like any other.
//!
//! This lives with the runners because the meaning of a uniform's name (which scene value
//! `lightPos` stands for) is [`super::uniforms::value`]'s.

use std::collections::HashSet;

use crate::scene::{Encoding, Scene};
use halfway::specialize::{self, Constant, Origin, Specialization, SpecializationReport};
use halfway::value::Scalar;
use halfway::{Diagnostic, Diagnostics};
use halfway::{Parsed, Via};

use super::program::{canonical_pair, program_name, CompiledProgram};
use super::uniforms::{self, ClipDepth, Value};
use super::Error;

/// The values `scene` fixes for `stages`. `scene_file` names the scene in diagnostics (the
/// spans of `dynamic` and `[constants]` point into it).
pub fn specialization(
    scene: &Scene,
    scene_file: &str,
    stages: &[&Parsed],
    clip: ClipDepth,
) -> Result<Specialization, Diagnostics> {
    let mut dynamic = HashSet::new();
    for name in &scene.dynamic {
        if !stages
            .iter()
            .any(|p| p.interface().uniform(name.get_ref()).is_some())
        {
            return Err(Diagnostic::error(
                scene_file,
                format!(
                    "`dynamic` names `{}`, which is no uniform of the shaders",
                    name.get_ref()
                ),
            )
            .with_span(name.span())
            .with_note(format!(
                "their uniforms: {}",
                uniform_names(stages).join(", ")
            ))
            .into());
        }
        dynamic.insert(name.get_ref().clone());
    }
    let mut constants: Vec<Constant> = specialize::table::constants(scene_file, &scene.constants)?;
    let mut seen: HashSet<String> = constants.iter().map(|c| c.name.clone()).collect();
    for parsed in stages {
        for block in &parsed.interface().uniform_blocks {
            for member in &block.members {
                if dynamic.contains(&member.name) || !seen.insert(member.name.clone()) {
                    continue;
                }
                let srgb_gamma = scene.encoding == Encoding::Srgb && member.name == "screenGamma";
                let value = if srgb_gamma {
                    // The SRGB attachment encodes: the shader's gamma `pow` goes.
                    Some(Value::Floats(vec![1.0]))
                } else {
                    uniforms::value(scene, &member.name, clip)
                };
                let Some(value) = value else {
                    continue;
                };
                let Some(components) = components(parsed, &member.name, value) else {
                    continue;
                };
                constants.push(Constant {
                    name: member.name.clone(),
                    value: components,
                    origin: Some(Origin {
                        file: scene_file.to_owned(),
                        span: None,
                    }),
                });
            }
        }
    }
    Ok(Specialization { constants })
}

fn uniform_names(stages: &[&Parsed]) -> Vec<String> {
    let mut names: Vec<String> = stages
        .iter()
        .flat_map(|p| p.interface().uniform_blocks.iter())
        .flat_map(|b| b.members.iter().map(|m| m.name.clone()))
        .collect();
    names.sort();
    names.dedup();
    names
}

/// A scene value as the member's components (a matrix cut to the member's columns and rows).
fn components(parsed: &Parsed, name: &str, value: Value) -> Option<Vec<Scalar>> {
    let floats = |v: Vec<f64>| v.into_iter().map(Scalar::Float).collect();
    match value {
        Value::Floats(v) => Some(floats(v)),
        Value::Int(i) => Some(vec![Scalar::Int(i.into())]),
        Value::Matrix(m) => {
            let (_, member) = parsed.interface().uniform(name)?;
            let (columns, rows) = crate::uniforms::matrix_shape(&member.ty)?;
            Some(floats(
                m.iter()
                    .take(columns as usize)
                    .flat_map(|c| c.iter().take(rows as usize).copied())
                    .collect(),
            ))
        }
    }
}

/// The scene's canonical program, generic and specialised to the scene, compiled for the
/// runners, with what the specialisation did to each stage.
pub struct Pair {
    /// The program as written.
    pub generic: CompiledProgram,
    /// The program specialised to the scene.
    pub specialized: CompiledProgram,
    /// What the pass did to each stage (vertex, fragment).
    pub reports: [SpecializationReport; 2],
}

/// Compiles the scene's program twice: as written, and specialised to `scene`.
pub fn program(scene: &Scene, scene_file: &str, via: Via) -> Result<Pair, Error> {
    program_with(scene, scene_file, via, &[])
}

/// [`program`] for a variant: the canonical shaders with the variant's `defines`
/// (`halfway::variant`), then specialised to `scene`.
pub fn program_with(
    scene: &Scene,
    scene_file: &str,
    via: Via,
    defines: &[(String, String)],
) -> Result<Pair, Error> {
    let (vert, frag, clip) = canonical_pair(scene.program, via, defines)?;
    let spec = specialization(scene, scene_file, &[&vert, &frag], clip)?;
    let ((sv, rv), (sf, rf)) = specialize::specialize_pair_reported(&vert, &frag, &spec)?;
    let name = program_name(scene.program);
    Ok(Pair {
        specialized: CompiledProgram::new(name, sv, sf, clip)?,
        generic: CompiledProgram::new(name, vert, frag, clip)?,
        reports: [rv, rf],
    })
}

/// How far the specialised frame is from the generic one, pixel for pixel.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Difference {
    /// Pixels compared: those of the mask (a frame's background is the clear colour in both,
    /// so counting it would dilute every share).
    pub pixels: u64,
    /// Largest difference of an 8-bit channel (UNORM8 attachments).
    pub max_lsb: u8,
    /// Share of the compared pixels whose four 8-bit channels are identical.
    pub share_identical: f64,
    /// Largest difference of an RGBA32F channel.
    pub max_f32: f32,
}

/// Compares two frames of one scene channel by channel, over the pixels `mask` admits (all
/// when `None`).
pub fn difference(
    generic: &super::vulkan::Frame,
    specialized: &super::vulkan::Frame,
    mask: Option<&[bool]>,
) -> Difference {
    let mut d = difference_u8(&generic.unorm, &specialized.unorm, mask);
    d.max_f32 = generic
        .float
        .pixels
        .iter()
        .zip(&specialized.float.pixels)
        .enumerate()
        .filter(|(i, _)| mask.is_none_or(|m| m[*i]))
        .flat_map(|(_, (a, b))| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
        .fold(0.0f32, f32::max);
    d
}

/// Compares two 8-bit images (an sRGB frame against a UNORM one, say) over the pixels `mask`
/// admits; `max_f32` is 0.
pub fn difference_u8(
    generic: &crate::image::Image<u8>,
    specialized: &crate::image::Image<u8>,
    mask: Option<&[bool]>,
) -> Difference {
    let (mut max_lsb, mut same, mut pixels) = (0u8, 0u64, 0u64);
    for (i, (a, b)) in generic.pixels.iter().zip(&specialized.pixels).enumerate() {
        if mask.is_some_and(|m| !m[i]) {
            continue;
        }
        let d = a
            .iter()
            .zip(b)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0);
        pixels += 1;
        max_lsb = max_lsb.max(d);
        same += u64::from(d == 0);
    }
    Difference {
        pixels,
        max_lsb,
        share_identical: same as f64 / pixels.max(1) as f64,
        max_f32: 0.0,
    }
}
