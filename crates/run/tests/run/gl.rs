//! The GL oracle: Mesa's GL ES (through EGL's surfaceless platform) draws the original legacy
//! source, lavapipe draws halfway's translation of it, and the images must agree — for the
//! canonical programs, for every GLSL output halfway writes, and for each construct the
//! lowering rewrites. A missing EGL/GLES library fails these tests with the packages to
//! install; nothing here skips.

use std::sync::MutexGuard;

use halfway::{Source, Via};
use halfway_run::accuracy;
use halfway_run::compare;
use halfway_run::compare::max_lsb;
use halfway_run::crosscheck::{self, CrosscheckReport, Request};
use halfway_run::feed::FeedFile;
use halfway_run::gl::{canonical, Api, GlContext};
use halfway_run::reference::AnalyticRender;
use halfway_run::scene::{Program, Scene};
use halfway_run::vulkan::Gpu;
use halfway_run::CompiledProgram;

/// The process's shared lavapipe device, validation on.
fn gpu() -> MutexGuard<'static, Gpu> {
    Gpu::shared().unwrap_or_else(|e| panic!("cannot open the Vulkan device: {e}"))
}

fn small_scene(width: u32, height: u32) -> Scene {
    Scene {
        width,
        height,
        ..Scene::default()
    }
}

/// Cross-checks `frag` (on the full-screen quad, or with `vert`) with `uniforms` (TOML),
/// held to 0 LSB: the construct table's figure for most rows (the others say theirs with
/// [`check_within`]).
fn check(vert: Option<&str>, frag: &str, uniforms: &str, scene: Scene) -> CrosscheckReport {
    check_drawn(vert, frag, uniforms, scene, false)
}

fn check_drawn(
    vert: Option<&str>,
    frag: &str,
    uniforms: &str,
    scene: Scene,
    points: bool,
) -> CrosscheckReport {
    check_within(vert, frag, uniforms, scene, points, 0)
}

/// [`check_drawn`] with a tolerance other than 1 LSB.
fn check_within(
    vert: Option<&str>,
    frag: &str,
    uniforms: &str,
    scene: Scene,
    points: bool,
    tolerance_lsb: u32,
) -> CrosscheckReport {
    let request = Request {
        vertex: vert.map(|v| Source::new("test.vert", v)),
        fragment: Source::new("test.frag", frag),
        scene,
        feed: FeedFile::from_toml("uniforms.toml", uniforms).unwrap(),
        points,
        tolerance_lsb,
        device: None,
        validation: true,
    };
    crosscheck::crosscheck_on(&mut gpu(), &request).unwrap_or_else(|e| panic!("{e}"))
}

/// The report must pass, and GL's image must show more than one colour (a blank image on
/// both sides would match vacuously). `construct` names the report's row of the construct
/// table ([`construct_row`]).
fn assert_match(construct: &str, report: &CrosscheckReport) {
    eprintln!("{}", report.summary());
    println!("{}", construct_row(construct, report));
    let mut colours: Vec<[u8; 4]> = report.gl_image.pixels.clone();
    colours.sort_unstable();
    colours.dedup();
    assert!(
        colours.len() > 1,
        "GL drew a single colour {:?}: nothing was compared",
        colours[0]
    );
    assert!(report.passed, "{}", report.summary());
    assert_eq!(report.paths.len(), crosscheck::front_ends().len());
}

/// One row of the guide's construct table, on one line that `scripts/figures.sh` collects
/// (job `gl-constructs`): the construct, the test that drew it (the test thread's name), the
/// image size, the tolerance it is held to, and each front end's largest difference from GL
/// with its share within 1 LSB. Printed whether or not the row passes, so that a run shows
/// the figure that failed.
fn construct_row(construct: &str, report: &CrosscheckReport) -> String {
    let test = std::thread::current().name().unwrap_or("?").to_owned();
    let paths: Vec<String> = (report.paths.iter())
        .map(|p| {
            let m = &p.metrics;
            format!(
                "{} {} LSB {:.3}%",
                p.via,
                m.max_lsb,
                100.0 * m.share_within_1_lsb
            )
        })
        .collect();
    format!(
        "gl construct: {construct} | {test} | {}×{} | {} LSB | {}",
        report.width,
        report.height,
        report.tolerance_lsb,
        paths.join(" | ")
    )
}

#[test]
fn gl_contexts_of_each_dialect_run_on_llvmpipe() {
    for api in [Api::Gles2, Api::Gles3, Api::Gl] {
        let ctx = GlContext::new(api).unwrap_or_else(|e| panic!("{api:?}: {e}"));
        assert!(ctx.renderer.contains("llvmpipe"), "{}", ctx.renderer);
        let es = ctx.version.starts_with("OpenGL ES");
        assert_eq!(es, api != Api::Gl, "{api:?}: {}", ctx.version);
    }
}

#[test]
fn dialect_decides_the_context() {
    assert_eq!(Api::for_source("void main() {}"), Api::Gles2);
    assert_eq!(Api::for_source("#version 100\nvoid main() {}"), Api::Gles2);
    assert_eq!(
        Api::for_source("#version 300 es\nvoid main() {}"),
        Api::Gles3
    );
    assert_eq!(
        Api::for_source("// c\n#version 120\nvoid main() {}"),
        Api::Gl
    );
}

/// `render --backend gl` for each canonical program: the original source in GL and every
/// GLSL output in GL, against lavapipe's render and the f64 reference. The README's table
/// "The GL oracle" holds these figures. With the rows, lavapipe's measurement (its analytic
/// truth included).
fn gl_rows(program: Program) -> (canonical::GlReport, accuracy::Measured) {
    let scene = Scene {
        program,
        ..small_scene(128, 128)
    };
    let compiled = CompiledProgram::canonical(program, Via::Naga).unwrap();
    let measured = accuracy::measure(&mut gpu(), &compiled, program, Via::Naga, &scene)
        .unwrap_or_else(|e| panic!("{e}"));
    let report =
        canonical::measure(&compiled, program, &measured, &scene).unwrap_or_else(|e| panic!("{e}"));
    (report, measured)
}

/// GL's image of a row against the analytic truth, away from silhouettes: the check that sees
/// a GLSL output's vertex stage or varyings gone wrong, which the identical-inputs reference
/// (shaded at lavapipe's captured varyings) cannot. Measured at 128×128: per fragment 97.11%
/// within 1 LSB, max 5 LSB (the `mediump` original 96.28%, 5 LSB); Gouraud 33.9 dB, max 34
/// LSB (it interpolates colours).
fn assert_gl_row_near_the_analytic_truth(
    program: Program,
    row: &canonical::GlRow,
    m: &accuracy::Measured,
) {
    let truth = &m.analytic;
    let interior = AnalyticRender::and(&truth.covered, &truth.interior_mask(1));
    let a = compare::compare_unorm8(&row.image, &truth.image, Some(&interior));
    eprintln!(
        "{program:?} {}: analytic {:.4} within 1 LSB, max {} LSB, {:.1} dB",
        row.source, a.share_within_1_lsb, a.max_lsb, a.psnr_db
    );
    assert!(a.pixels_compared > 5000, "{program:?} {}: {a}", row.source);
    let close = match (program, row.source.as_str()) {
        (Program::BlinnPhongGouraud, _) => a.psnr_db >= 33.0 && a.max_lsb <= 35,
        _ => a.share_within_1_lsb >= 0.96 && a.max_lsb <= 5,
    };
    assert!(
        close,
        "{program:?} {} against the analytic truth: {a}",
        row.source
    );
}

#[test]
fn every_glsl_output_drawn_by_gl_matches_lavapipe_and_the_reference() {
    for program in [
        Program::BlinnPhong,
        Program::BlinnPhongGouraud,
        Program::Hlsl,
    ] {
        let (report, measured) = gl_rows(program);
        let outputs: Vec<_> = report
            .rows
            .iter()
            .filter(|r| r.source != "original")
            .collect();
        assert_eq!(outputs.len(), canonical::OUTPUTS.len());
        for row in outputs {
            for (what, m) in [
                ("lavapipe", &row.vs_lavapipe),
                ("reference", &row.vs_reference),
            ] {
                assert!(
                    m.max_lsb <= 1 && m.share_within_1_lsb == 1.0,
                    "{program:?} {} vs {what}: {m}",
                    row.source
                );
            }
            assert_gl_row_near_the_analytic_truth(program, row, &measured);
        }
    }
}

#[test]
fn gouraud_original_in_gl_matches_lavapipe_within_1_lsb() {
    let (report, measured) = gl_rows(Program::BlinnPhongGouraud);
    let row = &report.rows[0];
    assert_eq!(row.source, "original");
    assert_eq!(row.api, Api::Gles2);
    for m in [&row.vs_lavapipe, &row.vs_reference] {
        assert!(m.max_lsb <= 1 && m.share_within_1_lsb == 1.0, "{m}");
    }
    assert_gl_row_near_the_analytic_truth(Program::BlinnPhongGouraud, row, &measured);
}

/// `blinn_phong.frag` says `precision mediump float`: Mesa's GL ES honours it on llvmpipe
/// (its error against f64 is the size of the reference's f16 emulation), while halfway's
/// translation computes in f32. With `highp` written instead, GL and lavapipe agree within
/// 1 LSB; as written, they differ by at most 4 LSB (the README's figure).
#[test]
fn per_fragment_original_differs_only_by_mediump() {
    let (report, measured) = gl_rows(Program::BlinnPhong);
    let row = &report.rows[0];
    assert_eq!(row.source, "original");
    assert_gl_row_near_the_analytic_truth(Program::BlinnPhong, row, &measured);
    assert!(
        row.vs_lavapipe.max_lsb > 1,
        "mediump made no difference: {}",
        row.vs_lavapipe
    );
    assert!(row.vs_lavapipe.max_lsb <= 4, "{}", row.vs_lavapipe);
    let vert = halfway::shaders::find("blinn_phong.vert").unwrap().source();
    let frag = halfway::shaders::find("blinn_phong.frag").unwrap().source();
    let highp = frag
        .text()
        .unwrap()
        .replace("precision mediump float;", "precision highp float;");
    // The oracle table's "100% / 1 LSB": 99.994% exact, one pixel 1 LSB off.
    let report = check_within(
        Some(vert.text().unwrap()),
        &highp,
        "",
        small_scene(128, 128),
        false,
        1,
    );
    assert_match(
        "`blinn_phong.frag` written `highp` (the canonical pair, 128×128)",
        &report,
    );
}

#[test]
fn gl_frag_data_0() {
    let frag = "precision highp float;\nvarying vec2 uv;\nvoid main() { gl_FragData[0] = vec4(uv, 0.25, 1.0); }\n";
    assert_match(
        "`gl_FragData[0]`",
        &check(None, frag, "", small_scene(64, 64)),
    );
}

/// A non-square image: a wrong `gl_FragCoord` flip or viewport height shows.
#[test]
fn gl_frag_coord() {
    let frag = "precision highp float;\nvoid main() {\n  gl_FragColor = vec4(gl_FragCoord.x / 96.0, gl_FragCoord.y / 48.0, gl_FragCoord.z, 1.0);\n}\n";
    assert_match(
        "`gl_FragCoord` (non-square: a wrong flip shows)",
        &check_within(None, frag, "", small_scene(96, 48), false, 1),
    );
}

/// The vertex shader mirrors the upper half of the sphere, so its triangles turn their
/// backs: both sides must agree which fragments face front.
#[test]
fn gl_front_facing() {
    let vert = "attribute vec3 inputPosition;\nuniform mat4 projection, modelview;\nvoid main() {\n  gl_Position = projection * modelview * vec4(inputPosition, 1.0);\n  if (inputPosition.y > 0.0) gl_Position.x = -gl_Position.x;\n}\n";
    let frag = "precision highp float;\nvoid main() {\n  gl_FragColor = gl_FrontFacing ? vec4(1.0, 0.5, 0.0, 1.0) : vec4(0.0, 0.25, 1.0, 1.0);\n}\n";
    let report = check(Some(vert), frag, "", small_scene(64, 64));
    assert_match("`gl_FrontFacing` (half the sphere mirrored)", &report);
    let has = |c: [u8; 4]| report.gl_image.pixels.contains(&c);
    assert!(
        has([255, 128, 0, 255]) && has([0, 64, 255, 255]),
        "both faces drawn"
    );
}

/// Point sprites: a 4×4 grid of 16-pixel points, each shaded by its `gl_PointCoord`
/// (origin top-left in both GL ES and Vulkan).
#[test]
fn gl_point_coord_with_points() {
    let frag =
        "precision highp float;\nvoid main() { gl_FragColor = vec4(gl_PointCoord, 0.5, 1.0); }\n";
    let report = check_drawn(None, frag, "", small_scene(64, 64), true);
    assert_match("`gl_PointCoord` with points", &report);
    // Sixteen 16×16 sprites, each with its own ramp: far more than two colours.
    let mut colours = report.gl_image.pixels.clone();
    colours.sort_unstable();
    colours.dedup();
    assert!(colours.len() > 16, "{} colours", colours.len());
}

#[test]
fn discard() {
    let frag = "precision highp float;\nvarying vec2 uv;\nvoid main() {\n  if (uv.x + uv.y > 1.0) discard;\n  gl_FragColor = vec4(uv, 1.0, 1.0);\n}\n";
    assert_match("`discard`", &check(None, frag, "", small_scene(64, 64)));
}

/// Precision qualifiers on declarations, parameters and a default statement; the values
/// are exact in f16, so GL's mediump arithmetic and halfway's f32 must agree.
#[test]
fn precision_qualifiers() {
    let frag = "precision mediump float;\nprecision lowp int;\nvarying highp vec2 uv;\nuniform mediump float half_;\nlowp vec4 shade(in mediump vec2 p, highp float k) { return vec4(p * k, k, 1.0); }\nvoid main() {\n  mediump int i = 2;\n  gl_FragColor = shade(uv, half_ * float(i) * 0.5);\n}\n";
    assert_match(
        "precision qualifiers (values exact in f16)",
        &check(None, frag, "half_ = 0.5", small_scene(64, 64)),
    );
}

#[test]
fn define_heavy_shader() {
    let frag = r#"precision highp float;
#define SCALE 0.5
#define MIX(a, b, t) ((a) + ((b) - (a)) * (t))
#define CHANNELS 3
#if CHANNELS == 3 && defined(SCALE)
#  define COLOR(v) vec4(v, 1.0)
#else
#  define COLOR(v) vec4(1.0)
#endif
#ifndef UNDEFINED_THING
#  define OFFSET vec3(0.125)
#endif
varying vec2 uv;
void main() {
    vec3 c = MIX(vec3(uv, 0.0), vec3(1.0, 0.0, uv.x), SCALE) + OFFSET;
    gl_FragColor = COLOR(c);
}
"#;
    assert_match(
        "`#define`-heavy (function-like macros, `#if`/`defined`)",
        &check(None, frag, "", small_scene(64, 64)),
    );
}

/// Loose uniforms of the scalar, vector and square-matrix types.
#[test]
fn loose_uniforms_scalars_vectors_matrices() {
    let frag = "precision highp float;\nvarying vec2 uv;\nuniform float f;\nuniform vec2 v2;\nuniform vec3 v3;\nuniform vec4 v4;\nuniform int i;\nuniform ivec2 i2;\nuniform bool b;\nuniform bvec2 b2;\nuniform mat2 m2;\nuniform mat3 m3;\nuniform mat4 m4;\nvoid main() {\n  vec2 p = m2 * uv;\n  vec3 q = m3 * vec3(uv, 1.0);\n  vec4 r = m4 * vec4(uv, 0.0, 1.0);\n  float s = b ? f : 0.0;\n  if (b2.y) s += 0.125 * float(i + i2.x - i2.y);\n  gl_FragColor = vec4(p.x * v2.x + q.y * v3.z, r.y * v4.w + s, q.z * v3.x + p.y * v2.y, 1.0) * 0.5;\n}\n";
    let uniforms = "f = 0.25\nv2 = [0.5, 0.75]\nv3 = [0.25, 0.5, 0.75]\nv4 = [0.1, 0.2, 0.3, 0.9]\ni = 3\ni2 = [2, 1]\nb = true\nb2 = [false, true]\nm2 = [[0.0, 1.0], [1.0, 0.0]]\nm3 = [[1.0, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 0.25]]\nm4 = [[0.5, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.25, 0.25, 0.0, 1.0]]\n";
    assert_match(
        "loose `float`/`vecN`/`int`/`ivec2`/`bool`/`bvec2`/`mat2`/`mat3`/`mat4` uniforms",
        &check(None, frag, uniforms, small_scene(64, 64)),
    );
}

#[test]
fn loose_uniform_struct() {
    let frag = "precision highp float;\nvarying vec2 uv;\nstruct Lamp { vec3 color; float power; };\nuniform Lamp lamp;\nvoid main() {\n  gl_FragColor = vec4(lamp.color * uv.x * lamp.power, 1.0);\n}\n";
    let uniforms = "[lamp]\ncolor = [1.0, 0.5, 0.25]\npower = 0.75\n";
    assert_match(
        "uniform struct (`vec3`, `float` members)",
        &check(None, frag, uniforms, small_scene(64, 64)),
    );
}

/// ESSL 1.00 §4.1.8/§5.4.1: a `bool` member of a uniform struct; the block stores it as an
/// `int` (std140 gives both 4 bytes), read back as `bool(x)`.
#[test]
fn loose_uniform_bool_in_struct() {
    let frag = "precision highp float;\nvarying vec2 uv;\nstruct Lamp { vec3 color; bool on; };\nuniform Lamp lamp;\nvoid main() {\n  gl_FragColor = lamp.on ? vec4(lamp.color * uv.x, 1.0) : vec4(1.0);\n}\n";
    let uniforms = "[lamp]\ncolor = [1.0, 0.5, 0.25]\non = true\n";
    assert_match(
        "`bool` member in a uniform struct",
        &check(None, frag, uniforms, small_scene(64, 64)),
    );
}

#[test]
fn loose_uniform_vec4_array() {
    let frag = "precision highp float;\nvarying vec2 uv;\nuniform vec4 colors[3];\nvoid main() {\n  int k = int(uv.x * 2.99);\n  vec4 c = colors[0];\n  if (k == 1) c = colors[1];\n  if (k == 2) c = colors[2];\n  gl_FragColor = c * uv.y;\n}\n";
    let uniforms = "colors = [[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]]\n";
    assert_match(
        "uniform array `vec4[3]`",
        &check(None, frag, uniforms, small_scene(64, 64)),
    );
}

#[test]
fn loose_uniform_float_and_vec2_arrays() {
    let frag = "precision highp float;\nvarying vec2 uv;\nuniform float w[3];\nuniform vec2 o[2];\nvoid main() {\n  gl_FragColor = vec4(uv.x * w[0] + o[0].x, uv.y * w[1] + o[1].y, w[2], 1.0);\n}\n";
    let uniforms = "w = [0.5, 0.75, 0.25]\no = [[0.125, 0.0], [0.0, 0.25]]\n";
    assert_match(
        "uniform arrays `float[3]`, `vec2[2]`",
        &check(None, frag, uniforms, small_scene(64, 64)),
    );
}

/// ESSL 1.00 §4.1.8: a `mat2` member of a uniform struct. naga lays out no two-row matrix in
/// a struct, so the lowering stores it as `mat2x4` (std140 gives `mat2`'s columns 16 bytes too).
#[test]
fn loose_uniform_mat2_in_struct() {
    let frag = "precision highp float;\nvarying vec2 uv;\nstruct Xf { mat2 m; vec2 t; };\nuniform Xf xf;\nvoid main() {\n  gl_FragColor = vec4(xf.m * uv + xf.t, 0.5, 1.0);\n}\n";
    let uniforms = "[xf]\nm = [[0.0, 1.0], [1.0, 0.0]]\nt = [0.125, 0.25]\n";
    assert_match(
        "`mat2` member in a uniform struct",
        &check(None, frag, uniforms, small_scene(64, 64)),
    );
}

/// ESSL 1.00 §5.4.3 (struct constructors), §5.5–§5.6 (a matrix column `m[i]`, a component
/// `m[i][j]`), §5.8 (assignment): every use of a `mat2` member of a local struct, drawn by GL
/// from the original and on lavapipe from the `mat2x4`-member lowering.
#[test]
fn mat2_members_of_local_structs_are_read_and_written() {
    let frag = "precision highp float;\nvarying vec2 uv;\n\
        struct Xf { float w; mat2 m; };\n\
        void main() {\n\
          Xf a = Xf(0.5, mat2(uv.x, 0.25, uv.y, 0.75));\n\
          Xf b = a;\n\
          b.m[1][0] = 1.0 - uv.x;\n\
          b.m = b.m * a.m;\n\
          vec2 col = b.m[1] + a.m[0];\n\
          vec2 p = a.m * vec2(a.w, 1.0);\n\
          gl_FragColor = vec4(col * 0.5, p.x * 0.5 + b.m[0].y * 0.25, 1.0);\n}\n";
    assert_match(
        "`mat2` members of a local struct (every rewritten read and write)",
        &check(None, frag, "", small_scene(32, 32)),
    );
}

/// The built-in constants differ by design: halfway's lowering gives them ESSL 1.00 §7.4's
/// minimum values (no device is known when a shader is translated, and a shader sized by
/// the minimums runs on every device), while GL compiles in the implementation's own (Mesa's
/// `gl_MaxDrawBuffers` is 8 where the minimum is 1). `tests/core/legacy.rs` checks the
/// lowering's values; this check waits for an option to translate for a known device.
#[test]
#[ignore = "by design: the lowering uses ESSL 1.00's minimums, GL its own limits"]
fn built_in_constants() {
    let frag = "precision highp float;\nvoid main() {\n  gl_FragColor = vec4(float(gl_MaxDrawBuffers) / 16.0, float(gl_MaxTextureImageUnits) / 64.0, float(gl_MaxVertexAttribs) / 64.0, float(gl_MaxFragmentUniformVectors) / 4096.0);\n}\n";
    let report = check(None, frag, "", small_scene(8, 8));
    assert!(report.passed, "{}", report.summary());
}

/// Desktop GLSL 1.20 (`#version 120`, a `const` initialised by a built-in call) needs a
/// desktop compatibility context; the scene's mesh feeds `position`/`normal`.
#[test]
fn desktop_glsl_120_pair_in_a_compatibility_context() {
    let vert = "#version 120\nattribute vec3 position;\nattribute vec3 normal;\nuniform mat4 projection, modelview;\nvarying vec3 n;\nvoid main() { n = normal; gl_Position = projection * modelview * vec4(position, 1.0); }\n";
    let frag = "#version 120\nvarying vec3 n;\nconst vec3 L = normalize(vec3(1.0, 1.0, 1.0));\nvoid main() { gl_FragColor = vec4(vec3(max(dot(normalize(n), L), 0.0)), 1.0); }\n";
    let report = check(Some(vert), frag, "", small_scene(64, 64));
    assert_eq!(report.gl_api, Api::Gl);
    assert_match("desktop GLSL 1.20 pair (compatibility context)", &report);
}

#[path = "gl_textures.rs"]
mod textures;

#[path = "gl_errors.rs"]
mod errors;

/// ESSL 1.00 §5.4.1: a `bool` or `bvecN` converted by a vector constructor gives 1.0 / 1 per
/// true component and 0 per false one; §5.4.2: a scalar is splatted, and a vector longer
/// than the constructor loses its last components. naga's reader gets the one-argument
/// `bool` forms wrong, so the lowering calls stand-ins there (`legacy.rs` checks the text).
#[test]
fn bool_arguments_of_vector_constructors_convert_per_component() {
    let frag = "precision highp float;\nvarying vec2 uv;\nvoid main() {\n\
        bvec3 b = bvec3(uv.x > 0.5, uv.y > 0.5, uv.x > uv.y);\n\
        vec3 c = vec3(b);\n\
        ivec2 i = ivec2(b);\n\
        vec4 s = vec4(b.z);\n\
        gl_FragColor = vec4(c.x * 0.2 + float(i.y) * 0.4, c.z, s.w * 0.6, 1.0);\n}\n";
    let report = check(None, frag, "", small_scene(32, 32));
    assert_match("`bool`/`bvec3` arguments of vector constructors", &report);
    let has = |c: [u8; 4]| report.gl_image.pixels.contains(&c);
    // x > 0.5, y < 0.5, x > y: c = (1, 0, 1), i.y = 0, s = 1.
    assert!(has([51, 255, 153, 255]), "{}", report.summary());
}

/// ESSL 1.00 §6.1: a function may be declared by a prototype, called, and defined later, in
/// any order, overloads included.
#[test]
fn functions_called_before_their_definitions_through_prototypes() {
    let frag = "precision highp float;\nvarying vec2 uv;\n\
        float shade(vec2 p);\nfloat shade(float p);\nvec3 tint(float v);\n\
        void main() { gl_FragColor = vec4(tint(shade(uv)), 1.0); }\n\
        vec3 tint(float v) { return vec3(v, 1.0 - v, shade(v)); }\n\
        float shade(float p) { return p * 0.5; }\n\
        float shade(vec2 p) { return fract(p.x * 2.0 + p.y); }\n";
    assert_match(
        "functions called before their definitions (prototypes, overloads)",
        &check(None, frag, "", small_scene(32, 32)),
    );
}

/// ESSL 1.00 §5.7: `==` on structs is true when every member (nested structs included) is
/// equal, `!=` is its negation. naga refuses struct operands, so the lowering compares member
/// by member through a generated function.
#[test]
fn struct_equality_compares_every_member() {
    let frag = "precision highp float;\nvarying vec2 uv;\n\
        struct Inner { bool on; vec2 p; };\n\
        struct Outer { float w; Inner inner; };\n\
        void main() {\n\
          Outer a = Outer(1.0, Inner(uv.x > 0.5, vec2(0.25, floor(uv.y * 2.0))));\n\
          Outer b = Outer(1.0, Inner(true, vec2(0.25, 1.0)));\n\
          float same = a == b ? 1.0 : 0.0;\n\
          float differ = (a != Outer(1.0, Inner(false, vec2(0.25, 0.0)))) ? 1.0 : 0.0;\n\
          gl_FragColor = vec4(same, differ, 0.0, 1.0);\n}\n";
    let report = check(None, frag, "", small_scene(32, 32));
    assert_match("struct `==` and `!=` (nested structs)", &report);
    let has = |c: [u8; 4]| report.gl_image.pixels.contains(&c);
    // uv.x > 0.5 and uv.y >= 0.5: equal to b (and not to the other); uv.x <= 0.5 and
    // uv.y < 0.5: equal to the other (and not to b).
    assert!(
        has([255, 255, 0, 255]) && has([0, 0, 0, 255]),
        "{}",
        report.summary()
    );
}
