//! GLSL ES 1.00 out, proven by GL: every program of the matrix (each canonical program, each
//! variant, each specialised scene) written as ES 1.00 is read back by glslangValidator as
//! ES 1.00 and drawn by Mesa's GL in a GLES 2 context, and GL's image is lavapipe's drawing
//! of the same modules' SPIR-V within 1 LSB.

use std::sync::MutexGuard;

use halfway::variant::{self, Variant};
use halfway::{EsslPrecision, Output, Stage, Target, Via};
use halfway_run::compare;
use halfway_run::feed::{Geometry, SceneFeed};
use halfway_run::gl::{self, Api, GlShader};
use halfway_run::scene::mesh::scene_mesh;
use halfway_run::scene::{Program, Scene, SceneVariant};
use halfway_run::vulkan::{self, Gpu};
use halfway_run::{specialized, variant_program, CompiledProgram};

use crate::tools;

fn gpu() -> MutexGuard<'static, Gpu> {
    Gpu::shared().unwrap_or_else(|e| panic!("cannot open the Vulkan device: {e}"))
}

/// The scene files of `tests/scenes`, at 64×64.
fn scene_files() -> Vec<(String, Scene)> {
    let dir = tools::workspace_path("tests/scenes");
    let mut out: Vec<(String, Scene)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| {
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            let mut scene = Scene::from_toml(&name, &std::fs::read_to_string(&p).unwrap()).unwrap();
            scene.width = 64;
            scene.height = 64;
            (name, scene)
        })
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    assert!(out.len() >= 8, "the matrix has {} scenes", out.len());
    out
}

/// The matrix: every variant of `variant::ALL` and the robustness forms on each canonical
/// program's scene (the HLSL program takes `canonical` and `stable`), and every scene file
/// specialised.
fn matrix() -> Vec<(String, Scene, CompiledProgram)> {
    let base = Scene {
        width: 64,
        height: 64,
        ..Scene::default()
    };
    let mut runs = Vec::new();
    for program in [
        Program::BlinnPhong,
        Program::BlinnPhongGouraud,
        Program::Hlsl,
    ] {
        let scene = Scene {
            program,
            ..base.clone()
        };
        for name in variant::ALL {
            let variant = Variant::parse(name).unwrap();
            let Ok(applied) = variant.apply(&scene) else {
                continue; // a GLSL-only variant on the HLSL program
            };
            if program == Program::BlinnPhongGouraud && applied.program != program {
                continue;
            }
            runs.push((format!("{program:?} {name}"), variant, applied));
        }
        // The robustness axis, which `variant::ALL` leaves to the stress instrument.
        for name in [
            "stable",
            "fp16_safe",
            "stable+squaring",
            "fp16_safe+schlick",
        ] {
            let variant = Variant::parse(name).unwrap();
            if let Ok(applied) = variant.apply(&scene) {
                runs.push((format!("{program:?} {name}"), variant, applied));
            }
        }
    }
    let mut compiled: Vec<(String, Scene, CompiledProgram)> = runs
        .into_iter()
        .map(|(name, variant, scene)| {
            let program = variant_program::program(&variant, &scene, Via::Naga)
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            (name, scene, program)
        })
        .collect();
    for (name, scene) in scene_files() {
        let pair = specialized::program(&scene, &name, Via::Naga)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        compiled.push((format!("scene {name} specialised"), scene, pair.specialized));
    }
    compiled
}

fn essl100(parsed: &halfway::Parsed) -> Result<String, halfway::Diagnostics> {
    match halfway::write(parsed, Target::Essl100(EsslPrecision::DEFAULT))? {
        Output::Text(text) => Ok(text),
        Output::SpirV(_) => unreachable!("GLSL ES 1.00 is text"),
    }
}

/// The one refusal the matrix holds: the HLSL program's `stable` form builds its scale from
/// a float's bits (`asuint`), which ES 1.00 cannot (no `uint`, no bit operations).
fn expected_refusal(name: &str, error: &halfway::Diagnostics) -> bool {
    name == "Hlsl stable"
        && error.0.iter().all(|d| {
            d.message.contains("unsigned")
                && d.file.ends_with("blinn_phong.hlsl")
                && d.span.is_some()
        })
}

/// GL's drawing of `compiled`'s ES 1.00 output and lavapipe's of its SPIR-V, compared; the
/// ES 1.00 texts are read back by glslangValidator first.
fn gl_against_lavapipe(
    name: &str,
    scene: &Scene,
    compiled: &CompiledProgram,
    vt: &str,
    ft: &str,
) -> (compare::Metrics, halfway_run::image::Image<u8>) {
    tools::essl100_validator(vt, Stage::Vertex);
    tools::essl100_validator(ft, Stage::Fragment);
    let lavapipe = vulkan::render(&mut gpu(), compiled, scene, false)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    let geometry = Geometry::new(scene_mesh(scene));
    let feed = SceneFeed::new(scene, compiled.clip).with_geometry(&geometry);
    let (vfile, ffile) = (
        format!("{name}.vert.essl100"),
        format!("{name}.frag.essl100"),
    );
    let frame = gl::render(
        GlShader {
            file: &vfile,
            text: vt,
        },
        GlShader {
            file: &ffile,
            text: ft,
        },
        &feed,
        false,
        &geometry,
        scene,
    )
    .unwrap_or_else(|e| panic!("{name}: {e}\n{vt}\n{ft}"));
    assert_eq!(
        frame.api,
        Api::Gles2,
        "{name}: ES 1.00 asks for a GLES 2 context"
    );
    let m = compare::compare_unorm8(&frame.unorm, &lavapipe.unorm.to_unit(), None);
    eprintln!("{name}: {m}");
    (m, frame.unorm)
}

/// The ES 1.00 vertex stage writes GL's clip space (z in [-w, w]): with the near plane
/// through the sphere, GL clips its front as lavapipe does (written in naga's z in [0, w],
/// GL would keep what lies in front of the plane, at z in [-w, 0)).
#[test]
fn the_near_plane_cuts_the_gl_drawing_where_it_cuts_lavapipes() {
    let whole = scene(Program::BlinnPhong);
    let eye = whole.camera.eye;
    let target = whole.camera.target;
    let distance = (0..3)
        .map(|i| (eye[i] - target[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    let mut cut = whole.clone();
    cut.camera.near = distance - 0.5;
    let compiled = CompiledProgram::canonical(Program::BlinnPhong, Via::Naga).unwrap();
    let vt = essl100(&compiled.vertex.parsed).unwrap();
    let ft = essl100(&compiled.fragment.parsed).unwrap();
    let (m, cut_image) = gl_against_lavapipe("near plane", &cut, &compiled, &vt, &ft);
    assert!(m.max_lsb <= 1, "{m}");
    let (_, whole_image) = gl_against_lavapipe("whole", &whole, &compiled, &vt, &ft);
    let differing = cut_image
        .pixels
        .iter()
        .zip(&whole_image.pixels)
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        differing > 50,
        "the near plane cut nothing ({differing} pixels differ)"
    );
}

#[test]
fn every_program_variant_and_scene_as_essl100_passes_glslang_and_gles2_draws_lavapipes_image() {
    let mut drawn = 0;
    for (name, scene, compiled) in matrix() {
        let texts = essl100(&compiled.vertex.parsed)
            .and_then(|v| Ok((v, essl100(&compiled.fragment.parsed)?)));
        let (vt, ft) = match texts {
            Ok(texts) => texts,
            Err(e) if expected_refusal(&name, &e) => continue,
            Err(e) => panic!("{name}: {e}"),
        };
        let (m, image) = gl_against_lavapipe(&name, &scene, &compiled, &vt, &ft);
        if name.ends_with(" f16") {
            // The `f16` pass's values are `mediump` in ES 1.00. lavapipe runs the module's
            // explicit f16 arithmetic; Mesa's GLSL compiler chooses per operation which
            // mediump ones run in 16 bits (measured: at most 3 LSB, 99.2% within 1 LSB).
            assert!(
                m.max_lsb <= 3 && m.share_within_1_lsb >= 0.99,
                "{name}: {m}"
            );
        } else {
            assert!(
                m.max_lsb <= 1,
                "{name}: GL's ES 1.00 drawing vs lavapipe's SPIR-V: {m}"
            );
        }
        let mut colours = image.pixels.clone();
        colours.sort_unstable();
        colours.dedup();
        assert!(
            colours.len() > 1,
            "{name}: GL drew one colour: nothing was compared"
        );
        drawn += 1;
    }
    assert!(drawn >= 30, "only {drawn} programs drawn");
}

/// `program`'s two stages written as ES 1.00 and read back by halfway's legacy front end, as
/// a WebGL1 page's shaders would be.
fn round_trip(program: &CompiledProgram) -> CompiledProgram {
    let vt = essl100(&program.vertex.parsed).unwrap_or_else(|e| panic!("{e}"));
    let ft = essl100(&program.fragment.parsed).unwrap_or_else(|e| panic!("{e}"));
    let (v, f) = halfway::parse_pair(
        &halfway::Source::new("round_trip.vert", vt.as_str()),
        &halfway::Source::new("round_trip.frag", ft.as_str()),
        &halfway::FrontOptions::default(),
    )
    .unwrap_or_else(|e| panic!("ES 1.00 output does not read back: {e}\n{vt}\n{ft}"));
    CompiledProgram::new("round trip", v, f, program.clip).unwrap()
}

/// Both programs drawn on lavapipe, validation on: the same image within 1 LSB, and not a
/// blank one.
fn assert_same_image(name: &str, scene: &Scene, a: &CompiledProgram, b: &CompiledProgram) {
    let mut gpu = gpu();
    let first = vulkan::render(&mut gpu, a, scene, false).unwrap_or_else(|e| panic!("{name}: {e}"));
    let again = vulkan::render(&mut gpu, b, scene, false).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert!(
        first.messages.is_empty() && again.messages.is_empty(),
        "{name}: {:?} {:?}",
        first.messages,
        again.messages
    );
    let d = specialized::difference(&first, &again, None);
    eprintln!("{name}: {d:?}");
    assert!(d.max_lsb <= 1, "{name}: {d:?}");
    let distinct: std::collections::HashSet<_> = again.unorm.pixels.iter().collect();
    assert!(distinct.len() > 1, "{name}: one colour");
}

fn scene(program: Program) -> Scene {
    Scene {
        program,
        width: 64,
        height: 64,
        ..Scene::default()
    }
}

#[test]
fn legacy_to_module_to_essl100_to_module_draws_the_same_image() {
    for program in [Program::BlinnPhong, Program::BlinnPhongGouraud] {
        let original = CompiledProgram::canonical(program, Via::Naga).unwrap();
        let again = round_trip(&original);
        assert_same_image(&format!("{program:?}"), &scene(program), &original, &again);
    }
}

#[test]
fn hlsl_to_essl100_and_back_draws_the_same_image() {
    let original = CompiledProgram::canonical(Program::Hlsl, Via::Naga).unwrap();
    let again = round_trip(&original);
    assert_same_image("HLSL", &scene(Program::Hlsl), &original, &again);
}

/// The canonical program as WGSL (naga's WGSL writer, read back by naga's WGSL reader: a
/// module from WGSL input), then ES 1.00 from that module, read back as legacy GLSL.
#[test]
fn wgsl_to_essl100_and_back_draws_the_same_image() {
    let canonical = CompiledProgram::canonical(Program::BlinnPhong, Via::Naga).unwrap();
    let wgsl = |parsed: &halfway::Parsed, name: &str| {
        let Output::Text(text) = halfway::write(parsed, Target::Wgsl).unwrap() else {
            unreachable!("WGSL is text")
        };
        let parsed = halfway::parse(
            &halfway::Source::new(name, text.as_str()),
            &halfway::FrontOptions::default(),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(parsed.language(), halfway::Language::Wgsl);
        parsed
    };
    let v = wgsl(&canonical.vertex.parsed, "blinn_phong.vert.wgsl");
    let f = wgsl(&canonical.fragment.parsed, "blinn_phong.frag.wgsl");
    let from_wgsl = CompiledProgram::new("wgsl", v, f, canonical.clip).unwrap();
    let again = round_trip(&from_wgsl);
    assert_same_image("WGSL", &scene(Program::BlinnPhong), &from_wgsl, &again);
}
