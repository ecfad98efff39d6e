//! The tuner's decisions on plain numbers, apart from any GPU, so that tests can give them
//! constructed figures: why a candidate is rejected, and which survivor wins.

use serde::Serialize;

/// What the stress check found for one candidate (`super::stress_check`).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct StressFinding {
    /// Records checked (the domain's inputs under the scene's light and material).
    pub records: usize,
    /// Records where the canonical program is right (finite, within 1 LSB of its f64
    /// reference): the in-range ones, where the candidate is held to the budget.
    pub in_range: usize,
    /// Largest 8-bit distance from the canonical program's output on the in-range records.
    pub max_lsb: u32,
    /// The record that shows `max_lsb`.
    pub worst: Option<String>,
    /// Records where the candidate gives NaN or Inf and the canonical program does not.
    pub new_nonfinite: usize,
    /// The first of them.
    pub first_nonfinite: Option<String>,
}

/// One candidate as the report lists it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Tried {
    /// The variant's name.
    pub variant: String,
    /// Largest 8-bit distance on the scene from what the canonical program draws on this
    /// device, what the budget bounds (`None`: not drawn, the scene refused the variant).
    pub scene_max_lsb: Option<u32>,
    /// Largest 8-bit distance on the scene from the canonical model's f64 image, for the
    /// report: the canonical program itself may be a code off it somewhere.
    pub scene_reference_lsb: Option<u32>,
    /// NaN and Inf pixels in its image.
    pub scene_nonfinite: Option<u64>,
    /// The stress check, where the candidate reached it.
    pub stress: Option<StressFinding>,
    /// Its GPU time over the floor's, where it was timed.
    pub ratio: Option<f64>,
    /// Why it is out; `None` for a survivor.
    pub rejected: Option<String>,
}

/// Why an image on the scene puts a candidate out, if it does.
pub fn scene_verdict(max_lsb: u32, nonfinite: u64, budget: u32) -> Option<String> {
    if nonfinite > 0 {
        Some(format!("{nonfinite} NaN/Inf pixels on the scene"))
    } else if max_lsb > budget {
        Some(format!(
            "{max_lsb} LSB from the canonical image on the scene (budget {budget})"
        ))
    } else {
        None
    }
}

/// Why the stress check puts a candidate out, if it does.
pub fn stress_verdict(finding: &StressFinding, budget: u32) -> Option<String> {
    if finding.new_nonfinite > 0 {
        Some(format!(
            "NaN/Inf on {} stress records where the canonical program has none (first: {})",
            finding.new_nonfinite,
            finding.first_nonfinite.as_deref().unwrap_or("?")
        ))
    } else if finding.max_lsb > budget {
        Some(format!(
            "{} LSB from the canonical program on the stress domain (budget {budget}; at {})",
            finding.max_lsb,
            finding.worst.as_deref().unwrap_or("?")
        ))
    } else {
        None
    }
}

/// The index of the winner: the fastest timed candidate that nothing rejected; `None` where
/// none is left. A tie goes to the one listed first (fewer choices come first).
pub fn winner(tried: &[Tried]) -> Option<usize> {
    tried
        .iter()
        .enumerate()
        .filter(|(_, t)| t.rejected.is_none())
        .filter_map(|(i, t)| t.ratio.filter(|r| r.is_finite()).map(|r| (i, r)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}
