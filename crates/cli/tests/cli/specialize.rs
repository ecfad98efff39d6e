//! The specialisation pass (`halfway::specialize`): what it folds and removes, that every
//! target's output passes the independent checkers, that overrides and spec constants take
//! their values, that bad scene input is located, and that the specialised pair draws the
//! generic pair's image on lavapipe.

use halfway::specialize::{self, stats, Constant, Specialization};
use halfway::{FrontOptions, Parsed, Source, Target};

use crate::tools;

fn constant(name: &str, value: &[f64]) -> Constant {
    Constant {
        name: name.into(),
        value: value
            .iter()
            .copied()
            .map(halfway::value::Scalar::Float)
            .collect(),
        origin: None,
    }
}

fn canonical_pair() -> (Parsed, Parsed) {
    let source = |n: &str| halfway::shaders::find(n).unwrap().source();
    halfway::parse_pair(
        &source("blinn_phong.vert"),
        &source("blinn_phong.frag"),
        &FrontOptions::default(),
    )
    .unwrap()
}

fn text(parsed: &Parsed, target: Target) -> String {
    halfway::write(parsed, target)
        .unwrap()
        .as_text()
        .unwrap()
        .to_owned()
}

/// The naga-only part: fixing `mode` to Blinn–Phong removes the Phong branch (no `reflect`
/// left), and the uniform leaves the block; the values the scene leaves alone stay uniforms.
#[test]
fn fixing_mode_removes_the_phong_branch_and_the_member() {
    let (_, frag) = canonical_pair();
    let spec = Specialization {
        constants: vec![constant("mode", &[0.0])],
    };
    let (special, report) = specialize::specialize_reported(&frag, &spec, true).unwrap();
    let wgsl = text(&special, Target::Wgsl);
    assert!(text(&frag, Target::Wgsl).contains("reflect("));
    assert!(!wgsl.contains("reflect("), "{wgsl}");
    assert!(wgsl.contains("lightPos"), "{wgsl}");
    assert!(special.interface().uniform("mode").is_none());
    assert!(special.interface().uniform("lightPos").is_some());
    assert!(report.removed.branches >= 1, "{report:?}");
    assert_eq!(report.folded_uniforms, ["mode"]);
    tools::wgsl_roundtrip(&wgsl);
}

/// A zero specular colour removes the whole specular term: no `pow` of the highlight, the
/// member gone, the shininess no longer read.
#[test]
fn zero_specular_removes_the_specular_term() {
    let (_, frag) = canonical_pair();
    let spec = Specialization {
        constants: vec![
            constant("mode", &[0.0]),
            constant("specColor", &[0.0, 0.0, 0.0]),
        ],
    };
    let special = specialize::specialize(&frag, &spec).unwrap();
    let wgsl = text(&special, Target::Wgsl);
    // The gamma `pow` stays (screenGamma is dynamic here); the highlight's goes.
    assert_eq!(wgsl.matches("pow(").count(), 1, "{wgsl}");
    assert!(special.interface().uniform("shininess").is_none(), "{wgsl}");
    tools::wgsl_roundtrip(&wgsl);
}

#[test]
fn overrides_take_values_and_leave_no_override() {
    let source = Source::new(
        "fog.wgsl",
        b"override gain: f32 = 1.0;\noverride use_fog: bool;\n@fragment fn main() -> @location(0) vec4<f32> {\n    var c = vec4<f32>(0.5) * gain;\n    if use_fog { c = c * 0.25; }\n    return c;\n}\n".to_vec(),
    );
    let parsed = halfway::parse(&source, &FrontOptions::default()).unwrap();
    let spec = Specialization {
        constants: vec![constant("use_fog", &[0.0]), constant("gain", &[2.0])],
    };
    let special = specialize::specialize(&parsed, &spec).unwrap();
    let wgsl = text(&special, Target::Wgsl);
    assert!(
        !wgsl.contains("override") && !wgsl.contains("if "),
        "{wgsl}"
    );
    // `vec4(0.5) * gain` with gain = 2 folds to ones: the value taken, not the default 1
    // (which gives 0.5) or the override left for later.
    assert!(wgsl.contains("const gain: f32 = 2f;"), "{wgsl}");
    assert!(
        wgsl.contains("var c: vec4<f32> = vec4<f32>(1f, 1f, 1f, 1f);"),
        "{wgsl}"
    );
    assert!(!wgsl.contains("0.5f"), "{wgsl}");
    tools::wgsl_roundtrip(&wgsl);
    // Without a value for `use_fog` (it has no default) the error says what to do.
    let err = specialize::specialize(&parsed, &Specialization::default()).unwrap_err();
    assert!(err.to_string().contains("use_fog"), "{err}");
}

#[test]
fn glsl_constant_id_to_spirv_validates() {
    let source = Source::new(
        "spec.frag",
        b"#version 450\nlayout(constant_id = 3) const float k = 1.0;\nlayout(location = 0) out vec4 color;\nvoid main() { color = vec4(k, 0.0, 0.0, 1.0); }\n".to_vec(),
    );
    let parsed = halfway::parse(&source, &FrontOptions::default()).unwrap();
    for name in ["k", "3"] {
        let spec = Specialization {
            constants: vec![constant(name, &[0.5])],
        };
        let special = specialize::specialize(&parsed, &spec).unwrap();
        assert!(special.module().overrides.is_empty());
        let words = match halfway::write(&special, Target::SpirV).unwrap() {
            halfway::Output::SpirV(w) => w,
            halfway::Output::Text(_) => unreachable!(),
        };
        tools::spirv_val(&words);
    }
}

#[test]
fn wrong_names_and_lengths_are_errors() {
    let (vert, frag) = canonical_pair();
    let bad = |c: Constant| {
        specialize::specialize_pair(&vert, &frag, &Specialization { constants: vec![c] })
            .unwrap_err()
            .to_string()
    };
    assert!(bad(constant("nope", &[1.0])).contains("neither a uniform nor an override"));
    assert!(bad(constant("lightPos", &[1.0, 2.0])).contains("3 components"));
    assert!(bad(constant("mode", &[0.5])).contains("an int takes a whole number"));
    assert!(bad(constant("lightPower", &[f64::NAN])).contains("takes a finite number"));
}

/// A legacy pair whose fragment stage reads the `fog` varying only where `useFog` is 1:
/// fixing it to 0 removes the varying from both stages and `inputFog`, the attribute only it
/// carried, from the vertex stage; `color` and `inputPosition` stay. Every stage in SPIR-V
/// passes spirv-val and in GLSL glslangValidator.
#[test]
fn an_unread_varying_and_its_attribute_leave_the_pair() {
    let vert = Source::new(
        "fog.vert",
        b"attribute vec3 inputPosition;\nattribute float inputFog;\nattribute vec3 inputColor;\nvarying float fog;\nvarying vec3 color;\nvoid main() {\n    fog = inputFog * 0.5;\n    color = inputColor;\n    gl_Position = vec4(inputPosition, 1.0);\n}\n".to_vec(),
    );
    let frag = Source::new(
        "fog.frag",
        b"precision mediump float;\nuniform int useFog;\nuniform vec3 fogColor;\nvarying float fog;\nvarying vec3 color;\nvoid main() {\n    vec3 c = color;\n    if (useFog == 1) {\n        c = mix(c, fogColor, fog);\n    }\n    gl_FragColor = vec4(c, 1.0);\n}\n".to_vec(),
    );
    let (vert, frag) = halfway::parse_pair(&vert, &frag, &FrontOptions::default()).unwrap();
    let names = |p: &Parsed| {
        let i = p.interface();
        (
            i.varyings
                .iter()
                .map(|v| v.name.clone())
                .collect::<Vec<_>>(),
            i.attributes
                .iter()
                .map(|a| a.name.clone())
                .collect::<Vec<_>>(),
        )
    };
    assert_eq!(names(&frag).0, ["fog", "color"]);
    let fixed = |value: f64| Specialization {
        constants: vec![constant("useFog", &[value])],
    };
    // With fog on, the varying is read: nothing leaves.
    let ((v, rv), (f, _)) =
        specialize::specialize_pair_reported(&vert, &frag, &fixed(1.0)).unwrap();
    assert_eq!((names(&v), names(&f).0), (names(&vert), names(&frag).0));
    assert!(rv.removed_varyings.is_empty() && rv.removed_attributes.is_empty());
    let ((v, rv), (f, rf)) =
        specialize::specialize_pair_reported(&vert, &frag, &fixed(0.0)).unwrap();
    assert_eq!(rv.removed_varyings, ["fog"]);
    assert_eq!(rf.removed_varyings, ["fog"]);
    assert_eq!(rv.removed_attributes, ["inputFog"]);
    assert_eq!(
        names(&v),
        (
            vec!["color".to_owned()],
            vec!["inputPosition".to_owned(), "inputColor".to_owned()]
        )
    );
    assert_eq!(names(&f).0, ["color"]);
    // The modules agree with their interface maps: the varying and the attribute are gone
    // from the code, not only from the maps.
    let vs = stats::counts(&v).unwrap();
    let fs = stats::counts(&f).unwrap();
    assert_eq!(
        (vs.varyings, vs.attributes, fs.varyings),
        (1, 2, 1),
        "{vs:?} {fs:?}"
    );
    let vertex_wgsl = text(&v, Target::Wgsl);
    assert!(
        !vertex_wgsl.contains("inputFog") && !vertex_wgsl.contains("fog"),
        "{vertex_wgsl}"
    );
    tools::wgsl_roundtrip(&vertex_wgsl);
    tools::wgsl_roundtrip(&text(&f, Target::Wgsl));
    for (parsed, stage) in [(&v, halfway::Stage::Vertex), (&f, halfway::Stage::Fragment)] {
        match halfway::write(parsed, Target::SpirV).unwrap() {
            halfway::Output::SpirV(words) => tools::spirv_val(&words),
            halfway::Output::Text(_) => unreachable!(),
        }
        let glsl = text(parsed, Target::Glsl(halfway::GlslVersion::DEFAULT));
        tools::glslang_validator(&glsl, stage);
    }
}

mod scenes {
    use super::*;
    use halfway_run::scene::Scene;
    use halfway_run::specialized;
    use halfway_run::uniforms::ClipDepth;

    fn scene_error(toml: &str) -> String {
        let scene = Scene::from_toml("s.toml", toml).unwrap();
        let (vert, frag) = canonical_pair();
        let spec = specialized::specialization(
            &scene,
            "s.toml",
            &[&vert, &frag],
            ClipDepth::MinusOneToOne,
        );
        let err = match spec {
            Err(d) => d,
            Ok(spec) => specialize::specialize_pair(&vert, &frag, &spec).unwrap_err(),
        };
        err.render(toml, false)
    }

    #[test]
    fn scene_errors_point_into_the_scene_file() {
        let e = scene_error("width = 64\ndynamic = [\"lightPosition\"]\n");
        assert!(
            e.contains("s.toml:2:12") && e.contains("lightPosition"),
            "{e}"
        );
        let e = scene_error("[constants]\nlightPos = [1.0, 2.0]\n");
        assert!(
            e.contains("s.toml:2:12") && e.contains("3 components"),
            "{e}"
        );
        let e = scene_error("[constants]\nfog = 1.0\n");
        assert!(e.contains("s.toml:2:7") && e.contains("`fog`"), "{e}");
        let e = scene_error("[constants]\nmode = \"phong\"\n");
        assert!(e.contains("s.toml:2:8"), "{e}");
    }

    /// `dynamic = ["lightPos"]`: the one uniform left, packed at offset 0 of a 16-byte block
    /// (the vertex stage reads nothing of the shared block any more), and still a uniform.
    #[test]
    fn dynamic_light_keeps_one_uniform_packed_from_zero() {
        let scene = Scene::from_toml("d.toml", "dynamic = [\"lightPos\"]\n").unwrap();
        let pair = specialized::program(&scene, "d.toml", halfway::Via::Naga).unwrap();
        let frag = pair.specialized.fragment.interface();
        let (block, member) = frag.uniform("lightPos").unwrap();
        assert_eq!(
            (block.size, block.members.len(), member.offset),
            (16, 1, 0),
            "{block:?}"
        );
        assert!(pair
            .specialized
            .vertex
            .interface()
            .uniform_blocks
            .is_empty());
        let wgsl = text(&pair.specialized.fragment.parsed, Target::Wgsl);
        assert!(wgsl.contains("var<uniform>"), "{wgsl}");
    }

    pub(super) fn ambient_only() -> Scene {
        let path = &crate::tools::workspace_path("tests/scenes/ambient_only.toml");
        Scene::from_toml("ambient_only.toml", &std::fs::read_to_string(path).unwrap()).unwrap()
    }

    /// `ambient_only.toml` (zero diffuse and specular colours): the colour no longer depends
    /// on the surface, so both varyings leave both stages, `inputNormal` leaves the vertex
    /// stage, `inputPosition` (which feeds `gl_Position`) stays, and the interface maps the
    /// runners feed from say the same as the code.
    #[test]
    fn ambient_only_drops_both_varyings_and_the_normal_attribute() {
        let pair =
            specialized::program(&ambient_only(), "ambient_only.toml", halfway::Via::Naga).unwrap();
        let count = |c: &halfway_run::program::CompiledProgram| {
            let (v, f) = (
                stats::counts(&c.vertex.parsed).unwrap(),
                stats::counts(&c.fragment.parsed).unwrap(),
            );
            (v.varyings, f.varyings, v.attributes)
        };
        assert_eq!(count(&pair.generic), (2, 2, 2));
        assert_eq!(count(&pair.specialized), (0, 0, 1));
        let vertex = pair.specialized.vertex.interface();
        assert!(
            vertex.varyings.is_empty() && pair.specialized.fragment.interface().varyings.is_empty()
        );
        let attributes: Vec<&str> = vertex.attributes.iter().map(|a| a.name.as_str()).collect();
        assert_eq!(attributes, ["inputPosition"]);
        let [rv, rf] = &pair.reports;
        assert_eq!(rv.removed_attributes, ["inputNormal"]);
        for r in [rv, rf] {
            assert_eq!(r.removed_varyings, ["normalInterp", "vertPos"], "{r:?}");
        }
    }

    /// The canonical scene, every uniform fixed: the goal of the issue (at most 0.6 of the
    /// generic SPIR-V instruction count for the fragment shader).
    #[test]
    fn canonical_fragment_meets_the_instruction_goal() {
        let pair =
            specialized::program(&Scene::default(), "canonical", halfway::Via::Naga).unwrap();
        let g = stats::counts(&pair.generic.fragment.parsed).unwrap();
        let s = stats::counts(&pair.specialized.fragment.parsed).unwrap();
        let ratio = s.spirv_instructions.unwrap() as f64 / g.spirv_instructions.unwrap() as f64;
        assert!(ratio <= 0.6, "{g:?} -> {s:?}: {ratio:.2}");
        assert_eq!(s.uniform_bytes, 0, "{s:?}");
    }
}

/// The scene matrix under `tests/scenes/`, each rendered on lavapipe (validation on) with the
/// generic and the specialised pair.
#[path = "specialize_matrix.rs"]
mod matrix;

/// The HLSL program tests `light.diffusePower > 0` (glslang's legalisation inlines
/// `GetPointLight`, so the test reads a loaded struct): fixing the light folds it away.
#[test]
fn hlsl_light_power_test_folds_away() {
    let scene = halfway_run::scene::Scene {
        program: halfway_run::scene::Program::Hlsl,
        ..Default::default()
    };
    let pair = halfway_run::specialized::program(&scene, "hlsl", halfway::Via::Glslang).unwrap();
    let generic = text(&pair.generic.fragment.parsed, Target::Wgsl);
    let wgsl = text(&pair.specialized.fragment.parsed, Target::Wgsl);
    assert!(generic.contains(".diffusePower > 0f"), "{generic}");
    assert!(!wgsl.contains("diffusePower"), "{wgsl}");
    tools::wgsl_roundtrip(&wgsl);
}

mod cli {
    use assert_cmd::Command;

    fn halfway() -> Command {
        let mut cmd = crate::halfway();
        cmd.env("NO_COLOR", "1")
            .timeout(std::time::Duration::from_secs(60));
        cmd
    }

    fn root() -> &'static std::path::Path {
        crate::tools::workspace_root()
    }

    #[test]
    fn specialize_writes_a_valid_pair_and_its_report() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out");
        let run = halfway()
            .current_dir(root())
            .args(["specialize", "--scene", "tests/scenes/no_specular.toml"])
            .args([
                "shaders/blinn_phong.vert",
                "shaders/blinn_phong.frag",
                "--to",
                "spv",
                "--report",
                "-o",
            ])
            .arg(&out)
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&run.stdout);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        assert!(
            stdout.contains("SPIR-V instructions") && stdout.contains("specColor"),
            "{stdout}"
        );
        for stage in ["vert", "frag"] {
            let bytes = std::fs::read(out.join(format!("blinn_phong.{stage}.spv"))).unwrap();
            let words: Vec<u32> = bytes
                .chunks_exact(4)
                .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect();
            crate::tools::spirv_val(&words);
        }
    }

    #[test]
    fn specialize_json_and_constants_on_overrides() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("k.wgsl");
        std::fs::write(&input, "override k: f32;\n@fragment fn main() -> @location(0) vec4<f32> { return vec4<f32>(k); }\n").unwrap();
        let out = dir.path().join("k.out.wgsl");
        let run = halfway()
            .arg("specialize")
            .arg(&input)
            .args(["--constant", "k=0.25", "--json", "-o"])
            .arg(&out)
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let json: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
        assert_eq!(json[0]["folded_overrides"][0], "k");
        let wgsl = std::fs::read_to_string(&out).unwrap();
        assert!(
            wgsl.contains("0.25") && !wgsl.contains("override"),
            "{wgsl}"
        );
        crate::tools::wgsl_roundtrip(&wgsl);
    }

    #[test]
    fn specialize_bad_scene_exits_one_and_writes_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let scene = dir.path().join("bad.toml");
        std::fs::write(&scene, "dynamic = [\"lightPos\", \"lihgtColor\"]\n").unwrap();
        let out = dir.path().join("out");
        let run = halfway()
            .current_dir(root())
            .arg("specialize")
            .arg("--scene")
            .arg(&scene)
            .args([
                "shaders/blinn_phong.vert",
                "shaders/blinn_phong.frag",
                "--to",
                "wgsl",
                "-o",
            ])
            .arg(&out)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(1), "{stderr}");
        assert!(
            stderr.contains("bad.toml:1:24") && stderr.contains("lihgtColor"),
            "{stderr}"
        );
        assert!(!out.exists());
    }
}
/// The HLSL program with `hlsl_ambient_only.toml`: glslang's optimiser writes its sums as
/// `fma`, so `fma(0, x, c) = c` is what makes the colour constant; then both varyings leave
/// (each stage names them its own way) and `input_normal` leaves the vertex stage.
#[test]
fn hlsl_ambient_only_drops_both_varyings_and_the_normal_attribute() {
    let path = &crate::tools::workspace_path("tests/scenes/hlsl_ambient_only.toml");
    let scene =
        halfway_run::scene::Scene::from_toml("h.toml", &std::fs::read_to_string(path).unwrap())
            .unwrap();
    let pair = halfway_run::specialized::program(&scene, "h.toml", halfway::Via::Glslang).unwrap();
    let count = |c: &halfway_run::program::CompiledProgram| {
        let (v, f) = (
            stats::counts(&c.vertex.parsed).unwrap(),
            stats::counts(&c.fragment.parsed).unwrap(),
        );
        (v.varyings, f.varyings, v.attributes)
    };
    assert_eq!(count(&pair.generic), (2, 2, 2));
    assert_eq!(count(&pair.specialized), (0, 0, 1));
    let [rv, rf] = &pair.reports;
    assert_eq!(rv.removed_varyings.len(), 2, "{rv:?}");
    assert_eq!(
        rf.removed_varyings,
        ["input_viewPos", "input_normal"],
        "{rf:?}"
    );
    assert_eq!(rv.removed_attributes, ["input_normal"], "{rv:?}");
    assert!(!text(&pair.specialized.fragment.parsed, Target::Wgsl).contains("fma("));
}
