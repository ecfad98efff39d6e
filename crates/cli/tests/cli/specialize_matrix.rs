//! The scene matrix under `tests/scenes/`, each rendered on lavapipe (validation on) with the
//! generic and the specialised pair (a module of `specialize.rs`).

use super::*;
use halfway::variant::{Forms, Gamma};
use halfway::Via;
use halfway_run::reference::{self, AnalyticRender};
use halfway_run::scene::{Encoding, Scene};
use halfway_run::vulkan::{self, Gpu};
use halfway_run::{accuracy, compare, specialized};

fn gpu() -> std::sync::MutexGuard<'static, Gpu> {
    Gpu::shared().unwrap_or_else(|e| panic!("cannot open the Vulkan device: {e}"))
}

/// Every scene file of the matrix, read at 64×64.
fn scenes() -> Vec<(String, Scene)> {
    let dir = &crate::tools::workspace_path("tests/scenes");
    let mut out: Vec<(String, Scene)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| {
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            let text = std::fs::read_to_string(&p).unwrap();
            let mut scene = Scene::from_toml(&name, &text).unwrap();
            scene.width = 64;
            scene.height = 64;
            (name, scene)
        })
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    assert!(out.len() >= 8, "the matrix has {} scenes", out.len());
    out
}

/// The forms a scene's specialised program computes: an sRGB scene's attachment encodes,
/// so its shader's gamma `pow` became `pow(c, 1)` (the `Srgb` gamma form's model).
fn forms(scene: &Scene) -> Forms {
    Forms {
        gamma: if scene.encoding == Encoding::Srgb {
            Gamma::Srgb
        } else {
            Gamma::Pow
        },
        ..Forms::default()
    }
}

/// The specialised frame against the analytic truth, away from silhouettes: the check
/// that sees a vertex stage or a varying the pass got wrong (identical inputs read the
/// program's own varyings). Measured on lavapipe at 64×64, every scene of the matrix:
/// per fragment at least 97.0% within 1 LSB, max 4 LSB; Gouraud above 30 dB.
fn assert_analytic_close(name: &str, scene: &Scene, analytic: &halfway_run::compare::Metrics) {
    assert!(analytic.pixels_compared > 500, "{name}: {analytic:?}");
    if scene.program == halfway_run::scene::Program::BlinnPhongGouraud {
        assert!(analytic.psnr_db > 30.0, "{name}: {analytic:?}");
    } else {
        assert!(
            analytic.share_within_1_lsb >= 0.94 && analytic.max_lsb <= 4,
            "{name}: against the analytic truth {analytic:?}"
        );
    }
}

/// Generic and specialised images, over the covered pixels: identical where the
/// arithmetic is the same, else at most 1 LSB apart on at most 0.1% of them (an sRGB
/// scene: the attachment's curve replaces `pow(c, 1/2.2)`, so only near). The specialised
/// one against the f64 reference as every program is tested (100% within 1 LSB on
/// identical inputs, no coverage mismatch, no validation message) and against the
/// analytic truth.
#[test]
fn specialised_pairs_draw_the_generic_image() {
    for (name, scene) in scenes() {
        let pair = specialized::program(&scene, &name, Via::Naga).unwrap();
        let mut gpu = gpu();
        let generic =
            accuracy::measure(&mut gpu, &pair.generic, scene.program, Via::Naga, &scene).unwrap();
        assert!(
            generic.accuracy.messages.is_empty(),
            "{name}: {:?}",
            generic.accuracy.messages
        );
        let covered = Some(&generic.covered[..]);
        let forms = forms(&scene);
        let (special, identical, analytic, mismatch) =
            if pair.specialized.fragment.interface().varyings.is_empty() {
                // Nothing left to capture (the colour no longer depends on the surface):
                // the reference is shaded, with the specialised forms, at the generic
                // pair's captured inputs.
                let srgb = forms.gamma == Gamma::Srgb;
                let frame = vulkan::render(&mut gpu, &pair.specialized, &scene, srgb).unwrap();
                let inputs = accuracy::identical_inputs_reference(
                    &mut gpu,
                    &pair.generic,
                    scene.program,
                    &forms,
                    Via::Naga,
                    &scene,
                )
                .unwrap();
                let mask = Some(&inputs.covered[..]);
                let identical = match &frame.srgb {
                    Some(stored) => compare::compare_srgb8(stored, &inputs.reference, mask),
                    None => compare::compare_unorm8(&frame.unorm, &inputs.reference, mask),
                };
                let truth = reference::render_analytic_forms(&scene, &forms);
                let interior = AnalyticRender::and(&truth.covered, &truth.interior_mask(1));
                let analytic = compare::compare_unorm8(&frame.unorm, &truth.image, Some(&interior));
                let mut messages = frame.messages.clone();
                messages.extend(inputs.messages);
                (frame, identical, analytic, (0, messages))
            } else {
                let m = accuracy::measure_with(
                    &mut gpu,
                    &pair.specialized,
                    scene.program,
                    &forms,
                    Via::Naga,
                    &scene,
                )
                .unwrap();
                let a = m.accuracy;
                (
                    m.frame,
                    a.identical,
                    a.analytic,
                    (a.coverage_mismatch, a.messages),
                )
            };
        let (coverage_mismatch, messages) = mismatch;
        // An sRGB frame is compared in 8 bits only (the attachments differ in encoding).
        let (d, f32_max) = match &special.srgb {
            Some(stored) => (
                specialized::difference_u8(&generic.frame.unorm, stored, covered),
                "—".to_owned(),
            ),
            None => {
                let d = specialized::difference(&generic.frame, &special, covered);
                let max = if d.max_f32 == 0.0 {
                    "0".to_owned()
                } else {
                    format!("{:.1e}", d.max_f32)
                };
                (d, max)
            }
        };
        // The guide's matrix table, one line per scene (`scripts/figures.sh`, job
        // `specialize-matrix`), printed before the assertions so that a failing run shows it.
        println!(
            "specialise matrix: {name} | {} | {} LSB / {:.3}% | {f32_max} | {:.3}% / {:.3}% / {} LSB | {:.3}% / {} LSB / {:.1} dB",
            d.pixels,
            d.max_lsb,
            100.0 * d.share_identical,
            100.0 * identical.share_within_1_lsb,
            100.0 * identical.share_exact,
            identical.max_lsb,
            100.0 * analytic.share_within_1_lsb,
            analytic.max_lsb,
            analytic.psnr_db
        );
        assert!(messages.is_empty(), "{name}: {messages:?}");
        assert_eq!(coverage_mismatch, 0, "{name}");
        assert_analytic_close(&name, &scene, &analytic);
        assert_eq!(
            identical.pixels_compared, generic.accuracy.covered_pixels,
            "{name}"
        );
        assert!(
            identical.max_lsb <= 1 && identical.share_within_1_lsb == 1.0,
            "{name}: {identical:?}"
        );
        if special.srgb.is_some() {
            // Measured on lavapipe at 64x64, covered pixels: at most 9 LSB apart, 17.4%
            // identical (37.6% when the background counted). A broken image (no gamma at
            // all, a wrong colour) is tens of LSB off.
            assert!(
                d.max_lsb <= 10 && d.share_identical >= 0.15,
                "{name}: {d:?}"
            );
        } else {
            assert!(
                d.max_lsb <= 1 && d.share_identical >= 0.999,
                "{name}: {d:?}"
            );
        }
    }
}

/// `ambient_only.toml` without its varyings and its normal attribute draws exactly the
/// generic pair's image in UNORM8 (the matrix test above allows 1 LSB; here no pixel
/// differs: the removed inputs fed only terms multiplied by zero), with no validation
/// message.
#[test]
fn ambient_only_without_varyings_draws_the_generic_image() {
    let mut scene = super::scenes::ambient_only();
    scene.width = 64;
    scene.height = 64;
    let pair = specialized::program(&scene, "ambient_only.toml", Via::Naga).unwrap();
    assert!(pair.specialized.vertex.interface().varyings.is_empty());
    let mut gpu = gpu();
    let generic = vulkan::render(&mut gpu, &pair.generic, &scene, false).unwrap();
    let special = vulkan::render(&mut gpu, &pair.specialized, &scene, false).unwrap();
    assert!(
        generic.messages.is_empty() && special.messages.is_empty(),
        "{:?} {:?}",
        generic.messages,
        special.messages
    );
    let d = specialized::difference(&generic, &special, None);
    assert_eq!((d.max_lsb, d.share_identical), (0, 1.0), "{d:?}");
    // In RGBA32F at most one f32 step apart (measured: 6e-8, around the sphere's 0.35).
    assert!(d.max_f32 <= 1e-7, "{d:?}");
    // Not a blank frame: the sphere covers pixels the background does not.
    let distinct: std::collections::HashSet<_> = special.unorm.pixels.iter().collect();
    assert!(distinct.len() >= 2, "{distinct:?}");
}

/// Every specialised stage in every target passes the checkers the generic ones pass:
/// spirv-val, naga's WGSL re-parse, glslangValidator; MSL and HLSL are written by naga's
/// back ends from the validated module.
#[test]
fn specialised_outputs_pass_the_independent_checks() {
    for (name, scene) in scenes() {
        let pair = specialized::program(&scene, &name, Via::Naga).unwrap();
        for (stage, compiled) in [
            (halfway::Stage::Vertex, &pair.specialized.vertex),
            (halfway::Stage::Fragment, &pair.specialized.fragment),
        ] {
            tools::spirv_val(&compiled.spirv);
            tools::wgsl_roundtrip(&compiled.wgsl().unwrap());
            let glsl = text(
                &compiled.parsed,
                Target::Glsl(halfway::GlslVersion::DEFAULT),
            );
            tools::glslang_validator(&glsl, stage);
            text(&compiled.parsed, Target::Msl(halfway::MslVersion::DEFAULT));
            text(
                &compiled.parsed,
                Target::Hlsl(halfway::ShaderModel::DEFAULT),
            );
        }
    }
}
