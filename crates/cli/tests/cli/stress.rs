//! `halfway stress` and the stable variant: the detector on lavapipe (validation on), the
//! stable variant's guarantees as properties of the reference, the CLI's refusals.

use halfway::variant::{Forms, Robustness, Variant};
use halfway::Via;
use halfway_run::program::CompiledProgram;
use halfway_run::reference::{shade_fragment_with, ShadingInputs};
use halfway_run::scene::SceneVariant;
use halfway_run::scene::{Light, Material, Program, Scene, Specular};
use halfway_run::stress::{self, Domain, Options, StressReport, VariantReport, MODELS};
use proptest::prelude::*;
use proptest::test_runner::{FileFailurePersistence, RngSeed};

/// A small domain: every constructed region with short lists, one random case.
fn small_domain() -> Domain {
    Domain {
        seed: 9,
        random_cases: 1,
        random_records: 16,
        distances: vec![0.0, 1e-20, 1.0, 1e20],
        shininess: vec![0.0, 16.0, 1e4],
        half_angles: vec![0.0, 0.5, std::f64::consts::FRAC_PI_2],
        powers: vec![1.0, 1e30],
        colours: vec![1.0, 1e30],
        ulps: vec![-1, 1],
    }
}

fn run_small() -> StressReport {
    let mut options = Options::new(vec![
        Variant::canonical(),
        Variant::parse("stable").unwrap(),
        Variant::parse("fp16_safe").unwrap(),
    ]);
    options.domain = small_domain();
    options.validation = true;
    stress::run(&options).expect("stress runs on lavapipe")
}

fn model(name: &str) -> usize {
    MODELS.iter().position(|m| *m == name).unwrap()
}

fn point<'a>(v: &'a VariantReport, what: &str) -> &'a stress::Point {
    v.points
        .iter()
        .find(|p| p.what == what)
        .unwrap_or_else(|| panic!("{}: no failing point `{what}`", v.variant))
}

/// One lavapipe run (validation on) checks both sides of the detector: the canonical shader
/// fails where the report says it does, and the stable variants (`stable`, `fp16_safe`) fail
/// nowhere.
#[test]
fn stress_names_the_naive_failures_and_finds_none_in_stable() {
    let report = run_small();
    assert!(
        report.validation_messages.is_empty(),
        "{:?}",
        report.validation_messages
    );
    let [naive, stable, fp16_safe] = &report.variants[..] else {
        panic!("three variants expected");
    };
    let (gpu, f64_, f32_) = (model("gpu"), model("f64"), model("f32"));

    // Stable: no NaN, no Inf on the GPU nor in the f64 and f32 models, anywhere; and the
    // GPU within 1 LSB of its own f64 model on every record.
    for v in [stable, fp16_safe] {
        for m in [gpu, f64_, f32_] {
            assert_eq!(v.total.counts[m].nan, 0, "{} {}", v.variant, MODELS[m]);
            assert_eq!(v.total.counts[m].inf, 0, "{} {}", v.variant, MODELS[m]);
        }
        assert!(v.total.max_lsb[gpu].unwrap() <= stress::TOLERANCE_LSB);
        assert!(v.modes.iter().all(|m| m.model == "f16"), "{:?}", v.modes);
    }

    // Naive: the undefined points of the canonical code, as the report names them.
    for what in [
        "zero normal: normalize(0)",
        "L = -V: normalize(L + V) of the zero vector",
        "light at distance 0e0 from the point",
        "viewer at distance 0e0 from the point",
    ] {
        let p = point(naive, what);
        assert_eq!(p.outcome[f64_], "NaN", "{what}");
        assert_eq!(p.outcome[f32_], "NaN", "{what}");
        assert!(p.values[f64_].iter().any(|x| x.is_nan()));
    }
    // f32 overflows where the colours are large: the GPU writes Inf.
    let p = point(naive, "light power 1e0, colours 1e30");
    assert_eq!(p.outcome[gpu], "Inf");
    assert!(p.values[gpu].iter().any(|x| x.is_infinite()));
    assert!(naive.total.counts[gpu].inf > 0);
    // pow(0, 0) is undefined: lavapipe's is not the 1 of f64.
    let p = point(
        naive,
        "Blinn–Phong shininess 0e0, N at 1.5707963267948966 rad from H",
    );
    assert_eq!(p.outcome[gpu], "off");
    assert!(p.lsb[gpu].unwrap() > stress::TOLERANCE_LSB);
    // The smallest record of a mode is the least extreme one that shows it.
    let mode = naive
        .modes
        .iter()
        .find(|m| m.model == "f64" && m.kind == "NaN")
        .unwrap();
    let sizes: Vec<f64> = stress::Domain::records(&small_domain())
        .iter()
        .filter(|r| {
            let out = stress::reference(r, Program::BlinnPhong, &Forms::default());
            out[0].iter().any(|x| x.is_nan())
        })
        .map(|r| r.size())
        .collect();
    assert_eq!(sizes.len(), mode.records);
    assert!(sizes.iter().all(|s| *s >= mode.smallest.size()));

    let text = stress::output::markdown(&report);
    assert!(text.contains("| zero normal: normalize(0) |"), "{text}");
    assert!(text.contains("| f32 NaN/Inf |") && !text.contains("| f16 NaN/Inf |"));
    // --precision f16 shows the f16 model beside the GPU and f64.
    let f16 = StressReport {
        precision: halfway_run::reference::FloatWidth::F16,
        ..report.clone()
    };
    let text = stress::output::markdown(&f16);
    assert!(text.contains("| f16 NaN/Inf |") && !text.contains("| f32 NaN/Inf |"));
}

/// The error maps: four per variant; the stable variant's GPU maps show no NaN or Inf
/// (magenta), the canonical f16 light map does (the light's position leaves f16's range),
/// `fp16_safe`'s fewer than either.
#[test]
fn error_maps_show_where_f16_breaks_and_stable_does_not() {
    use halfway_run::compare::heatmap::NON_FINITE;
    use halfway_run::stress::maps::{self, SIZE};
    let mut options = Options::new(vec![
        Variant::canonical(),
        Variant::parse("stable").unwrap(),
        Variant::parse("fp16_safe").unwrap(),
    ]);
    options.domain = Domain {
        random_cases: 0,
        ..small_domain()
    };
    options.maps = true;
    let report = stress::run(&options).unwrap();
    let names: Vec<&str> = report.maps.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names.len(), 12, "{names:?}");
    let map = |name: &str| {
        &report
            .maps
            .iter()
            .find(|m| m.name == name)
            .unwrap_or_else(|| panic!("{name}"))
            .image
    };
    let non_finite = |name: &str| {
        map(name)
            .pixels
            .iter()
            .filter(|p| **p == NON_FINITE)
            .count()
    };
    for name in ["stable.light.gpu.png", "stable.shininess.gpu.png"] {
        assert_eq!(map(name).width, SIZE);
        assert_eq!(non_finite(name), 0, "{name}");
    }
    assert!(non_finite("canonical.light.f16.png") > 0);
    // fp16_safe's f16 light map keeps only the far end, where the light's position itself
    // leaves f16's range; the near end (the falloff past 65504) is gone.
    let (naive, stable, safe) = (
        non_finite("canonical.light.f16.png"),
        non_finite("stable.light.f16.png"),
        non_finite("fp16_safe.light.f16.png"),
    );
    println!(
        "magenta cells of the f16 light maps: canonical {naive}, stable {stable}, fp16_safe {safe}"
    );
    assert!(safe < stable && safe < naive, "{naive} {stable} {safe}");
    let png = maps::png(&report.maps[0]).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}

/// The stable variant compiles from the canonical shaders through both front ends, per
/// fragment and per vertex.
#[test]
fn stable_compiles_through_naga_and_glslang() {
    for name in [
        "stable",
        "gouraud+stable",
        "phong+stable",
        "schlick+stable",
        "fp16_safe",
        "gouraud+fp16_safe",
        "phong+fp16_safe",
        "exp2+fp16_safe",
        "schlick+fp16_safe",
        "squaring+fp16_safe",
    ] {
        let v = Variant::parse(name).unwrap();
        let scene = v.apply(&Scene::default()).unwrap();
        let defines = v.defines_for(&scene).unwrap();
        assert!(defines.iter().any(|(k, _)| k == "HALFWAY_STABLE"));
        for via in [Via::Naga, Via::Glslang] {
            CompiledProgram::canonical_with(scene.program, via, &defines)
                .unwrap_or_else(|e| panic!("{name} via {via:?}: {e}"));
        }
    }
    for bad in ["stable+rsqrt", "stable+no_renorm", "fp16_safe+rsqrt"] {
        let e = Variant::parse(bad).unwrap_err();
        assert!(e.0.contains(bad.split('+').next().unwrap()), "{e}");
    }
    let e = Variant::parse("stable+fp16_safe").unwrap_err();
    assert!(e.0.contains("robustness axis"), "{e}");
}

/// The stable HLSL variant (`HALFWAY_STABLE` in `blinn_phong.hlsl`, through glslang's HLSL
/// preprocessor) on the small domain, on lavapipe with validation on: no NaN, no Inf on the
/// GPU nor in the f64 and f32 models of `PSMain`, the GPU within 1 LSB of its own f64 model
/// everywhere, the HLSL powers (diffuse 0 with specular 1, ...) included; the canonical HLSL
/// shows the naive failures, so the detector sees the HLSL program.
#[test]
fn stress_finds_no_nan_or_inf_in_the_stable_hlsl_variant() {
    let mut options = Options::new(vec![
        Variant::canonical(),
        Variant::parse("stable").unwrap(),
    ]);
    options.program = Program::Hlsl;
    options.domain = small_domain();
    options.validation = true;
    let report = stress::run(&options).expect("stress runs the HLSL program on lavapipe");
    assert!(
        report.validation_messages.is_empty(),
        "{:?}",
        report.validation_messages
    );
    let [naive, stable] = &report.variants[..] else {
        panic!("two variants expected");
    };
    let (gpu, f64_, f32_) = (model("gpu"), model("f64"), model("f32"));
    for m in [gpu, f64_, f32_] {
        assert_eq!(stable.total.counts[m].nan, 0, "stable hlsl {}", MODELS[m]);
        assert_eq!(stable.total.counts[m].inf, 0, "stable hlsl {}", MODELS[m]);
    }
    assert!(stable.total.max_lsb[gpu].unwrap() <= stress::TOLERANCE_LSB);
    let powers = stable
        .regions
        .iter()
        .find(|r| r.region == "HLSL powers")
        .unwrap();
    assert!(powers.records > 0);
    assert_eq!(powers.max_lsb[gpu], Some(0), "{powers:?}");
    // The naive HLSL: normalize(0) is NaN in the reference, the colours of 1e30 overflow.
    let p = point(naive, "zero normal: normalize(0)");
    assert_eq!(p.outcome[f64_], "NaN");
    assert!(naive.total.counts[gpu].inf > 0, "{:?}", naive.total);
    // The HLSL reference is not the GLSL one: the separate specular power shows.
    let record = stress::Domain::records(&small_domain())
        .into_iter()
        .find(|r| r.what == "diffuse power 1e0, specular power 1e30")
        .unwrap();
    let glsl = stress::reference(&record, Program::BlinnPhong, &stable_forms())[0];
    let hlsl = stress::reference(&record, Program::Hlsl, &stable_forms())[0];
    assert_ne!(glsl, hlsl);
}

/// The stable HLSL variant on the canonical scene, on lavapipe: within 1 LSB of its own f64
/// reference on identical inputs (100% exact) and near its analytic truth, and `fp16_safe`
/// (GLSL only) refused for the HLSL program by name.
#[test]
fn stable_hlsl_keeps_the_canonical_accuracy() {
    use halfway_run::accuracy;
    let v = Variant::parse("stable").unwrap();
    let base = Scene {
        width: 96,
        height: 96,
        program: Program::Hlsl,
        ..Scene::default()
    };
    let scene = v.apply(&base).unwrap();
    let defines = v.defines_for(&scene).unwrap();
    let program = CompiledProgram::canonical_with(Program::Hlsl, Via::Glslang, &defines).unwrap();
    let mut gpu = halfway_run::vulkan::Gpu::new(&halfway_run::vulkan::GpuOptions {
        device: None,
        validation: true,
    })
    .expect("lavapipe");
    let m = accuracy::measure_with(
        &mut gpu,
        &program,
        Program::Hlsl,
        &v.forms,
        Via::Glslang,
        &scene,
    )
    .unwrap();
    let a = &m.accuracy;
    eprintln!("stable hlsl: {:?}; analytic {:?}", a.identical, a.analytic);
    assert!(a.covered_pixels > 1000, "{}", a.covered_pixels);
    assert_eq!(a.identical.pixels_compared, a.covered_pixels);
    assert_eq!(a.coverage_mismatch, 0);
    // Measured: 100% exact, as the canonical HLSL program.
    assert_eq!(
        (a.identical.max_lsb, a.identical.share_exact),
        (0, 1.0),
        "{:?}",
        a.identical
    );
    assert!(a.messages.is_empty(), "{:?}", a.messages);
    // The whole pipeline against the stable model's analytic truth, away from silhouettes
    // (the stable forms reach the vertex stage's program too, which identical inputs read
    // back rather than check). Measured on lavapipe at 96×96: 97.3% within 1 LSB, max 3 LSB.
    let analytic = &a.analytic;
    assert!(analytic.pixels_compared > 1000, "{analytic:?}");
    assert!(
        analytic.share_within_1_lsb >= 0.97 && analytic.max_lsb <= 3,
        "against the analytic truth: {analytic:?}"
    );
    for bad in ["fp16_safe", "phong+stable", "gouraud"] {
        let e = Variant::parse(bad).unwrap().apply(&base).unwrap_err();
        assert!(e.0.contains("`canonical` and `stable`"), "{bad}: {e}");
    }
}

/// The cost instrument on a few small rounds: a row for canonical, the control (canonical
/// drawn again: the same SPIR-V) and each variant, every ratio a finite positive number (no
/// timestamp missing), and the stable forms add instructions to the optimised fragment
/// stage (`fp16_safe` more than `stable`: the cross-product lobe). The pairing itself is
/// `cost_ratios_pair_the_frames_of_one_round`.
#[test]
fn cost_pairs_every_round_with_canonical() {
    use halfway_run::stress::cost::{self, Options};
    let options = Options {
        size: 64,
        rounds: 5,
        warmup: 1,
        ..Options::new()
    };
    let report = cost::run(&options).unwrap();
    let names: Vec<&str> = report.rows.iter().map(|r| r.variant.as_str()).collect();
    assert_eq!(names, ["canonical", cost::CONTROL, "stable", "fp16_safe"]);
    let [canonical, control, stable, fp16_safe] = &report.rows[..] else {
        unreachable!()
    };
    // The control is the same code as canonical, drawn apart.
    assert_eq!(control.spirv, canonical.spirv);
    for r in [control, stable, fp16_safe] {
        assert!(r.ratio.is_finite() && r.ratio > 0.0, "{r:?}");
        assert!(r.median_ms.is_finite() && r.median_ms > 0.0, "{r:?}");
    }
    assert!(canonical.spirv_opt < stable.spirv_opt, "{report:?}");
    assert!(stable.spirv_opt < fp16_safe.spirv_opt, "{report:?}");
    assert!(cost::markdown(&report).contains("| fp16_safe |"));
    let hlsl = cost::run(&Options {
        program: Program::Hlsl,
        variants: vec![Variant::parse("stable").unwrap()],
        ..options
    })
    .unwrap();
    assert!(hlsl.rows[0].spirv_opt < hlsl.rows[2].spirv_opt, "{hlsl:?}");
}

/// The ratio is taken within each round: a variant exactly twice as slow as canonical in
/// every round, on a machine whose speed swings a hundredfold from round to round, reads 2
/// with no spread. Frames paired across rounds would spread it, and the ratio of the two
/// medians is thrown by one odd round.
#[test]
fn cost_ratios_pair_the_frames_of_one_round() {
    use halfway_run::stress::cost::paired_ratios;
    let canonical = [1.0, 100.0, 10.0, 50.0, 2.0];
    let variant = canonical.map(|t| 2.0 * t);
    let paired = paired_ratios(&variant, &canonical);
    assert_eq!((paired.median, paired.q1, paired.q3), (2.0, 2.0, 2.0));
    assert_eq!(paired.ci, [2.0, 2.0]);
    // The variant fast in one round only (0.5×): the paired median keeps the typical round,
    // where the ratio of the two medians would read 5 / 10 = 0.5.
    let mut one_off = variant;
    one_off[2] = 5.0;
    let paired = paired_ratios(&one_off, &canonical);
    assert_eq!((paired.median, paired.q1, paired.q3), (2.0, 2.0, 2.0));
    assert!(paired_ratios(&[], &[]).median.is_nan());
}

/// The median's interval: for 100 values 0..99 the ranks 50 ∓ 9.8, i.e. 40 and 60.
#[test]
fn cost_median_interval_takes_the_binomial_ranks() {
    use halfway_run::stress::cost::median_interval;
    let values: Vec<f64> = (0..100).map(f64::from).collect();
    assert_eq!(median_interval(&values), [40.0, 60.0]);
    assert_eq!(median_interval(&[3.0]), [3.0, 3.0]);
    assert!(median_interval(&[]).iter().all(|x| x.is_nan()));
}

/// The built-in domain parses and covers every region the issue lists.
#[test]
fn builtin_domain_covers_every_region() {
    let records = Domain::builtin().records();
    for region in [
        "light distance",
        "viewer distance",
        "geometry",
        "normals",
        "shininess",
        "colours and powers",
        "HLSL powers",
        "random",
    ] {
        assert!(records.iter().any(|r| r.region == region), "{region}");
    }
    // Reproducible: the same domain gives the same records.
    assert_eq!(records, Domain::builtin().records());
    let bad = Domain::from_toml("d.toml", "seed = \"nine\"\n").unwrap_err();
    assert!(
        bad.message.contains("invalid stress domain"),
        "{}",
        bad.message
    );
}

fn stable_forms() -> Forms {
    Forms {
        robustness: Robustness::Stable,
        ..Forms::default()
    }
}

/// Any f32-representable magnitude from 1e-30 to 1e30 (and zero), either sign.
fn magnitude() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        8 => (-30.0..30.0f64, any::<bool>()).prop_map(|(e, neg)| {
            let x = 10f64.powf(e);
            if neg { -x } else { x }
        }),
    ]
}

fn vector() -> impl Strategy<Value = [f64; 3]> {
    [magnitude(), magnitude(), magnitude()]
}

prop_compose! {
    /// A record anywhere in f32's range: positions, normals, light, colours, shininess.
    fn anywhere()(normal in vector(), pos in vector(), light in vector(),
                  power in 0.0..1e30f64, colour in 0.0..1e30f64,
                  shininess in prop_oneof![Just(0.0), 0.0..1e4f64], phong in any::<bool>())
                  -> (ShadingInputs, Light, Material) {
        let light = Light { position: light, power, color: [colour, 1.0, 0.5], ..Light::default() };
        let material = Material {
            shininess,
            specular_model: if phong { Specular::Phong } else { Specular::BlinnPhong },
            diffuse: [colour, 0.5, 0.0],
            ..Material::default()
        };
        (ShadingInputs { normal_interp: normal, vert_pos: pos }, light, material)
    }
}

/// `x^s` over the highlight: for x in [0, 1], larger s never gives more.
fn specular(inputs: &ShadingInputs, light: &Light, material: &Material, forms: &Forms) -> f64 {
    shade_fragment_with::<f64>(inputs, light, material, forms).specular
}

proptest! {
    // A fixed seed, and failures persisted so that a regression replays on every run.
    #![proptest_config(ProptestConfig {
        rng_seed: RngSeed::Fixed(0x0009_57ab),
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct("tests/proptest-regressions/stress.txt"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn stable_is_finite_everywhere((inputs, light, material) in anywhere()) {
        for forms in [stable_forms(), forms("fp16_safe")] {
            let shades = [
                shade_fragment_with::<f64>(&inputs, &light, &material, &forms),
                shade_fragment_with::<f32>(&inputs, &light, &material, &forms),
            ];
            for shade in shades {
                prop_assert!(shade.color.iter().chain(&shade.linear).all(|v| v.is_finite() && *v >= 0.0), "{forms:?}: {:?}", shade);
            }
        }
    }

    #[test]
    fn stable_is_bounded_by_the_lights_power((inputs, light, material) in anywhere()) {
        // lambertian <= 1 and the lobe <= 1, so each channel is at most ambient +
        // (diffuse + specular) * colour * power / max(reach^2, 0.01^2), where reach is the
        // largest component of the light vector (the distance is at least that).
        // fp16_safe's bounds are tighter still: the same bound holds.
        let d = [0, 1, 2].map(|i| light.position[i] - inputs.vert_pos[i]);
        let reach = d.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(0.01);
        let big = 65504.0f64;
        for forms in [stable_forms(), forms("fp16_safe")] {
            let shade = shade_fragment_with::<f64>(&inputs, &light, &material, &forms);
            for c in 0..3 {
                let bound = material.ambient[c].min(big)
                    + (material.diffuse[c].min(big) + material.specular[c].min(big))
                        * light.color[c].min(big) * light.power.min(big) / (reach * reach);
                prop_assert!(shade.linear[c] <= bound.min(big) * (1.0 + 1e-9), "{forms:?} channel {c}: {} > {bound}", shade.linear[c]);
            }
        }
    }

    #[test]
    fn specular_is_monotone_in_shininess((inputs, light, material) in anywhere(), s1 in 0.0..1e4f64, s2 in 0.0..1e4f64) {
        let (lo, hi) = if s1 <= s2 { (s1, s2) } else { (s2, s1) };
        for forms in [Forms::default(), stable_forms(), forms("fp16_safe")] {
            let at = |s: f64| specular(&inputs, &light, &Material { shininess: s, ..material.clone() }, &forms);
            let (a, b) = (at(lo), at(hi));
            // NaN where the naive code is undefined: no order to check there.
            if a.is_finite() && b.is_finite() {
                // The naive code does not clamp N·H at 1; a dot product of unit vectors may
                // exceed it by an ULP, which a large exponent amplifies a little.
                prop_assert!(a >= b - 1e-9, "{forms:?}: s {lo} -> {a}, s {hi} -> {b}");
            }
        }
    }
}

mod cli {
    use assert_cmd::Command;

    fn halfway() -> Command {
        let mut cmd = crate::halfway();
        cmd.env("NO_COLOR", "1")
            .env("XDG_RUNTIME_DIR", std::env::temp_dir())
            .timeout(std::time::Duration::from_secs(120));
        cmd
    }

    /// Bad variants and bad domains: exit 1, a message naming what is allowed, nothing
    /// written.
    #[test]
    fn stress_refuses_bad_variants_and_domains() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out");
        for (args, says) in [
            (vec!["--variant", "gouraud"], "per-fragment"),
            (vec!["--variant", "nope"], "unknown variant"),
            (vec!["--variant", "stable+rsqrt"], "stable"),
            (
                vec!["--program", "hlsl", "--variant", "fp16_safe"],
                "`canonical` and `stable`",
            ),
            (vec!["--program", "phong"], "unknown program `phong`"),
        ] {
            let o = halfway()
                .arg("stress")
                .args(&args)
                .arg("--out")
                .arg(&out)
                .output()
                .unwrap();
            assert_eq!(o.status.code(), Some(1), "{args:?}");
            let err = String::from_utf8_lossy(&o.stderr);
            assert!(err.contains(says), "{args:?}: {err}");
            assert!(!out.exists());
        }
        let domain = dir.path().join("domain.toml");
        std::fs::write(&domain, "seed = 1\ndistances = [0.0, \"far\"]\n").unwrap();
        let o = halfway()
            .arg("stress")
            .arg("--domain")
            .arg(&domain)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(1));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("domain.toml:2:"), "{err}");
        assert!(!out.exists());
    }

    /// A run writes both files and its JSON reads back.
    #[test]
    fn stress_writes_markdown_and_json() {
        let dir = tempfile::tempdir().unwrap();
        let domain = dir.path().join("domain.toml");
        std::fs::write(
            &domain,
            "seed = 3\nrandom_cases = 1\nrandom_records = 4\ndistances = [0.0, 1.0]\nshininess = [16.0]\nhalf_angles = [0.0]\npowers = [1.0]\ncolours = [1.0]\nulps = [1]\n",
        )
        .unwrap();
        let out = dir.path().join("out");
        let o = halfway()
            .args(["stress", "--json", "--domain"])
            .arg(&domain)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(json["variants"][1]["variant"], "stable");
        assert!(out.join("stress.md").exists() && out.join("stress.json").exists());
        assert!(out.join("stable.light.gpu.png").exists());
    }
}

fn forms(name: &str) -> Forms {
    Variant::parse(name).unwrap().forms
}

/// In the f16 model on the canonical scene the canonical code is 3 8-bit codes from f64,
/// `stable` at most 2 and `fp16_safe` within the goal of 2 (`cargo test -p halfway-cli --test cli
/// f16_ -- --nocapture` prints the figures).
#[test]
fn f16_on_the_canonical_scene() {
    use halfway_run::stress::fp16::scene_codes;
    let scene = Scene::default();
    let naive = scene_codes(&scene, &Forms::default());
    let stable = scene_codes(&scene, &stable_forms());
    let safe = scene_codes(&scene, &forms("fp16_safe"));
    println!("f16 against f64 on the canonical scene: canonical {naive} LSB, stable {stable} LSB, fp16_safe {safe} LSB");
    assert_eq!(naive, 3);
    assert!(stable <= 2, "stable: {stable} LSB");
    assert!(safe <= 2, "fp16_safe: {safe} LSB");
}

/// The light-distance sweep in f16: the canonical code fails just past 256 units (distance²
/// passes 65504) and, at the canonical power, below 0.025 units (the falloff passes 65504);
/// `fp16_safe` never overflows to 6e4 units (at f16's largest power, where the light still
/// shows there), and near the point it holds until the light's offset drops below f16's
/// resolution at the point (2^-10 of 2 units).
#[test]
fn f16_sweep_finds_where_each_variant_first_fails() {
    use halfway_run::stress::fp16::sweep;
    let (naive, stable, safe) = (Forms::default(), stable_forms(), forms("fp16_safe"));
    for (name, f) in [
        ("canonical", &naive),
        ("stable", &stable),
        ("fp16_safe", &safe),
    ] {
        for power in [40.0, 65504.0] {
            println!("f16 sweep, {name}, power {power}: {:?}", sweep(f, power));
        }
    }
    let far = sweep(&naive, 65504.0).first_far_failure.unwrap();
    assert!(far > 256.0 && far < 300.0, "canonical fails from {far}");
    assert!(sweep(&naive, 40.0).first_near_failure.unwrap() > 0.02);
    let safe_far = sweep(&safe, 65504.0);
    assert_eq!(safe_far.first_far_failure, None, "{safe_far:?}");
    assert!(sweep(&safe, 40.0).first_near_failure.unwrap() < 1e-3);
    // stable's f32-sized floor overflows f16 at f16's largest power.
    assert!(sweep(&stable, 65504.0).first_far_failure.unwrap() < 2.0);
}

/// Near the highlight N·H lies within an f16 rounding of 1 and the shininess multiplies that
/// error; 1 − N·H from the cross product does not, so `fp16_safe`'s lobe error is at least
/// five times smaller than `stable`'s (which takes N·H as the canonical code does), and more
/// so the sharper the highlight.
#[test]
fn f16_highlight_from_the_cross_product_is_not_amplified_by_the_shininess() {
    use halfway_run::stress::fp16::lobe_error;
    for s in [16.0, 128.0, 1024.0] {
        let (naive, stable, safe) = (
            lobe_error(&Forms::default(), s),
            lobe_error(&stable_forms(), s),
            lobe_error(&forms("fp16_safe"), s),
        );
        println!("f16 highlight error, shininess {s}: canonical {naive:.2e}, stable {stable:.2e}, fp16_safe {safe:.2e}");
        assert!(
            safe * 5.0 <= stable,
            "shininess {s}: {safe} against {stable}"
        );
        assert!(safe <= 0.02, "shininess {s}: {safe}");
    }
}

/// In f16, distance² overflows 65504 past 256 units: the canonical code loses the light
/// there (its falloff becomes 0), the stable variant's scaled falloff keeps it to 1e4 units.
#[test]
fn f16_falloff_survives_to_ten_thousand_units_in_stable() {
    let material = Material {
        ambient: [0.0; 3],
        ..Material::default()
    };
    for d in [300.0, 1e3, 5e3, 1e4] {
        let light = Light {
            position: [0.0, 0.0, -2.0 + d],
            power: 6e4,
            ..Light::default()
        };
        let inputs = ShadingInputs {
            normal_interp: [0.0, 0.0, 1.0],
            vert_pos: [0.0, 0.0, -2.0],
        };
        let linear = |forms: &Forms| {
            shade_fragment_with::<half::f16>(&inputs, &light, &material, forms).linear[0]
        };
        let truth =
            shade_fragment_with::<f64>(&inputs, &light, &material, &Forms::default()).linear[0];
        assert_eq!(
            linear(&Forms::default()),
            0.0,
            "canonical at {d}: the light is lost"
        );
        let stable = linear(&stable_forms());
        assert!(
            stable.is_finite() && (stable - truth).abs() <= 0.02 * truth,
            "stable at {d}: {stable} against {truth}"
        );
    }
}
