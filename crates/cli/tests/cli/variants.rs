//! Every variant against its own f64 model on lavapipe: the reference's forms against their
//! formulas, then each variant's render on identical inputs and against its own analytic truth
//! (the whole pipeline, which identical inputs cannot see).

use halfway::variant::{self, Forms, Gamma, Normalize, SpecularPower, Variant};
use halfway::Via;
use halfway_run::accuracy;
use halfway_run::reference::{self, ShadingInputs};
use halfway_run::scene::{Light, Material, Scene, SceneVariant};
use halfway_run::vulkan::Gpu;

/// The process's shared lavapipe device, validation on.
fn gpu() -> std::sync::MutexGuard<'static, Gpu> {
    Gpu::shared().unwrap_or_else(|e| panic!("cannot open the Vulkan device: {e}"))
}

fn forms(spec: SpecularPower, norm: Normalize, gamma: Gamma) -> Forms {
    Forms {
        specular_power: spec,
        normalize: norm,
        gamma,
        ..Forms::default()
    }
}

/// The reference's forms against the formulas, written independently in f64.
#[test]
fn reference_forms_follow_their_formulas() {
    let inputs = ShadingInputs {
        normal_interp: [0.1, 0.2, 0.9],
        vert_pos: [0.05, -0.1, -2.0],
    };
    let (light, material) = (Light::default(), Material::default());
    let shade = |f: Forms| reference::shade_fragment_with::<f64>(&inputs, &light, &material, &f);
    let canonical = shade(Forms::default());
    let x = {
        // N·H of the canonical evaluation: specular = x^16.
        canonical.specular.powf(1.0 / 16.0)
    };
    let s = 16.0;
    let exp2 = shade(forms(SpecularPower::Exp2, Normalize::Normalize, Gamma::Pow));
    assert!((exp2.specular - canonical.specular).abs() < 1e-12);
    let schlick = shade(forms(
        SpecularPower::Schlick,
        Normalize::Normalize,
        Gamma::Pow,
    ));
    let expected = x / (s - s * x + x);
    assert!(
        (schlick.specular - expected).abs() < 1e-9,
        "{} vs {expected}",
        schlick.specular
    );
    assert!(schlick.specular != canonical.specular);
    let squaring = shade(forms(
        SpecularPower::Squaring,
        Normalize::Normalize,
        Gamma::Pow,
    ));
    assert!((squaring.specular - x.powi(16)).abs() < 1e-12);
    let sqrt = shade(forms(SpecularPower::Pow, Normalize::Normalize, Gamma::Sqrt));
    for k in 0..3 {
        assert!((sqrt.color[k] - sqrt.linear[k].sqrt()).abs() < 1e-15);
    }
    let srgb = shade(forms(SpecularPower::Pow, Normalize::Normalize, Gamma::Srgb));
    assert_eq!(srgb.color, srgb.linear);
    // Skipping renormalisation changes the result for a normal that is not unit length...
    let raw = shade(forms(
        SpecularPower::Pow,
        Normalize::NoRenormalize,
        Gamma::Pow,
    ));
    assert!(raw.lambertian != canonical.lambertian);
    // ...and nothing for one that is.
    let unit = ShadingInputs {
        normal_interp: [0.0, 0.6, 0.8],
        ..inputs
    };
    let a = reference::shade_fragment_with::<f64>(&unit, &light, &material, &Forms::default());
    let b = reference::shade_fragment_with::<f64>(
        &unit,
        &light,
        &material,
        &forms(SpecularPower::Pow, Normalize::NoRenormalize, Gamma::Pow),
    );
    assert!((a.color[0] - b.color[0]).abs() < 1e-15);
}

/// Every variant the documentation gives a figure for: each choice on every axis alone (the
/// list is `variant::CHOICES`, so a new choice joins by itself), every combination of
/// `variant::ALL`, and the combinations the bench tables quote.
fn every_variant() -> Vec<Variant> {
    let mut names: Vec<String> = vec!["canonical".into()];
    names.extend(variant::CHOICES.iter().map(|c| c.name.to_owned()));
    names.extend(variant::ALL.iter().map(|n| (*n).to_owned()));
    for combination in [
        "gouraud+schlick+gamma_sqrt",
        "squaring+specialized",
        "squaring+gamma_sqrt+specialized",
        "gouraud+squaring+gamma_sqrt+specialized",
        "gouraud+stable",
        "gouraud+fp16_safe",
        "coarse+specialized",
        "f16+fp16_safe",
    ] {
        names.push(combination.into());
    }
    let mut variants: Vec<Variant> = Vec::new();
    for name in names {
        let v = Variant::parse(&name).unwrap_or_else(|e| panic!("{name}: {e}"));
        if !variants.contains(&v) {
            variants.push(v);
        }
    }
    variants
}

/// The whole pipeline against the analytic truth of the variant's own forms, away from
/// silhouettes: what an error in a vertex stage, a varying's linkage or a pass that removes
/// varyings shows (identical inputs cannot: they read the program's own varyings). The bound
/// (least share within 1 LSB, max LSB) is what the geometry and the forms cost, measured on
/// lavapipe at 96×96: the scene's 32×64 sphere at least 95.8% / 3 LSB (`phong_fit`); coarse
/// 16×32 58.7% / 17; fine 64×128 100% / 1; `no_renorm` (the interpolated normal's length
/// shows) 80.6% / 6; `srgb` (linear output, darker) 93.3% / 4. Gouraud interpolates colours,
/// so it is held to the picture: at least 29.0 dB, max 42 LSB (`gouraud+schlick+gamma_sqrt`).
fn assert_analytic_close(v: &Variant, m: &accuracy::Measured) {
    use variant::{Rate, Tessellation};
    let a = &m.accuracy.analytic;
    assert!(a.pixels_compared > 1000, "{v}: {a:?}");
    if v.rate == Rate::Gouraud {
        assert!(
            a.psnr_db >= 28.5 && a.max_lsb <= 45,
            "{v}: against the analytic truth (at least 28.5 dB, max 45 LSB): {a:?}"
        );
        return;
    }
    let (share, max_lsb) = match (v.tessellation, v.forms.normalize, v.forms.gamma) {
        (Tessellation::Coarse, _, _) => (0.58, 17),
        (Tessellation::Fine, _, _) => (0.999, 1),
        (_, Normalize::NoRenormalize, _) => (0.80, 6),
        (_, _, Gamma::Srgb) => (0.93, 4),
        _ => (0.955, 3),
    };
    assert!(
        a.share_within_1_lsb >= share && a.max_lsb <= max_lsb,
        "{v}: against the analytic truth (at least {share} within 1 LSB, max {max_lsb}): {a:?}"
    );
}

/// The largest difference from its own f64 reference on identical inputs a variant may show
/// (measured on lavapipe at 96×96): none for most, 1 LSB where the gamma is `sqrt` (99.986%
/// exact), the fitted cubic (`gamma_fit`: f32's evaluation against f64's, 99.986% exact) or
/// the attachment's sRGB curve (93.9% exact), 2 LSB for `f16`'s 16-bit
/// arithmetic (87.0% exact; with `fp16_safe` 1 LSB, 88.5% exact).
fn own_max_lsb(v: &Variant) -> u32 {
    if v.precision == variant::PrecisionAxis::F16 {
        // `fp16_safe` keeps the highlight's precision in f16 (1 LSB, 88.5% exact).
        if v.forms.robustness == variant::Robustness::Fp16Safe {
            1
        } else {
            2
        }
    } else if matches!(v.forms.gamma, Gamma::Sqrt | Gamma::Fit | Gamma::Srgb) {
        1
    } else {
        0
    }
}

/// The reference follows each variant's arithmetic: on lavapipe, every variant renders
/// within [`own_max_lsb`] of its own f64 reference on identical inputs (exactly, for most),
/// and within [`assert_analytic_close`]'s bound of its own analytic truth. A reference that ignored a form would miss by many LSB (Schlick's
/// highlight, sqrt gamma, sRGB encoding); a vertex stage or a varying gone wrong misses the
/// analytic picture.
#[test]
fn every_variant_matches_its_own_reference_on_lavapipe() {
    let mut gpu = gpu();
    let variants = every_variant();
    assert!(variants.len() >= 25, "{} variants", variants.len());
    for v in variants {
        let base = Scene {
            width: 96,
            height: 96,
            ..Scene::default()
        };
        let scene = v.apply(&base).unwrap_or_else(|e| panic!("{v}: {e}"));
        let program = halfway_run::variant_program::program(&v, &scene, Via::Naga)
            .unwrap_or_else(|e| panic!("{v}: {e}"));
        let m = accuracy::measure_with(
            &mut gpu,
            &program,
            scene.program,
            &v.forms,
            Via::Naga,
            &scene,
        )
        .unwrap_or_else(|e| panic!("{v}: {e}"));
        let a = &m.accuracy;
        eprintln!(
            "{v}: own {} LSB {:.5} exact; analytic {} LSB {:.4} within 1, {:.1} dB",
            a.identical.max_lsb,
            a.identical.share_exact,
            a.analytic.max_lsb,
            a.analytic.share_within_1_lsb,
            a.analytic.psnr_db
        );
        assert!(a.covered_pixels > 1000, "{v}: {}", a.covered_pixels);
        assert_eq!(a.identical.pixels_compared, a.covered_pixels, "{v}");
        assert_eq!(a.coverage_mismatch, 0, "{v}: {a:?}");
        let max_lsb = own_max_lsb(&v);
        assert!(
            a.identical.max_lsb <= max_lsb,
            "{v}: beyond {max_lsb} LSB of its own reference: {:?}",
            a.identical
        );
        assert!(a.messages.is_empty(), "{v}: {:?}", a.messages);
        if v.forms.gamma == Gamma::Srgb {
            assert_eq!(a.identical.encoding, halfway_run::compare::Encoding::Srgb8);
        }
        assert_analytic_close(&v, &m);
    }
}

/// `powi` at a shininess that is no power of two (20 = 16 + 4: four squarings, two multiplies)
/// renders within 1 LSB of its own reference, which raises to the 20th power: a shader that
/// skipped the multiplies (x^16) would miss by many codes on the highlight.
#[test]
fn powi_matches_its_reference_at_a_shininess_no_power_of_two() {
    let v = Variant::parse("powi").unwrap();
    let mut base = Scene {
        width: 96,
        height: 96,
        ..Scene::default()
    };
    base.material.shininess = 20.0;
    let scene = v.apply(&base).unwrap();
    assert_eq!(
        v.defines_for(&scene).unwrap(),
        [("HALFWAY_SPEC_POWI".to_owned(), "20".to_owned())]
    );
    let program = halfway_run::variant_program::program(&v, &scene, Via::Naga).unwrap();
    let m = accuracy::measure_with(
        &mut gpu(),
        &program,
        scene.program,
        &v.forms,
        Via::Naga,
        &scene,
    )
    .unwrap();
    assert!(m.accuracy.covered_pixels > 1000);
    assert_eq!(
        m.accuracy.identical.share_within_1_lsb, 1.0,
        "{:?}",
        m.accuracy.identical
    );
    // 20.5 is not whole, 0 is below 1: refused by name.
    for s in [20.5, 0.0] {
        base.material.shininess = s;
        let e = v.defines_for(&v.apply(&base).unwrap()).unwrap_err();
        assert!(e.0.contains("`powi`"), "{e}");
    }
}
