//! The precision axis of the variants: the `f16` module transform (`halfway::precision::f16`)
//! on the canonical fragment stage, its SPIR-V, its render on lavapipe against the
//! reference's f16 and f32 models on identical inputs, and the refusals.

use halfway_run::scene::SceneVariant;
use std::sync::MutexGuard;

use halfway::precision::f16;
use halfway::variant::Variant;
use halfway::Via;
use halfway_run::program::canonical_pair;
use halfway_run::scene::{Program, Scene};
use halfway_run::vulkan::{self, Gpu};
use halfway_run::{accuracy, CompiledProgram};

/// The process's shared lavapipe device, validation on.
fn gpu() -> MutexGuard<'static, Gpu> {
    Gpu::shared().unwrap_or_else(|e| panic!("cannot open the Vulkan device: {e}"))
}

fn float_width(inner: &naga::TypeInner) -> Option<u8> {
    match *inner {
        naga::TypeInner::Scalar(s)
        | naga::TypeInner::Vector { scalar: s, .. }
        | naga::TypeInner::Matrix { scalar: s, .. }
            if s.kind == naga::ScalarKind::Float =>
        {
            Some(s.width)
        }
        _ => None,
    }
}

/// The float widths of the arithmetic (binary operators and built-in functions) of every
/// function of `parsed`, by the validator's types.
fn arithmetic_widths(parsed: &halfway::Parsed) -> Vec<u8> {
    let module = parsed.module();
    let functions = module
        .functions
        .iter()
        .map(|(h, f)| (f, &parsed.info()[h]))
        .chain(
            module
                .entry_points
                .iter()
                .enumerate()
                .map(|(i, ep)| (&ep.function, parsed.info().get_entry_point(i))),
        );
    let mut widths = Vec::new();
    for (function, info) in functions {
        for (h, e) in function.expressions.iter() {
            if matches!(
                e,
                naga::Expression::Binary { .. } | naga::Expression::Math { .. }
            ) {
                if let Some(w) = float_width(info[h].ty.inner_with(&module.types)) {
                    widths.push(w);
                }
            }
        }
    }
    widths
}

/// The transform's module is valid (it comes back validated), every float operation in it is
/// 16-bit where the canonical module's are all 32-bit, and the entry point's interface stays
/// 32-bit.
#[test]
fn f16_transform_validates_and_every_float_operation_is_f16() {
    let (_, frag, _) = canonical_pair(Program::BlinnPhong, Via::Naga, &[]).unwrap();
    let before = arithmetic_widths(&frag);
    assert!(
        before.len() > 20 && before.iter().all(|w| *w == 4),
        "{before:?}"
    );
    assert!(!f16::uses_f16(frag.module()));
    let half = f16::transform(&frag).unwrap();
    assert!(f16::uses_f16(half.module()));
    let after = arithmetic_widths(&half);
    assert_eq!(
        after.len(),
        before.len(),
        "the transform changes no operation"
    );
    assert!(after.iter().all(|w| *w == 2), "{after:?}");
    let ep = &half.module().entry_points[0];
    let types = &half.module().types;
    let result = ep.function.result.as_ref().unwrap();
    let mut interface: Vec<naga::Handle<naga::Type>> =
        ep.function.arguments.iter().map(|a| a.ty).collect();
    interface.push(result.ty);
    if let naga::TypeInner::Struct { members, .. } = &types[result.ty].inner {
        interface.extend(members.iter().map(|m| m.ty));
    }
    assert!(interface
        .iter()
        .any(|t| float_width(&types[*t].inner) == Some(4)));
    assert!(
        interface
            .iter()
            .all(|t| float_width(&types[*t].inner) != Some(2)),
        "nothing 16-bit in the interface"
    );
    assert_eq!(
        half.interface(),
        frag.interface(),
        "the interface map stays"
    );
}

/// The same through glslang's SPIR-V (`--via glslang`), whose module naga's SPIR-V reader
/// builds differently.
#[test]
fn f16_transform_covers_the_glslang_path() {
    let (_, frag, _) = canonical_pair(Program::BlinnPhong, Via::Glslang, &[]).unwrap();
    let half = f16::transform(&frag).unwrap();
    let after = arithmetic_widths(&half);
    assert!(
        !after.is_empty() && after.iter().all(|w| *w == 2),
        "{after:?}"
    );
}

/// The f16 program's fragment SPIR-V passes spirv-val and declares `Float16` without
/// `StorageInputOutput16` (which lavapipe lacks: the interface stays 32-bit).
#[test]
fn f16_spirv_is_valid_and_needs_no_16_bit_interface() {
    let scene = Scene::default();
    let v = Variant::parse("f16").unwrap();
    let program =
        halfway_run::variant_program::program(&v, &v.apply(&scene).unwrap(), Via::Naga).unwrap();
    crate::tools::spirv_val(&program.fragment.spirv);
    let frag = crate::tools::spirv_dis(&program.fragment.spirv);
    let vert = crate::tools::spirv_dis(&program.vertex.spirv);
    assert!(frag.contains("OpCapability Float16"), "{frag}");
    assert!(
        !frag.contains("OpCapability StorageInputOutput16"),
        "{frag}"
    );
    assert!(
        !vert.contains("OpCapability Float16"),
        "the vertex stage stays f32"
    );
    // What the Vulkan runner checks before it asks the device for shaderFloat16.
    use halfway::precision::{declares, FLOAT16};
    assert!(declares(&program.fragment.spirv, FLOAT16));
    assert!(!declares(&program.vertex.spirv, FLOAT16));
}

/// What lavapipe computes for the f16 program, on the inputs its fragment stage received,
/// against the reference in f16, f32 and f64 (`cargo test -p halfway-cli --test cli f16_render -- --nocapture`
/// prints the figures the README quotes).
#[test]
fn f16_render_on_lavapipe_stays_within_the_f16_models_bound() {
    let scene = Scene {
        width: 128,
        height: 128,
        ..Scene::default()
    };
    let v = Variant::parse("f16").unwrap();
    let scene = v.apply(&scene).unwrap();
    let program: CompiledProgram =
        halfway_run::variant_program::program(&v, &scene, Via::Naga).unwrap();
    let mut gpu = gpu();
    let frame = vulkan::render(&mut gpu, &program, &scene, false).unwrap();
    let varyings = &program.fragment.interface().varyings;
    let cap = vulkan::capture(&mut gpu, &program.vertex, varyings, &scene, program.clip).unwrap();
    assert_silent(&[&frame.messages, &cap.messages]);
    drop(gpu);
    let forms = v.forms;
    let against = |image: &halfway_run::image::Image<f64>, covered: &[bool]| {
        halfway_run::compare::compare_unorm8(&frame.unorm, image, Some(covered))
    };
    let (m16, covered) =
        accuracy::shade_capture_in::<half::f16>(&cap, &scene, scene.program, &forms).unwrap();
    let (m32, _) = accuracy::shade_capture_in::<f32>(&cap, &scene, scene.program, &forms).unwrap();
    let (m64, _) = accuracy::shade_capture_in::<f64>(&cap, &scene, scene.program, &forms).unwrap();
    let (e16, e32, e64) = (
        against(&m16, &covered),
        against(&m32, &covered),
        against(&m64, &covered),
    );
    let f16_vs_f64 = halfway_run::compare::compare_unorm8(
        &halfway_run::report::quantize(&m16),
        &m64,
        Some(&covered),
    );
    let f32_vs_f64 = halfway_run::compare::compare_unorm8(
        &halfway_run::report::quantize(&m32),
        &m64,
        Some(&covered),
    );
    eprintln!(
        "f16 program on lavapipe, 128x128, {} pixels: vs f16 model max {} LSB ({:.2}% exact, {:.2}% within 1 LSB); vs f32 model max {} LSB ({:.2}% exact); vs f64 max {} LSB ({:.2}% exact); f16 model vs f64 max {} LSB ({:.2}% exact); f32 model vs f64 max {} LSB ({:.2}% exact)",
        e16.pixels_compared,
        e16.max_lsb,
        100.0 * e16.share_exact,
        100.0 * e16.share_within_1_lsb,
        e32.max_lsb,
        100.0 * e32.share_exact,
        e64.max_lsb,
        100.0 * e64.share_exact,
        f16_vs_f64.max_lsb,
        100.0 * f16_vs_f64.share_exact,
        f32_vs_f64.max_lsb,
        100.0 * f32_vs_f64.share_exact,
    );
    assert!(e16.pixels_compared > 10_000);
    assert!(e16.max_lsb <= F16_BOUND_LSB, "{e16:?}");
    // llvmpipe does not widen the f16 arithmetic to f32: the f32 model, exact at 8 bits
    // almost everywhere, misses more than a tenth of the pixels (measured 87% exact).
    assert!(f32_vs_f64.share_exact > 0.999, "{f32_vs_f64:?}");
    assert!(e32.share_exact < 0.95, "{e32:?}");
}

/// Panics on any validation message: the runners drain the layer's messages into what they
/// return (`Frame::messages`, `Capture::messages`), so those are the ones to read.
fn assert_silent(messages: &[&Vec<String>]) {
    let all: Vec<&String> = messages.iter().flat_map(|m| m.iter()).collect();
    assert!(all.is_empty(), "validation messages: {all:#?}");
}

/// The largest difference measured between lavapipe's f16 render and the reference's f16
/// model on identical inputs (README, "The precision axis").
const F16_BOUND_LSB: u32 = 3;

/// `mediump`: the fragment SPIR-V stays valid (spirv-val), and every 32-bit float result of
/// its functions carries `RelaxedPrecision`: at least one per float operation of the module.
#[test]
fn mediump_decorates_every_float_result_and_stays_valid() {
    let scene = Scene::default();
    let v = Variant::parse("mediump").unwrap();
    let program =
        halfway_run::variant_program::program(&v, &v.apply(&scene).unwrap(), Via::Naga).unwrap();
    crate::tools::spirv_val(&program.fragment.spirv);
    let dis = crate::tools::spirv_dis(&program.fragment.spirv);
    let decorated = dis
        .lines()
        .filter(|l| l.contains("OpDecorate") && l.contains("RelaxedPrecision"))
        .count();
    let (_, frag, _) = canonical_pair(Program::BlinnPhong, Via::Naga, &[]).unwrap();
    let operations = arithmetic_widths(&frag).len();
    assert!(
        decorated >= operations,
        "{decorated} decorations, {operations} operations"
    );
    let canonical = CompiledProgram::canonical(Program::BlinnPhong, Via::Naga).unwrap();
    let (_, count) = halfway::precision::relaxed::decorate(&canonical.fragment.spirv).unwrap();
    assert_eq!(decorated, count);
    assert_eq!(
        program.fragment.spirv.len(),
        canonical.fragment.spirv.len() + 3 * count,
        "nothing but the decorations is added"
    );
    assert!(!crate::tools::spirv_dis(&program.vertex.spirv).contains("RelaxedPrecision"));
    assert!(halfway::precision::relaxed::decorate(&[1, 2, 3]).is_err());
}

/// lavapipe ignores `RelaxedPrecision`: the `mediump` render is the `highp` one, float for
/// float (measured; the README's bench rows agree).
#[test]
fn mediump_render_on_lavapipe_equals_the_highp_render() {
    let scene = Scene {
        width: 96,
        height: 96,
        ..Scene::default()
    };
    let v = Variant::parse("mediump").unwrap();
    let mediump = halfway_run::variant_program::program(&v, &scene, Via::Naga).unwrap();
    let highp = CompiledProgram::canonical(Program::BlinnPhong, Via::Naga).unwrap();
    let mut gpu = gpu();
    let a = vulkan::render(&mut gpu, &mediump, &scene, false).unwrap();
    let b = vulkan::render(&mut gpu, &highp, &scene, false).unwrap();
    assert_silent(&[&a.messages, &b.messages]);
    assert_eq!(a.float.pixels, b.float.pixels);
}

/// The precision axis's refusals name what is allowed.
#[test]
fn precision_choices_refuse_what_makes_no_sense() {
    let e = Variant::parse("f16+mediump").unwrap_err().0;
    assert!(e.contains("precision axis"), "{e}");
    for bad in ["gouraud+f16", "gouraud+mediump"] {
        let e = Variant::parse(bad).unwrap_err().0;
        assert!(e.contains("gouraud") && e.contains("drop one"), "{e}");
    }
    let v = Variant::parse("f16+specialized+squaring").unwrap();
    assert_eq!(v.name(), "squaring+f16+specialized");
    let e = v.defines_only("`translate`").unwrap_err().0;
    assert!(e.contains("`specialized+f16` is a pass"), "{e}");
    assert!(Variant::parse("squaring+stable")
        .unwrap()
        .defines_only("x")
        .is_ok());
}

/// Where a pass cannot go, the command says so and exits 1, writing nothing.
#[test]
fn commands_that_cannot_apply_a_pass_refuse_it() {
    let dir = tempfile::tempdir().unwrap();
    let run = |args: &[&str], message: &str| {
        let out = crate::halfway()
            .env("XDG_RUNTIME_DIR", std::env::temp_dir())
            .current_dir(dir.path())
            .args(args)
            .assert()
            .code(1)
            .get_output()
            .stderr
            .clone();
        let err = String::from_utf8(out).unwrap();
        assert!(err.contains(message), "{args:?}: {err}");
    };
    let frag = &crate::tools::workspace_path("shaders/blinn_phong.frag");
    run(
        &["translate", frag, "--variant", "f16", "-o", "out.spv"],
        "`f16` is a pass on the compiled program",
    );
    run(
        &[
            "render",
            "--variant",
            "mediump",
            "--backend",
            "wgpu",
            "-o",
            "out.png",
        ],
        "needs --backend vulkan",
    );
    run(
        &["render", "--variant", "gouraud+f16", "-o", "out.png"],
        "drop one of them",
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

/// Issue 9's f16 goal on the GPU, with lavapipe's real half-precision arithmetic: the
/// `fp16_safe` program computed in f16 is within 2 LSB of its own f64 model on the canonical
/// scene (identical inputs), where the canonical program computed in f16 is not.
#[test]
fn fp16_safe_in_f16_on_lavapipe_is_within_2_lsb_where_the_canonical_code_is_not() {
    let max_lsb_in_f16 = |name: &str| {
        let v = Variant::parse(name).unwrap();
        let scene = v.apply(&Scene::default()).unwrap();
        let program = halfway_run::variant_program::program(&v, &scene, Via::Naga).unwrap();
        let mut gpu = gpu();
        let frame = vulkan::render(&mut gpu, &program, &scene, false).unwrap();
        let varyings = &program.fragment.interface().varyings;
        let cap =
            vulkan::capture(&mut gpu, &program.vertex, varyings, &scene, program.clip).unwrap();
        assert_silent(&[&frame.messages, &cap.messages]);
        drop(gpu);
        let (truth, covered) =
            accuracy::shade_capture_in::<f64>(&cap, &scene, scene.program, &v.forms).unwrap();
        let error = halfway_run::compare::compare_unorm8(&frame.unorm, &truth, Some(&covered));
        eprintln!("{name} on lavapipe vs its f64 model: {error:?}");
        // NaN and Inf on the RGBA32F target: the 8-bit one cannot hold them.
        let float = halfway_run::compare::compare_f32(&frame.float, &truth, Some(&covered));
        assert_eq!(float.non_finite(), Some(0), "{name}: {float:?}");
        assert!(error.pixels_compared > 10_000, "{name}: {error:?}");
        error.max_lsb
    };
    assert!(
        max_lsb_in_f16("f16") > 2,
        "the canonical code in f16 shows the failure"
    );
    assert!(max_lsb_in_f16("f16+fp16_safe") <= 2);
}
