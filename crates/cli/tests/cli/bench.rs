//! The variant mechanism (`halfway::variant`), the benchmark's decisions on constructed
//! inputs (`halfway_run::bench::pareto`) and `halfway bench --quick`'s report (every variant
//! against its reference is `variants.rs`). Nothing here checks a timing.

use halfway_run::scene::SceneVariant;

use halfway::variant::{self, Variant};
use halfway::Via;
use halfway_run::bench::pareto::{self, Point};
use halfway_run::scene::Scene;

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
        let columns = csv.lines().next().unwrap().split(',').count();
        for line in csv.lines() {
            assert_eq!(line.split(',').count(), columns, "{line}");
        }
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
                // NaN and Inf are counted on the row's RGBA32F draw (8-bit targets hold none).
                let float = &r["float"];
                assert_eq!(
                    (float["nan_count"].as_u64(), float["inf_count"].as_u64()),
                    (Some(0), Some(0)),
                    "{r}"
                );
                assert_eq!(r["coverage_mismatch"].as_u64(), Some(0), "{r}");
                assert!(r["timing"]["median_ms"].as_f64().unwrap() > 0.0);
                assert_eq!(r["timing"]["frames"].as_u64(), Some(3));
                let line = format!("| {} |", r["variant"].as_str().unwrap());
                assert!(table.contains(&line), "{line} not in the table");
            }
            let canonical = at.iter().find(|r| r["variant"] == "canonical").unwrap();
            let recs: Vec<&serde_json::Value> = json["recommendations"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|r| r["size"] == size)
                .collect();
            let budgets: Vec<u64> = recs
                .iter()
                .map(|r| r["budget_lsb"].as_u64().unwrap())
                .collect();
            assert_eq!(budgets, [0, 1, 4]);
            // Canonical is within every budget of itself (0 LSB at these sizes), so every
            // budget has a recommendation: a missing one is a bug, not a lean result.
            let canonical_lsb = canonical["canonical"]["max_lsb"].as_u64().unwrap();
            assert_eq!(canonical_lsb, 0, "{canonical}");
            // What the canonical program draws is the canonical image a swap is measured
            // from: itself at 0, and, since that image is 0 codes off the f64 one here, every
            // row exactly as far from it as from the f64 image.
            for r in &at {
                assert_eq!(
                    r["canonical_render_lsb"].as_u64(),
                    r["canonical"]["max_lsb"].as_u64(),
                    "{r}"
                );
            }
            assert!(at
                .iter()
                .any(|r| r["canonical_render_lsb"].as_u64() > Some(1)));
            for rec in recs {
                let budget = rec["budget_lsb"].as_u64().unwrap();
                let name = rec["variant"]
                    .as_str()
                    .unwrap_or_else(|| panic!("no variant within {budget} LSB: {rec}"));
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
