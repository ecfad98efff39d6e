//! What a build script chooses beyond its files: a variant of the canonical shaders (the
//! `HALFWAY_*` defines of its forms, through [`crate::variant`], the one variant mechanism)
//! and a specialisation scene (values by name, through [`crate::specialize`]).
//!
//! Both are read once, before any job runs, so that a bad name or a bad scene file is one
//! error, not one per shader.

use std::path::Path;

use crate::source::Source;
use crate::specialize::Specialization;
use crate::variant::{Model, Rate, Tessellation, Variant};

/// The canonical shaders' shininess (their header: "shininess 16"). A variant's number of
/// squarings follows the specular exponent, and a build script has no scene to take it from
/// unless its scene fixes `shininess`.
pub(super) const CANONICAL_SHININESS: f64 = 16.0;

/// A scene file as a build script reads it: the `[constants]` table only.
#[cfg(feature = "build-scene")]
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneFile {
    #[serde(default)]
    constants: std::collections::BTreeMap<String, toml::Spanned<toml::Value>>,
}

/// A read scene: its source (diagnostics are rendered against it) and its values.
#[derive(Clone, Debug)]
pub(super) struct Scene {
    /// The file, named relative to the manifest.
    pub source: Source,
    /// The values it fixes, each located in the file.
    pub spec: Specialization,
}

/// Reads the scene at `path` (relative to `manifest_dir`). The error is rendered like every
/// other build error.
#[cfg(feature = "build-scene")]
pub(super) fn scene(manifest_dir: &Path, path: &str) -> Result<Scene, String> {
    use crate::diagnostic::Diagnostic;
    use crate::specialize;

    let bytes = std::fs::read(manifest_dir.join(path))
        .map_err(|e| format!("{path}: error: cannot read the scene file: {e}\n"))?;
    let source = Source::new(path, bytes);
    let text = source.display_text();
    let file: SceneFile = toml::from_str(&text).map_err(|e| {
        let d = Diagnostic::error(path, format!("invalid scene: {}", e.message())).with_note(
            "a build script's scene fixes values by name under `[constants]` (uniforms by their \
             interface-map names, `override`s by name or constant_id); the render scene's \
             camera, light and material are for the runners (the `halfway-run` crate)",
        );
        let d = match e.span() {
            Some(span) => d.with_span(span),
            None => d,
        };
        d.render(&text, false)
    })?;
    let constants =
        specialize::table::constants(path, &file.constants).map_err(|d| d.render(&text, false))?;
    Ok(Scene {
        source,
        spec: Specialization { constants },
    })
}

/// Without the `build-scene` feature there is no TOML parser: the error says how to get one.
#[cfg(not(feature = "build-scene"))]
pub(super) fn scene(_manifest_dir: &Path, path: &str) -> Result<Scene, String> {
    Err(format!(
        "{path}: error: a scene file is TOML, which needs halfway's `build-scene` feature: \
         halfway = {{ ..., default-features = false, features = [\"build-scene\"] }}\n"
    ))
}

/// The defines of the variant `name`. Only choices in the shader source are a build
/// script's: the others (the `mode` uniform, the program, the tessellation) are the host's,
/// and compiling the same files for them would look like it worked.
pub(super) fn variant_defines(
    name: &str,
    scene: Option<&Scene>,
) -> Result<Vec<(String, String)>, String> {
    let fail = |message: String| format!("error: variant `{name}`: {message}\n");
    let variant = Variant::parse(name).map_err(|e| fail(e.0))?;
    let host = [
        (
            variant.model != Model::BlinnPhong,
            "the shading model is the `mode` uniform the host sets (and the shininess it uploads)",
        ),
        (
            variant.rate != Rate::PerFragment,
            "the rate is the program the host draws: compile `blinn_phong_gouraud.vert/.frag`",
        ),
        (
            variant.tessellation != Tessellation::Scene,
            "the tessellation is the host's mesh",
        ),
    ];
    if let Some((_, why)) = host.iter().find(|(off, _)| *off) {
        return Err(fail(format!(
            "a build script compiles shader sources, and this choice is not in them: {why}"
        )));
    }
    let shininess = scene
        .and_then(|s| s.spec.constants.iter().find(|c| c.name == "shininess"))
        .and_then(|c| match c.value[..] {
            [s] => s.read_as(crate::value::Kind::Float).ok(),
            _ => None,
        })
        .unwrap_or(CANONICAL_SHININESS);
    variant
        .defines(variant.exponent(shininess))
        .map_err(|e| fail(e.0))
}

/// The winner of a `halfway tune` report (`tune.json`) for `budget`.
pub(super) fn tuned_variant(
    manifest_dir: &Path,
    path: &str,
    budget: u32,
    has_scene: bool,
) -> Result<String, String> {
    let fail = |message: String| format!("{path}: error: {message}\n");
    let text = std::fs::read_to_string(manifest_dir.join(path))
        .map_err(|e| fail(format!("cannot read the tuning report: {e} (make it with `halfway tune --budget {budget} -o DIR`)")))?;
    #[derive(serde::Deserialize)]
    struct Report {
        budget_lsb: u32,
        winner: String,
    }
    let report: Report = serde_json::from_str(&text)
        .map_err(|e| fail(format!("not a `halfway tune` report: {e}")))?;
    if report.budget_lsb != budget {
        return Err(fail(format!(
            "the report was tuned for a budget of {} LSB, the build asks for {budget}: run `halfway tune --budget {budget}` again",
            report.budget_lsb
        )));
    }
    let variant = Variant::parse(&report.winner).map_err(|e| fail(e.0))?;
    if variant.specialized && !has_scene {
        return Err(fail(format!(
            "the winner `{}` is specialised to the scene it was tuned on: add `.scene(...)` with that scene",
            report.winner
        )));
    }
    Ok(report.winner)
}
