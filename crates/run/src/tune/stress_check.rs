//! The tuner's check on the stress domain: a candidate's fragment stage probed on the
//! domain's inputs, beside the canonical program's, both under the scene's light and
//! material (the tuned program is for that scene: specialised, its uniforms are constants).
//! The candidate is held to the budget where the canonical program is right, and may add no
//! NaN or Inf anywhere.

use super::choose::StressFinding;
use crate::compare::unorm8;
use crate::scene::Scene;
use crate::stress::{self, Domain, Record, TOLERANCE_LSB};
use crate::vulkan::Gpu;
use crate::Error;
use halfway::variant::Variant;
use halfway::Via;

/// RGB per record: the GPU's output and the f64 reference of the same forms.
pub struct Probed {
    /// What the GPU wrote, per record.
    pub gpu: Vec<[f64; 3]>,
    /// The f64 reference of the same forms, per record.
    pub f64: Vec<[f64; 3]>,
}

/// The domain's records under `scene`'s light and material.
pub fn records(domain: &Domain, scene: &Scene) -> Vec<Record> {
    domain
        .records()
        .into_iter()
        .map(|r| Record {
            light: scene.light.clone(),
            material: scene.material.clone(),
            ..r
        })
        .collect()
}

/// `variant`'s source forms probed on `records` (the specialisation folds values and keeps
/// the arithmetic, so the forms are what the probe needs).
pub fn probe(
    gpu: &mut Gpu,
    variant: &Variant,
    scene: &Scene,
    records: &[Record],
    via: Via,
    messages: &mut Vec<String>,
) -> Result<Probed, Error> {
    let forms_only = Variant {
        specialized: false,
        ..*variant
    };
    let outputs = stress::evaluate(gpu, &forms_only, scene.program, records, via, messages)?;
    Ok(Probed {
        gpu: outputs.iter().map(|o| o[0]).collect(),
        f64: outputs.iter().map(|o| o[1]).collect(),
    })
}

fn finite(rgb: &[f64; 3]) -> bool {
    rgb.iter().all(|c| c.is_finite())
}

fn lsb(a: &[f64; 3], b: &[f64; 3]) -> u32 {
    a.iter()
        .zip(b)
        .map(|(x, y)| unorm8(*x).abs_diff(unorm8(*y)) as u32)
        .max()
        .unwrap_or(0)
}

/// The candidate against the canonical program, record by record.
pub fn compare(candidate: &Probed, canonical: &Probed, records: &[Record]) -> StressFinding {
    let mut finding = StressFinding {
        records: records.len(),
        ..StressFinding::default()
    };
    for (i, record) in records.iter().enumerate() {
        let (x, c, c64) = (&candidate.gpu[i], &canonical.gpu[i], &canonical.f64[i]);
        if !finite(x) && finite(c) {
            finding.new_nonfinite += 1;
            finding
                .first_nonfinite
                .get_or_insert_with(|| record.what.clone());
            continue;
        }
        if !(finite(c) && finite(c64) && lsb(c, c64) <= TOLERANCE_LSB) {
            continue;
        }
        finding.in_range += 1;
        let off = lsb(x, c);
        if finding.worst.is_none() || off > finding.max_lsb {
            finding.max_lsb = off;
            finding.worst = Some(record.what.clone());
        }
    }
    finding
}
