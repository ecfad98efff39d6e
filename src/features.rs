//! The readers and writers a build of halfway left out (Cargo features, `Cargo.toml`), refused
//! by name. `Target` and `Language` keep every variant whatever the features: a feature that
//! took a variant away would break an exhaustive `match` in any crate that did not turn it on
//! once another crate in the same build did. So a target or an input compiled out is an error
//! at run time, which says which feature brings it back: the writers are refused here, before
//! `back::write` does any work; each reader is refused by its front end's stand-in
//! (`front/mod.rs`).

use crate::back::Target;
use crate::diagnostic::Diagnostic;

/// The error for writing `target` when this build left its writer out.
pub(crate) fn target_refusal(file: &str, target: Target) -> Option<Diagnostic> {
    let (what, feature, on) = match target {
        // naga's SPIR-V writer is always compiled; ES 1.00 is halfway's own writer.
        Target::SpirV | Target::Essl100(_) => return None,
        Target::Wgsl => ("WGSL writer", "wgsl", cfg!(feature = "wgsl")),
        Target::Msl(_) => ("MSL writer", "msl", cfg!(feature = "msl")),
        Target::Glsl(_) => ("GLSL writer", "glsl", cfg!(feature = "glsl")),
        Target::Hlsl(_) => ("HLSL writer", "hlsl", cfg!(feature = "hlsl")),
    };
    (!on).then(|| left_out(file, what, feature))
}

/// The error for `file` when `what` needs `feature`, which this build of halfway was compiled
/// without.
pub(crate) fn left_out(file: &str, what: &str, feature: &str) -> Diagnostic {
    Diagnostic::error(
        file,
        format!("this build of halfway has no {what}: it was compiled without the `{feature}` feature"),
    )
    .with_note(format!(
        "add \"{feature}\" to the `features` of the halfway dependency in Cargo.toml (or drop `default-features = false`)"
    ))
}
