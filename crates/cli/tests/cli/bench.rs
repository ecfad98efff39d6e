//! The variant mechanism (`halfway::variant`), the benchmark's decisions on constructed
//! inputs (`halfway_run::bench::pareto`), every variant's reference against lavapipe on
//! identical inputs, and `halfway bench --quick`'s report. Nothing here checks a timing.

use halfway_run::scene::SceneVariant;
use std::sync::MutexGuard;

use halfway::variant::{self, Forms, Gamma, Normalize, SpecularPower, Variant};
use halfway::Via;
use halfway_run::accuracy;
use halfway_run::bench::pareto::{self, Point};
use halfway_run::reference::{self, ShadingInputs};
use halfway_run::scene::{Light, Material, Scene};
use halfway_run::vulkan::Gpu;

/// The process's shared lavapipe device, validation on.
fn gpu() -> MutexGuard<'static, Gpu> {
    Gpu::shared().unwrap_or_else(|e| panic!("cannot open the Vulkan device: {e}"))
}

#[test]
fn variant_names_read_back_as_the_same_variant() {
    for name in variant::ALL {
        let v = Variant::parse(name).unwrap();
        assert_eq!(Variant::parse(&v.name()).unwrap(), v, "{name}");
    }
    // Order in the name does not matter; the spelling comes out in axis order.
    let v = Variant::parse("gamma_sqrt+schlick+phong").unwrap();
    assert_eq!(v.name(), "phong+schlick+gamma_sqrt");
    assert_eq!(Variant::parse("canonical").unwrap(), Variant::default());
    assert_eq!(Variant::default().name(), "canonical");
}

#[test]
fn unknown_variants_and_nonsense_combinations_are_refused() {
    let unknown = Variant::parse("schlick+fast").unwrap_err().0;
    assert!(unknown.contains("unknown variant `fast`"), "{unknown}");
    for choice in variant::CHOICES {
        assert!(
            unknown.contains(choice.name),
            "{unknown} lacks {}",
            choice.name
        );
    }
    let same_axis = Variant::parse("exp2+schlick").unwrap_err().0;
    assert!(same_axis.contains("specular power"), "{same_axis}");
    let gouraud = Variant::parse("gouraud+no_renorm").unwrap_err().0;
    assert!(gouraud.contains("per-fragment"), "{gouraud}");
    let twice = variant::parse_list("schlick,canonical,schlick")
        .unwrap_err()
        .0;
    assert!(twice.contains("twice"), "{twice}");
}

#[test]
fn squaring_needs_a_power_of_two_exponent() {
    let v = Variant::parse("squaring").unwrap();
    let defines = |e| v.defines(e);
    assert_eq!(
        defines(16.0).unwrap(),
        vec![("HALFWAY_SPEC_SQUARINGS".to_string(), "4".to_string())]
    );
    assert_eq!(variant::squarings(1.0).unwrap(), 0);
    assert_eq!(variant::squarings(4.0).unwrap(), 2);
    for bad in [0.0, 0.5, 3.0, 10.0, 17.0, f64::NAN] {
        assert!(variant::squarings(bad).is_err(), "{bad}");
    }
    // Phong applies shininess/4: 16 → 4 = 2^2.
    let phong = Variant::parse("phong+squaring").unwrap();
    let scene = phong.apply(&Scene::default()).unwrap();
    assert_eq!(
        phong.defines_for(&scene).unwrap(),
        vec![("HALFWAY_SPEC_SQUARINGS".to_string(), "2".to_string())]
    );
    let mut odd = Scene::default();
    odd.material.shininess = 12.0;
    assert!(v.defines_for(&v.apply(&odd).unwrap()).is_err());
}

#[test]
fn variants_change_the_scene_only_where_they_say() {
    let base = Scene::default();
    assert_eq!(Variant::canonical().apply(&base).unwrap(), base);
    let v = Variant::parse("phong+gouraud+fine").unwrap();
    let s = v.apply(&base).unwrap();
    assert_eq!(s.program, halfway_run::scene::Program::BlinnPhongGouraud);
    assert_eq!(
        s.material.specular_model,
        halfway_run::scene::Specular::Phong
    );
    assert_eq!(
        (s.geometry.sphere_stacks, s.geometry.sphere_slices),
        (64, 128)
    );
    let hlsl = Scene {
        program: halfway_run::scene::Program::Hlsl,
        ..Scene::default()
    };
    assert!(Variant::parse("schlick").unwrap().apply(&hlsl).is_err());
    // A variant without `gouraud` keeps the scene's program.
    let gouraud = Scene {
        program: halfway_run::scene::Program::BlinnPhongGouraud,
        ..Scene::default()
    };
    let kept = Variant::parse("schlick").unwrap().apply(&gouraud).unwrap();
    assert_eq!(kept.program, halfway_run::scene::Program::BlinnPhongGouraud);
    assert!(Variant::parse("no_renorm")
        .unwrap()
        .apply(&gouraud)
        .is_err());
}

/// Every variant's defines give a program naga validates (and that the SPIR-V writer takes).
#[test]
fn every_variant_compiles_from_the_canonical_shaders() {
    for v in variant::parse_list("all").unwrap() {
        let scene = v.apply(&Scene::default()).unwrap();
        halfway_run::variant_program::program(&v, &scene, Via::Naga)
            .unwrap_or_else(|e| panic!("{v}: {e}"));
    }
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
/// exact) or the attachment's sRGB curve (93.9% exact), 2 LSB for `f16`'s 16-bit
/// arithmetic (87.0% exact; with `fp16_safe` 1 LSB, 88.5% exact).
fn own_max_lsb(v: &Variant) -> u32 {
    if v.precision == variant::PrecisionAxis::F16 {
        // `fp16_safe` keeps the highlight's precision in f16 (1 LSB, 88.5% exact).
        if v.forms.robustness == variant::Robustness::Fp16Safe {
            1
        } else {
            2
        }
    } else if matches!(v.forms.gamma, Gamma::Sqrt | Gamma::Srgb) {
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

#[test]
fn pareto_front_on_constructed_points() {
    let p = |time, error| Point { time, error };
    let points = [
        p(1.0, 10.0), // fastest: on the front
        p(2.0, 0.0),  // most accurate: on the front
        p(1.5, 4.0),  // between: on the front
        p(1.6, 4.0),  // dominated by (1.5, 4)
        p(2.5, 1.0),  // dominated by (2, 0)
        p(1.5, 4.0),  // equal to a front point: also on it
        p(f64::NAN, 0.0),
    ];
    assert_eq!(
        pareto::front(&points),
        vec![true, true, true, false, false, true, false]
    );
    assert!(pareto::dominates(p(1.0, 1.0), p(1.0, 2.0)));
    assert!(!pareto::dominates(p(1.0, 1.0), p(1.0, 1.0)));
    assert!(!pareto::dominates(p(1.0, 3.0), p(2.0, 1.0)));
    assert_eq!(pareto::fastest_within(&points, 0.0), Some(1));
    assert_eq!(pareto::fastest_within(&points, 4.0), Some(2));
    assert_eq!(pareto::fastest_within(&points, 100.0), Some(0));
    assert_eq!(pareto::fastest_within(&points[..1], 4.0), None);
}

#[test]
fn quantiles_interpolate_between_order_statistics() {
    assert_eq!(halfway_run::stats::median(&[3.0, 1.0, 2.0]), Some(2.0));
    assert_eq!(halfway_run::stats::median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
    assert_eq!(
        halfway_run::stats::quantile(&[1.0, 2.0, 3.0, 4.0, 5.0], 0.25),
        Some(2.0)
    );
    assert_eq!(
        halfway_run::stats::quantile(&[10.0, 20.0], 0.75),
        Some(17.5)
    );
    assert_eq!(halfway_run::stats::median(&[]), None);
}

mod cli {
    use assert_cmd::Command;

    fn halfway() -> Command {
        let mut cmd = crate::halfway();
        cmd.env("XDG_RUNTIME_DIR", std::env::temp_dir());
        cmd
    }

    const VARIANTS: &str =
        "canonical,schlick,squaring+gamma_sqrt,gouraud,srgb,coarse,mediump,f16,specialized";

    /// `halfway bench --quick`: the files, the table's rows, the floor, the front and the
    /// recommendations agree with each other and with the variants asked for.
    #[test]
    fn bench_quick_writes_a_consistent_report() {
        let dir = tempfile::tempdir().unwrap();
        let out = halfway()
            .args(["bench", "--quick", "--variants", VARIANTS, "--out"])
            .arg(dir.path())
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        let table = String::from_utf8(out).unwrap();
        for file in ["bench.md", "bench.csv", "bench.json", "bench.png"] {
            assert!(dir.path().join(file).is_file(), "{file} missing");
        }
        assert_eq!(
            std::fs::read_to_string(dir.path().join("bench.md")).unwrap(),
            table
        );
        let png = halfway_run::image::Image::load_png(&dir.path().join("bench.png")).unwrap();
        assert!(png.width >= 800 && png.height >= 600);

        let json: serde_json::Value =
            serde_json::from_slice(&std::fs::read(dir.path().join("bench.json")).unwrap()).unwrap();
        let sizes = [64u64, 128];
        let names: Vec<&str> = VARIANTS.split(',').collect();
        let rows = json["rows"].as_array().unwrap();
        assert_eq!(rows.len(), names.len() * sizes.len());
        assert_eq!(json["floor"].as_array().unwrap().len(), sizes.len());
        let csv = std::fs::read_to_string(dir.path().join("bench.csv")).unwrap();
        assert_eq!(csv.lines().count(), 1 + rows.len() + sizes.len());
        for size in sizes {
            let at: Vec<&serde_json::Value> = rows.iter().filter(|r| r["size"] == size).collect();
            let mut seen: Vec<String> = at
                .iter()
                .map(|r| r["variant"].as_str().unwrap().to_string())
                .collect();
            seen.sort();
            let mut want: Vec<String> = names
                .iter()
                .map(|n| halfway::variant::Variant::parse(n).unwrap().name())
                .collect();
            want.sort();
            assert_eq!(seen, want);
            let points: Vec<halfway_run::bench::pareto::Point> = at
                .iter()
                .map(|r| halfway_run::bench::pareto::Point {
                    time: r["timing"]["ratio"].as_f64().unwrap(),
                    error: r["canonical"]["max_lsb"].as_f64().unwrap(),
                })
                .collect();
            let front = halfway_run::bench::pareto::front(&points);
            for (r, on) in at.iter().zip(front) {
                assert_eq!(r["pareto"].as_bool().unwrap(), on, "{r}");
                // Every 32-bit variant matches its own reference within 1 LSB on lavapipe;
                // `f16` its f64 model within what 16-bit arithmetic costs (measured: 2 LSB).
                if r["variant"] == "f16" {
                    assert!(r["own"]["max_lsb"].as_u64().unwrap() <= 3, "{r}");
                    assert!(r["own"]["share_exact"].as_f64().unwrap() < 0.99, "{r}");
                } else {
                    assert_eq!(r["own"]["share_within_1_lsb"].as_f64(), Some(1.0), "{r}");
                }
                assert!(r["timing"]["median_ms"].as_f64().unwrap() > 0.0);
                assert_eq!(r["timing"]["frames"].as_u64(), Some(3));
                let line = format!("| {} |", r["variant"].as_str().unwrap());
                assert!(table.contains(&line), "{line} not in the table");
            }
            let canonical = at.iter().find(|r| r["variant"] == "canonical").unwrap();
            assert!(canonical["canonical"]["max_lsb"].as_u64().unwrap() <= 1);
            let recs: Vec<&serde_json::Value> = json["recommendations"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|r| r["size"] == size)
                .collect();
            assert_eq!(recs.len(), 3);
            for rec in recs {
                let budget = rec["budget_lsb"].as_u64().unwrap();
                let Some(name) = rec["variant"].as_str() else {
                    continue;
                };
                let row = at.iter().find(|r| r["variant"] == name).unwrap();
                assert!(row["canonical"]["max_lsb"].as_u64().unwrap() <= budget);
                // No row within the budget is faster.
                for r in &at {
                    if r["canonical"]["max_lsb"].as_u64().unwrap() <= budget {
                        assert!(r["timing"]["ratio"].as_f64() >= row["timing"]["ratio"].as_f64());
                    }
                }
            }
        }
        assert!(table.contains("floor (constant colour)"));
    }

    fn refused(args: &[&str], expect: &str) {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out");
        let assert = halfway()
            .args(["bench", "--quick"])
            .args(args)
            .arg("--out")
            .arg(&out)
            .assert()
            .code(1);
        let stderr = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
        assert!(stderr.contains(expect), "{args:?}: {stderr}");
        assert!(!out.exists(), "{args:?} wrote {}", out.display());
    }

    #[test]
    fn bench_refuses_bad_input_and_writes_nothing() {
        refused(
            &["--variants", "canonical,turbo"],
            "unknown variant `turbo`",
        );
        refused(&["--variants", "gouraud+no_renorm"], "per-fragment");
        refused(&["--variants", "exp2+schlick"], "choose one");
        refused(&["--variants", "canonical,gouraud+f16"], "drop one of them");
        refused(&["--variants", "f16+mediump"], "precision axis");
        refused(
            &["--variants", "schlick", "--sizes", "0"],
            "size 0 is outside",
        );
        refused(
            &["--variants", "schlick", "--sizes", "64,1000000"],
            "size 1000000 is outside",
        );
        refused(
            &["--variants", "schlick", "--sizes", "64,big"],
            "not a whole number",
        );
    }

    #[test]
    fn variants_lists_every_choice() {
        let out = halfway()
            .arg("variants")
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        let text = String::from_utf8(out).unwrap();
        for c in halfway::variant::CHOICES {
            assert!(text.contains(c.name), "{}", c.name);
        }
        let one = halfway()
            .args(["variants", "squaring+gamma_sqrt"])
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        let one = String::from_utf8(one).unwrap();
        assert!(one.contains("HALFWAY_SPEC_SQUARINGS=4") && one.contains("HALFWAY_GAMMA_SQRT=1"));
    }

    /// `translate --variant` writes the variant's code, and the SPIR-V it writes is valid
    /// (spirv-val, through the suite's tool helper).
    #[test]
    fn translate_and_emit_take_a_variant() {
        let dir = tempfile::tempdir().unwrap();
        let spv = dir.path().join("schlick.spv");
        halfway()
            .args([
                "translate",
                "shaders/blinn_phong.frag",
                "--variant",
                "schlick",
                "-o",
            ])
            .arg(&spv)
            .assert()
            .success();
        let bytes = std::fs::read(&spv).unwrap();
        let words: Vec<u32> = bytes
            .chunks_exact(4)
            .map(|w| u32::from_le_bytes([w[0], w[1], w[2], w[3]]))
            .collect();
        crate::tools::spirv_val(&words);
        let wgsl = halfway()
            .args([
                "translate",
                "shaders/blinn_phong.frag",
                "--variant",
                "schlick+gamma_sqrt",
                "--to",
                "wgsl",
            ])
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        let wgsl = String::from_utf8(wgsl).unwrap();
        assert!(wgsl.contains("sqrt(") && !wgsl.contains("pow("), "{wgsl}");
        halfway()
            .args([
                "translate",
                "shaders/blinn_phong.frag",
                "--variant",
                "fast",
                "--to",
                "wgsl",
            ])
            .assert()
            .code(1);
        halfway()
            .args(["emit", "--to", "wgsl", "--variant", "exp2", "-o"])
            .arg(dir.path().join("emit"))
            .assert()
            .success();
        let emitted =
            std::fs::read_to_string(dir.path().join("emit").join("blinn_phong.frag.wgsl")).unwrap();
        assert!(emitted.contains("exp2(") && emitted.contains("log2("));
    }

    #[test]
    fn render_takes_a_variant() {
        let out = halfway()
            .args([
                "render",
                "--variant",
                "schlick+gamma_sqrt",
                "--size",
                "64x64",
                "--compare",
                "--json",
            ])
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        let json: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(json["program"], "blinn_phong (schlick+gamma_sqrt)");
        assert_eq!(json["accuracy"]["identical"]["share_within_1_lsb"], 1.0);
        halfway()
            .args(["render", "--variant", "schlick", "--backend", "cpu", "-o"])
            .arg(std::env::temp_dir().join("halfway-never.png"))
            .assert()
            .code(1);
    }
}
