//! The Vulkan smoke tests: every canonical program through every compile path, drawn on
//! lavapipe with the validation layer on, against the f64 reference.
//!
//! A missing driver or layer fails these tests with the package to install; nothing here
//! skips. Tests of the glslang paths need the `glslang` feature, tests of the binary the
//! `cli` feature (both default).

use std::sync::MutexGuard;

use halfway::Via;
use halfway_run::accuracy::{self, Measured};
use halfway_run::reference::{self, ShadingInputs};
use halfway_run::scene::{Program, Scene};
use halfway_run::uniforms::ClipDepth;
use halfway_run::vulkan::{self, probe::as_uploaded, Gpu, GpuOptions};
use halfway_run::CompiledProgram;

/// The process's shared lavapipe device, validation on.
fn gpu() -> MutexGuard<'static, Gpu> {
    Gpu::shared().unwrap_or_else(|e| panic!("cannot open the Vulkan device: {e}"))
}

fn scene(program: Program, size: u32) -> Scene {
    Scene {
        width: size,
        height: size,
        program,
        ..Scene::default()
    }
}

fn compile(program: Program, via: Via) -> CompiledProgram {
    CompiledProgram::canonical(program, via)
        .unwrap_or_else(|e| panic!("{program:?} via {via:?}: {e}"))
}

fn measure(program: Program, via: Via, size: u32) -> Measured {
    let compiled = compile(program, via);
    accuracy::measure(&mut gpu(), &compiled, program, via, &scene(program, size))
        .unwrap_or_else(|e| panic!("{program:?} via {via:?}: {e}"))
}

/// What a program is held to on identical inputs: the README's and the rendering guide's
/// accuracy table. The 8-bit image is judged by codes; the RGBA32F image as floats (every
/// channel, unclamped: an error above 1.0 or below half a code shows there).
struct Bound {
    /// Largest 8-bit code difference from the correctly rounded reference.
    max_lsb: u32,
    /// Least share of covered pixels whose three codes are the correctly rounded ones.
    share_exact: f64,
    /// Largest |f32 − f64| on the RGBA32F attachment.
    max_abs_f32: f64,
    /// Largest error in f32 spacings at the truth (`compare::ulp_error`).
    max_ulp: f64,
}

/// A per-fragment program (`blinn_phong`, `hlsl`): the README's "100% of pixels exact,
/// RGBA32F max error 2.5e-6" (its command, `halfway render --shader blinn_phong --compare`,
/// draws 256×256). Measured on lavapipe: at 256×256 max abs 2.48e-6, 30.2 ULP; at 64×64
/// 2.14e-6, 24.2 ULP.
const PER_FRAGMENT: Bound = Bound {
    max_lsb: 0,
    share_exact: 1.0,
    max_abs_f32: 2.5e-6,
    max_ulp: 32.0,
};

/// The Gouraud program at 64×64 (the reference interpolates vertex colours with weights
/// recovered from the capture). Measured on lavapipe: 100% exact, max abs 4.53e-6, 182 ULP.
const GOURAUD: Bound = Bound {
    max_lsb: 0,
    share_exact: 1.0,
    max_abs_f32: 5e-6,
    max_ulp: 192.0,
};

/// The Gouraud program at 256×256, the rendering guide's "100% within 1 LSB, 99.994% exact,
/// max 1 LSB, RGBA32F 3.4e-5". Measured on lavapipe: 99.9939% exact, max abs 3.4004e-5,
/// 570 ULP.
const GOURAUD_256: Bound = Bound {
    max_lsb: 1,
    share_exact: 0.99993,
    max_abs_f32: 3.5e-5,
    max_ulp: 600.0,
};

/// The per-fragment program in the shaders' Phong mode at 64×64. Measured on lavapipe:
/// 100% exact, max abs 1.14e-6, 77.0 ULP.
const PHONG_MODE: Bound = Bound {
    max_lsb: 0,
    share_exact: 1.0,
    max_abs_f32: 1.2e-6,
    max_ulp: 80.0,
};

/// The Gouraud program in Phong mode at 64×64. Measured on lavapipe: 100% exact, max abs
/// 4.53e-6, 300 ULP.
const GOURAUD_PHONG_MODE: Bound = Bound {
    max_lsb: 0,
    share_exact: 1.0,
    max_abs_f32: 5e-6,
    max_ulp: 320.0,
};

fn bound(program: Program) -> &'static Bound {
    match program {
        Program::BlinnPhongGouraud => &GOURAUD,
        Program::BlinnPhong | Program::Hlsl => &PER_FRAGMENT,
    }
}

/// No validation message, nothing non-finite, every covered pixel compared, and the image
/// within `want`.
fn assert_identical_inputs(m: &Measured, want: &Bound) {
    let a = &m.accuracy;
    let what = format!(
        "{} ({})",
        a.program,
        serde_json::to_string(a).unwrap_or_default()
    );
    assert!(
        a.messages.is_empty(),
        "validation messages for {what}: {:#?}",
        a.messages
    );
    assert!(a.covered_pixels > 1000, "too few covered pixels for {what}");
    assert_eq!(a.coverage_mismatch, 0, "{what}");
    // NaN and Inf are counted where a target can hold them: the RGBA32F one.
    assert_eq!(a.identical_f32.non_finite(), Some(0), "{what}");
    let unorm = &a.identical;
    assert_eq!(unorm.reference_nonfinite, 0, "{what}");
    assert_eq!(unorm.pixels_compared, a.covered_pixels, "{what}");
    assert!(
        unorm.max_lsb <= want.max_lsb && unorm.share_exact >= want.share_exact,
        "UNORM8 beyond max {} LSB / {} exact: {what}",
        want.max_lsb,
        want.share_exact
    );
    let float = halfway_run::compare::float_error(&m.frame.float, &m.reference, Some(&m.covered));
    eprintln!("{}: RGBA32F {float:?}", a.program);
    assert_eq!(float.pixels_compared, a.covered_pixels, "{what}");
    assert_eq!(float.nonfinite, 0, "non-finite RGBA32F output for {what}");
    assert!(
        float.max_abs <= want.max_abs_f32 && float.max_ulp <= want.max_ulp,
        "RGBA32F {float:?} beyond max abs {:e} / {} ULP: {what}",
        want.max_abs_f32,
        want.max_ulp
    );
}

/// The whole pipeline against the analytic ray cast, away from silhouettes: tessellation
/// and rasterization cost a few LSB (measured at 64×64: 98.0% within 1 LSB, max 3 LSB). A
/// flipped or mirrored image fails this by far.
fn assert_analytic_close(m: &Measured) {
    let a = &m.accuracy.analytic;
    assert!(a.pixels_compared > 1000);
    assert!(
        a.share_within_1_lsb >= 0.95 && a.max_lsb <= 8,
        "{}: {a:?}",
        m.accuracy.program
    );
}

#[test]
fn render_blinn_phong_naga_identical_inputs() {
    let m = measure(Program::BlinnPhong, Via::Naga, 256);
    assert_identical_inputs(&m, bound(Program::BlinnPhong));
    assert_analytic_close(&m);
}

#[test]
fn render_blinn_phong_glslang_identical_inputs() {
    let m = measure(Program::BlinnPhong, Via::Glslang, 64);
    assert_identical_inputs(&m, bound(Program::BlinnPhong));
    assert_analytic_close(&m);
}

#[test]
fn render_gouraud_naga_identical_inputs() {
    let m = measure(Program::BlinnPhongGouraud, Via::Naga, 256);
    assert_identical_inputs(&m, &GOURAUD_256);
    // Gouraud interpolates colours: far from the per-fragment truth in the highlight
    // (measured: max 33 LSB), but the same picture.
    assert!(
        m.accuracy.analytic.psnr_db > 25.0,
        "{:?}",
        m.accuracy.analytic
    );
}

#[test]
fn render_gouraud_glslang_identical_inputs() {
    let m = measure(Program::BlinnPhongGouraud, Via::Glslang, 64);
    assert_identical_inputs(&m, bound(Program::BlinnPhongGouraud));
    // As on the naga path: far from the per-fragment truth in the highlight, the same picture.
    assert!(
        m.accuracy.analytic.psnr_db > 25.0,
        "{:?}",
        m.accuracy.analytic
    );
}

#[test]
fn render_hlsl_glslang_identical_inputs() {
    let m = measure(Program::Hlsl, Via::Glslang, 64);
    assert_identical_inputs(&m, bound(Program::Hlsl));
    assert_analytic_close(&m);
}

/// GL's picture, the right way up: the light at view-space (1, 1, 1) lights the upper right
/// of the sphere, and the plane below the sphere fills the bottom rows.
#[test]
fn render_orientation_is_gl() {
    let program = compile(Program::BlinnPhong, Via::Naga);
    let s = scene(Program::BlinnPhong, 64);
    let frame = vulkan::render(&mut gpu(), &program, &s, false).unwrap_or_else(|e| panic!("{e}"));
    assert!(frame.messages.is_empty(), "{:#?}", frame.messages);
    let red = |x: u32, y: u32| frame.float.get(x, y)[0];
    // The sphere spans about x, y in 16..48; compare points at ±8 px from its centre.
    let (upper_right, lower_left) = (red(40, 24), red(24, 40));
    assert!(
        upper_right > lower_left + 0.2,
        "upper right {upper_right}, lower left {lower_left}"
    );
    let background = s.background.map(|c| c as f32);
    assert_eq!(
        frame.float.get(2, 2),
        background,
        "top-left corner must be background"
    );
    assert_ne!(
        frame.float.get(2, 62),
        background,
        "bottom-left corner must be the plane"
    );
}

// The naga/glslang and ash/wgpu agreement tests are `smoke::*` (crates/cli/tests/cli/smoke.rs), on
// `halfway_run::smoke`'s `assert_paths_agree`.

/// The framebuffer's sRGB encoding on top of the shader's own gamma: the shader's output
/// treated as linear, as `compare_srgb8` models it, held to the f64 reference on identical
/// inputs (what the fragment stage received), encoded with the sRGB curve: every covered
/// pixel within 1 LSB (Vulkan lets an sRGB store round either way).
#[test]
fn render_srgb_attachment_encodes() {
    let program = compile(Program::BlinnPhong, Via::Naga);
    let s = scene(Program::BlinnPhong, 64);
    let mut gpu = gpu();
    let frame = vulkan::render(&mut gpu, &program, &s, true).unwrap_or_else(|e| panic!("{e}"));
    let varyings = &program.fragment.interface().varyings;
    let cap = vulkan::capture(&mut gpu, &program.vertex, varyings, &s, program.clip)
        .unwrap_or_else(|e| panic!("{e}"));
    drop(gpu);
    assert!(frame.messages.is_empty(), "{:#?}", frame.messages);
    assert!(cap.messages.is_empty(), "{:#?}", cap.messages);
    let srgb = frame.srgb.as_ref().expect("asked for sRGB");
    let (truth, covered) =
        accuracy::shade_capture_in::<f64>(&cap, &s, Program::BlinnPhong, &Default::default())
            .unwrap_or_else(|e| panic!("{e}"));
    let m = halfway_run::compare::compare_srgb8(srgb, &truth, Some(&covered));
    assert!(m.pixels_compared > 1000, "{m:?}");
    assert_eq!(m.reference_nonfinite, 0, "{m:?}");
    assert!(m.share_within_1_lsb == 1.0 && m.max_lsb <= 1, "{m:?}");
    // The same codes read as UNORM are far from the truth: the encoding was applied.
    let as_unorm = halfway_run::compare::compare_unorm8(srgb, &truth, Some(&covered));
    assert!(as_unorm.max_lsb > 20, "{as_unorm:?}");
}

fn record(n: [f64; 3], p: [f64; 3]) -> ShadingInputs {
    ShadingInputs {
        normal_interp: n,
        vert_pos: p,
    }
}

/// Probe records: facing the light, light behind, grazing, an unnormalized normal, tiny and
/// huge distances, the eye direction degenerate-adjacent. The light is at (1, 1, 1).
fn probe_records() -> Vec<ShadingInputs> {
    vec![
        record([0.0, 0.0, 1.0], [0.0, 0.0, -2.0]), // facing the light and the eye
        record([0.577, 0.577, 0.577], [0.0, 0.0, -2.0]), // normal toward the light
        record([0.0, 0.0, -1.0], [0.0, 0.0, -2.0]), // light behind: ambient only
        record([1.0, -1.0, 0.0], [0.0, 0.0, -2.0]), // grazing: N·L ≈ 0
        record([0.0, 0.0, 40.0], [0.0, 0.0, -2.0]), // unnormalized normal
        record([0.0, 0.0, 1.0], [1.0, 1.0, 0.999]), // tiny distance to the light
        record([0.0, 0.0, 1.0], [0.0, 0.0, -1.0e6]), // huge distance
        record([0.0, 0.0, 1.0], [1.0e-3, 1.0e-3, -1.0e-3]), // near the eye
        record([0.3, 0.9, 0.2], [-0.5, 0.4, -2.5]), // ordinary
    ]
}

/// The real fragment shader on chosen records against the f64 reference on the same
/// (f32-rounded) records. Tolerance: 1e-5 relative (colour values reach 10^4 at tiny
/// distances); measured on lavapipe: below 1e-6.
#[test]
fn render_probe_matches_reference() {
    let programs = [
        (Program::BlinnPhong, Via::Naga),
        (Program::Hlsl, Via::Glslang),
    ];
    for (program, via) in programs {
        let compiled = compile(program, via);
        let s = scene(program, 64);
        let records = probe_records();
        let out =
            vulkan::probe(&mut gpu(), &compiled, &records, &s).unwrap_or_else(|e| panic!("{e}"));
        assert!(out.messages.is_empty(), "{:#?}", out.messages);
        let uploaded: Vec<ShadingInputs> = records.iter().map(as_uploaded).collect();
        let truth = match program {
            Program::Hlsl => reference::shade_records_hlsl(&uploaded, &s.light, &s.material),
            _ => reference::shade_records(&uploaded, &s.light, &s.material),
        };
        assert_eq!(out.colors.len(), records.len());
        let mut worst = 0.0f64;
        for (i, (gpu_rgba, want)) in out.colors.iter().zip(&truth).enumerate() {
            assert_eq!(gpu_rgba[3], 1.0, "{program:?} record {i}: alpha");
            for c in 0..3 {
                let (g, w) = (gpu_rgba[c] as f64, want[c]);
                assert!(g.is_finite(), "{program:?} record {i}: {gpu_rgba:?}");
                worst = worst.max((g - w).abs() / w.abs().max(1.0));
                assert!(
                    (g - w).abs() <= 1e-5 * w.abs().max(1.0),
                    "{program:?} record {i} channel {c}: GPU {g}, reference {w}"
                );
            }
        }
        eprintln!("{program:?}: probe max relative error {worst:.3e}");
        // Light behind the surface: the ambient term alone, gamma-corrected.
        let ambient = s.material.ambient[0].powf(1.0 / s.material.screen_gamma);
        assert!(
            (out.colors[2][0] as f64 - ambient).abs() < 1e-6 && out.colors[2][1] == 0.0,
            "{:?}",
            out.colors[2]
        );
    }
}

/// A device that is not there: the error names the packages.
#[test]
fn render_bogus_device_names_the_package() {
    let error = match Gpu::new(&GpuOptions {
        device: Some("no-such-gpu".into()),
        validation: false,
    }) {
        Ok(_) => panic!("a device named no-such-gpu was found"),
        Err(e) => e.to_string(),
    };
    assert!(
        error.contains("apt-get install mesa-vulkan-drivers libvulkan1"),
        "{error}"
    );
}

/// No Vulkan driver at all (the loader pointed at a driver file that does not exist): the
/// CLI fails with the packages to install, and so would every test here.
#[test]
fn render_missing_driver_fails_with_package_name() {
    crate::halfway()
        .args(["render", "--size", "16x16", "--compare"])
        .env("VK_ICD_FILENAMES", "/nonexistent/halfway_icd.json")
        .env("VK_DRIVER_FILES", "/nonexistent/halfway_icd.json")
        .assert()
        .code(1)
        .stderr(predicates::str::contains(
            "install mesa-vulkan-drivers and libvulkan1",
        ));
}

/// No validation layer: the error names the package.
#[test]
fn render_missing_validation_layer_fails_with_package_name() {
    crate::halfway()
        .args(["render", "--size", "16x16", "--compare", "--validation"])
        .env("VK_LAYER_PATH", "/nonexistent")
        .env("XDG_DATA_DIRS", "/nonexistent")
        .env("XDG_DATA_HOME", "/nonexistent")
        .assert()
        .code(1)
        .stderr(predicates::str::contains("install vulkan-validationlayers"));
}

#[test]
fn render_cli_writes_png_and_json() {
    let dir = tempfile::tempdir().expect("temp dir");
    let png = dir.path().join("out.png");
    let out = crate::halfway()
        .args([
            "render",
            "--size",
            "32x32",
            "--shader",
            "blinn_phong_gouraud",
            "--json",
            "--validation",
            "-o",
        ])
        .arg(&png)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(json["program"], "blinn_phong_gouraud");
    let bytes = std::fs::read(&png).expect("the PNG");
    assert_eq!(&bytes[1..4], b"PNG");

    let cpu = crate::halfway()
        .args(["render", "--backend", "cpu", "--size", "16x16", "--compare"])
        .output()
        .expect("runs");
    assert!(
        cpu.status.success(),
        "{}",
        String::from_utf8_lossy(&cpu.stderr)
    );
}

#[test]
fn render_cli_rejects_bad_arguments() {
    crate::halfway()
        .args(["render", "--shader", "toon", "-o", "/tmp/never.png"])
        .assert()
        .code(1)
        .stderr(predicates::str::contains("unknown shader `toon`"));
    crate::halfway()
        .args(["render", "--size", "0x10", "-o", "/tmp/never.png"])
        .assert()
        .code(1);
}

/// Every HLSL and GLSL output of every canonical program proven the way the SPIR-V is: read
/// back by glslang (its HLSL front end; GLSL 4.50 and GLSL ES 3.10), drawn on lavapipe with
/// the host's bindings from the original interface map, and compared with the f64 reference.
/// Both GLSL stages are read as one pair would be linked: same varyings, same block.
#[test]
fn render_hlsl_and_glsl_outputs_read_back_by_glslang() {
    use halfway::{FrontOptions, Source, Stage, Target};
    use halfway::{GlslVersion, ShaderModel};
    use halfway_run::CompiledStage;
    let targets = [
        Target::Hlsl(ShaderModel::DEFAULT),
        Target::Glsl(GlslVersion::Desktop450),
        Target::Glsl(GlslVersion::Es310),
    ];
    for program in [
        Program::BlinnPhong,
        Program::BlinnPhongGouraud,
        Program::Hlsl,
    ] {
        let original = compile(program, Via::Naga);
        for target in targets {
            let again = |compiled: &CompiledStage, stage: Stage| {
                let output = halfway::write(&compiled.parsed, target)
                    .unwrap_or_else(|d| panic!("{program:?} {target:?}: {d}"));
                let name = match target {
                    Target::Hlsl(_) => format!("{}.hlsl", compiled.entry),
                    _ => format!("out.{}", stage.extension()),
                };
                let mut options = FrontOptions::new().stage(stage).via(Via::Glslang);
                if matches!(target, Target::Hlsl(_)) {
                    options = options.entry(compiled.entry.clone());
                }
                let parsed = halfway::parse(&Source::new(name, output.to_bytes()), &options)
                    .unwrap_or_else(|d| panic!("{program:?} {target:?}: {d}"));
                // The host keeps binding what the original interface map says.
                parsed.with_interface(compiled.parsed.interface().clone())
            };
            let read_back = CompiledProgram::new(
                &format!("{} as {target:?}", original.name),
                again(&original.vertex, Stage::Vertex),
                again(&original.fragment, Stage::Fragment),
                original.clip,
            )
            .unwrap_or_else(|e| panic!("{program:?} {target:?}: {e}"));
            let m = accuracy::measure(
                &mut gpu(),
                &read_back,
                program,
                Via::Naga,
                &scene(program, 64),
            )
            .unwrap_or_else(|e| panic!("{program:?} {target:?}: {e}"));
            assert_identical_inputs(&m, bound(program));
        }
    }
}

/// The canonical shader's Phong mode (`mode` 1: (R·V)^(shininess/4)), which the default
/// scene never selects, drawn and compared with the reference's Phong model.
#[test]
fn render_phong_mode_identical_inputs() {
    use halfway_run::scene::Specular;
    for program in [Program::BlinnPhong, Program::BlinnPhongGouraud] {
        let mut phong = scene(program, 64);
        phong.material.specular_model = Specular::Phong;
        let compiled = compile(program, Via::Naga);
        let m = accuracy::measure(&mut gpu(), &compiled, program, Via::Naga, &phong)
            .unwrap_or_else(|e| panic!("{program:?}: {e}"));
        let want = match program {
            Program::BlinnPhongGouraud => &GOURAUD_PHONG_MODE,
            _ => &PHONG_MODE,
        };
        assert_identical_inputs(&m, want);
        let blinn = measure(program, Via::Naga, 64);
        assert_ne!(
            m.frame.unorm.pixels, blinn.frame.unorm.pixels,
            "{program:?}: the Phong mode draws the Blinn-Phong image"
        );
    }
}

/// A legacy `gl_FragCoord` shader drawn on lavapipe: GL's window origin is bottom-left, so
/// with the lowering's flip the image is not mirrored: every covered pixel at row `r` (row 0
/// at the top) and column `c` reads `gl_FragCoord.xy = (c + 0.5, height - r - 0.5)`.
#[test]
fn render_frag_coord_has_gl_origin() {
    use halfway::{FrontOptions, Source};
    let size = 64;
    let vert = halfway::shaders::find("blinn_phong.vert").unwrap().source();
    let frag = Source::new(
        "coord.frag",
        // The varyings are read (times 0) so that the pair's interface is complete.
        "precision highp float;\nvarying vec3 normalInterp;\nvarying vec3 vertPos;\n\
         void main() { gl_FragColor = vec4(gl_FragCoord.xy, 0.0 * (normalInterp.x + vertPos.x), 1.0); }\n",
    );
    let (v, f) = halfway::parse_pair(&vert, &frag, &FrontOptions::default())
        .unwrap_or_else(|d| panic!("{d}"));
    let program = CompiledProgram::new("frag_coord", v, f, ClipDepth::MinusOneToOne).unwrap();
    let frame = vulkan::render(
        &mut gpu(),
        &program,
        &scene(Program::BlinnPhong, size),
        false,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert!(frame.messages.is_empty(), "{:#?}", frame.messages);
    let mut covered = 0;
    for (index, pixel) in frame.float.pixels.iter().enumerate() {
        if pixel[0] == 0.0 {
            continue; // background: the clear colour
        }
        covered += 1;
        let (row, column) = (index as u32 / size, index as u32 % size);
        let expected = [column as f32 + 0.5, (size - row) as f32 - 0.5];
        assert_eq!(
            [pixel[0], pixel[1]],
            expected,
            "pixel at row {row}, column {column}"
        );
    }
    assert!(covered > 1000, "only {covered} covered pixels");
}

/// `gl_FragData[0]` (ESSL 1.00's other fragment output) drawn on lavapipe: the lowering's
/// output at location 0 reaches the attachment.
#[test]
fn render_frag_data_reaches_the_attachment() {
    use halfway::{FrontOptions, Source};
    let vert = halfway::shaders::find("blinn_phong.vert").unwrap().source();
    let frag = Source::new(
        "data.frag",
        "precision mediump float;\nvarying vec3 normalInterp;\nvarying vec3 vertPos;\n\
         void main() { gl_FragData[0] = vec4(0.25, 0.5, 0.75, 1.0) + 0.0 * vec4(normalInterp + vertPos, 0.0); }\n",
    );
    let (v, f) = halfway::parse_pair(&vert, &frag, &FrontOptions::default())
        .unwrap_or_else(|d| panic!("{d}"));
    let program = CompiledProgram::new("frag_data", v, f, ClipDepth::MinusOneToOne).unwrap();
    let frame = vulkan::render(&mut gpu(), &program, &scene(Program::BlinnPhong, 64), false)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(frame.messages.is_empty(), "{:#?}", frame.messages);
    let written = frame
        .float
        .pixels
        .iter()
        .filter(|p| **p == [0.25, 0.5, 0.75, 1.0])
        .count();
    assert!(written > 1000, "only {written} pixels hold gl_FragData[0]");
}
