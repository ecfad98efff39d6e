//! What a target lacks, and what halfway does about it: the second robustness round's inputs
//! for the back ends (`tests/robustness/`, README "Second round"). Each either translates to
//! a file its independent checker accepts (spirv-val under the Vulkan its SPIR-V version
//! needs, glslangValidator for GLSL and HLSL, naga's WGSL reader) or ends as a located error
//! naming what the target lacks. `inverse` of 2×2 and 3×3 matrices, which MSL and HLSL lack,
//! is written as a helper, and the helper is proven by drawing it on lavapipe.

use halfway::GlslVersion;
use halfway::{FrontOptions, Output, Source, Stage, Target, Via};
use halfway_run::scene::Scene;
use halfway_run::smoke::Program;

use crate::robustness::{
    assert_stored_input, check_output, halfway_cli, located, read, translate, Expected,
};
use crate::robustness::{ES300, HLSL, MSL, SPV, WGSL};
use crate::tools;

/// Every target with its default version, as `translate` writes it.
const ALL: [Target; 6] = Target::ALL;

/// The stored inputs of this round, each with the targets it was found with and where and
/// what the error is (`None`: a file its checker accepts).
#[test]
fn second_round_inputs_translate_or_name_what_the_target_lacks() {
    #[rustfmt::skip]
    let cases: &[(&str, &[Target], Expected)] = &[
        ("invalid_spv_subgroup_spv13.spv", &[SPV], None),
        ("invalid_glsl_long_identifier.vert", &[ES300, HLSL], None),
        ("failing_constant_id.frag", &ALL, None),
        ("failing_override.wgsl", &ALL, None),
        ("contained_inverse_mat2.frag", &[MSL, HLSL], None),
        ("contained_binding_arrays_dynamic.spv", &[SPV, WGSL, MSL], None),
    ];
    for &(name, targets, expected) in cases {
        for &target in targets {
            assert_stored_input(name, target, expected);
        }
    }
}

/// A binary has no lines: a refusal points at bytes of the file. The array too large for
/// naga is refused at its `OpTypeArray` (opcode 28) before naga reads the words; the
/// runtime-sized array HLSL cannot hold at the span naga's SPIR-V reader gave the variable.
#[test]
fn second_round_spirv_refusals_point_into_the_binary() {
    let cases = [
        (
            "contained_binding_arrays_dynamic.spv",
            HLSL,
            None,
            "HLSL output cannot hold the runtime-sized array of resources",
        ),
        (
            "contained_spv_array_2e31.spv",
            WGSL,
            Some(28),
            "a type of 8589934592 bytes: naga lays out types of less than 4 GiB only",
        ),
    ];
    for (name, target, opcode, message) in cases {
        let bytes = read(name);
        let errors = translate(name, &bytes, target, &FrontOptions::default()).unwrap_err();
        let first = &errors.0[0];
        assert!(first.message.contains(message), "{name}: {}", first.message);
        let span = first
            .span
            .clone()
            .unwrap_or_else(|| panic!("{name}: no span"));
        assert!(span.end <= bytes.len(), "{name}: {span:?} past the end");
        let Some(opcode) = opcode else { continue };
        let words: Vec<u32> = (bytes.chunks_exact(4))
            .map(|w| u32::from_le_bytes([w[0], w[1], w[2], w[3]]))
            .collect();
        let (at, count) = crate::fuzz_spirv::instructions(&words)
            .into_iter()
            .find(|(at, _)| at * 4 == span.start)
            .unwrap_or_else(|| panic!("{name}: {span:?} is no instruction's start"));
        assert_eq!(span.end, (at + count) * 4, "{name}: {span:?}");
        assert_eq!(
            words[at] & 0xffff,
            opcode,
            "{name}: the instruction at {span:?}"
        );
    }
}

/// SPIR-V 1.3's subgroup operations come out as SPIR-V 1.3 (spirv-val then holds them to
/// Vulkan 1.1), while a module that needs nothing newer stays at 1.0, which every Vulkan
/// driver reads.
#[test]
fn the_spirv_version_is_the_lowest_that_holds_the_module() {
    let version =
        |name: &str, text: &[u8]| match translate(name, text, SPV, &FrontOptions::default()) {
            Ok(Output::SpirV(words)) => words[1],
            other => panic!("{name}: {other:?}"),
        };
    let subgroup = "invalid_spv_subgroup_spv13.spv";
    assert_eq!(version(subgroup, &read(subgroup)), 0x0001_0300);
    let canonical = halfway::shaders::find("blinn_phong.frag").unwrap();
    assert_eq!(
        version(canonical.name, canonical.text.as_bytes()),
        0x0001_0000
    );
}

/// `--spirv-version` writes the version asked for, and refuses, located, a module that needs a
/// later one (subgroup operations before 1.3) instead of writing a file that declares them.
#[test]
fn the_spirv_version_asked_for_is_written_or_refused() {
    let written = |name: &str, text: &[u8], version: &str| {
        let parsed = halfway::parse(&Source::new(name, text), &FrontOptions::default()).unwrap();
        let options = halfway::WriteOptions {
            spirv_version: halfway::SpirvVersion::parse(version),
        };
        halfway::write_with(&parsed, SPV, &options)
    };
    let subgroup = "invalid_spv_subgroup_spv13.spv";
    let canonical = halfway::shaders::find("blinn_phong.frag").unwrap();
    for (name, text, version, word) in [
        (subgroup, read(subgroup), "1.5", 0x0001_0500),
        (
            canonical.name,
            canonical.text.as_bytes().to_vec(),
            "1.4",
            0x0001_0400,
        ),
    ] {
        let output = written(name, &text, version).unwrap_or_else(|e| panic!("{name}: {e}"));
        check_output(&output, SPV, Stage::Fragment);
        let Output::SpirV(words) = output else {
            unreachable!()
        };
        assert_eq!(words[1], word, "{name} at {version}");
    }
    let errors = written(subgroup, &read(subgroup), "1.0").unwrap_err();
    let first = &errors.0[0];
    assert!(
        first
            .message
            .contains("SPIR-V 1.0 has no subgroup operations"),
        "{}",
        first.message
    );
    assert!(first.span.is_some(), "unlocated: {}", first.message);
    let out = halfway_cli()
        .args([
            "translate",
            "shaders/blinn_phong.frag",
            "--spirv-version",
            "2.0",
            "-o",
            "-",
            "--to",
            "spv",
        ])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A 1,024-character identifier (GLSL ES's limit, and glslang's for GLSL and HLSL) came out
/// as 1,026 characters with naga's suffix; every identifier of the GLSL and HLSL output is
/// now within 1,024, and two long names that differ only past the cut stay two names.
#[test]
fn long_names_stay_within_the_identifier_limit() {
    let long = |c: char| c.to_string().repeat(1100);
    let (a, b) = (format!("x{}", long('a')), format!("x{}b", long('a')));
    let text = format!(
        "#version 450\nlayout(location=0) in vec4 {a};\nlayout(location=1) in vec4 {b};\nvoid main() {{ gl_Position = {a} + 2.0 * {b}; }}\n"
    );
    for target in [ES300, HLSL] {
        let output = translate(
            "long.vert",
            text.as_bytes(),
            target,
            &FrontOptions::default(),
        )
        .unwrap_or_else(|e| panic!("{target:?}: {e}"));
        check_output(&output, target, Stage::Vertex);
        let out = output.as_text().unwrap();
        let longest = out
            .split(|c: char| !c.is_ascii_alphanumeric() && c != '_')
            .map(str::len)
            .max()
            .unwrap();
        assert!(
            longest <= 1024,
            "{target:?}: an identifier of {longest} characters"
        );
        let long_names: std::collections::BTreeSet<&str> = out
            .split(|c: char| !c.is_ascii_alphanumeric() && c != '_')
            .filter(|w| w.len() > 900)
            .collect();
        assert!(
            long_names.len() >= 2,
            "{target:?}: the two names became one"
        );
    }
}

/// `override` and `layout(constant_id)` take their declared defaults for every text target
/// but WGSL, which keeps the override (SPIR-V keeps a specialization constant, tested below).
#[test]
fn overrides_take_their_defaults_and_wgsl_keeps_them() {
    let text = |target| {
        let name = "failing_override.wgsl";
        match translate(name, &read(name), target, &FrontOptions::default()).unwrap() {
            Output::Text(text) => text,
            Output::SpirV(words) => tools::spirv_dis(&words),
        }
    };
    assert!(text(WGSL).contains("override"), "{}", text(WGSL));
    for target in [SPV, MSL, HLSL, ES300] {
        let out = text(target);
        assert!(!out.contains("override"), "{target:?}: {out}");
    }
    // An override without a default has no value to write: a located error at it.
    let open = "override k: f32;\n@fragment fn main() -> @location(0) vec4<f32> { return vec4<f32>(k); }\n";
    let errors =
        translate("open.wgsl", open.as_bytes(), SPV, &FrontOptions::default()).unwrap_err();
    let (at, message) = located("open.wgsl", open.as_bytes(), &errors);
    assert_eq!(at, (1, 1), "{message}");
    assert!(message.contains("override `k` has no default"), "{message}");
}

/// A file, its text, the target, the target's `--to` (empty: none, not checked through the
/// CLI), and where the error is and what it says.
type Lacking = (
    &'static str,
    &'static str,
    Target,
    &'static str,
    (usize, usize),
    &'static str,
);

/// SPIR-V keeps an override a pipeline can set: an `OpSpecConstant` with its default and its
/// `SpecId` (`constant_id`, `@id`, or the first free one), as glslang writes it; the composite
/// built of it is an `OpSpecConstantComposite`. An override folded into another value has no
/// constant of its own, and the output holds the defaults instead, still valid.
#[test]
fn overrides_stay_specialization_constants_in_spirv() {
    let spirv = |name: &str, text: &[u8], options: &FrontOptions| {
        let output = translate(name, text, SPV, options).unwrap_or_else(|e| panic!("{name}: {e}"));
        check_output(&output, SPV, Stage::Fragment);
        let Output::SpirV(words) = output else {
            unreachable!()
        };
        tools::spirv_dis(&words)
    };
    let glslang = FrontOptions::new().via(Via::Glslang);
    for (name, options) in [
        ("failing_override.wgsl", FrontOptions::default()),
        ("failing_constant_id.frag", FrontOptions::default()),
        ("failing_constant_id.frag", glslang),
    ] {
        let dis = spirv(name, &read(name), &options);
        for line in [
            "SpecId 0",
            "OpSpecConstant %float 0.5",
            "OpSpecConstantComposite %v4float",
        ] {
            assert!(dis.contains(line), "{name}: no `{line}`:\n{dis}");
        }
    }
    let folded = "override a: f32 = 1.5;\noverride b: f32 = a * 2.0;\n@fragment fn main() -> @location(0) vec4<f32> { return vec4<f32>(a, b, 0.0, 1.0); }\n";
    let dis = spirv("folded.wgsl", folded.as_bytes(), &FrontOptions::default());
    assert!(!dis.contains("OpSpecConstant"), "{dis}");
    assert!(dis.contains("OpConstant %float 3"), "the defaults: {dis}");
}

/// Through glslang, `layout(constant_id)` constants reach every target too: glslang writes
/// `vec4(K)` as an `OpSpecConstantComposite`, which naga's SPIR-V reader cannot hold ("Initializer
/// must be a const-expression"); it is built in the function instead, so WGSL keeps the
/// override with its id and the other targets take its default.
#[test]
fn constant_id_through_glslang_reaches_every_target() {
    let name = "failing_constant_id.frag";
    let options = FrontOptions::new().via(Via::Glslang);
    for target in ALL {
        let output = translate(name, &read(name), target, &options)
            .unwrap_or_else(|e| panic!("{}: {e}", target.name()));
        check_output(&output, target, Stage::Fragment);
        if target == WGSL {
            let text = output.as_text().unwrap();
            assert!(text.contains("@id(0) override K: f32 = 0.5f;"), "{text}");
        }
    }
}

/// What MSL and HLSL lack beyond the helpers, a 4×4 `inverse`, and what GLSL ES 3.00 and
/// GLSL 3.30 lack, compute shaders, are located errors naming the target, not naga's
/// "not implemented yet" or its raw `Features(...)`; `validate --to` says the same as
/// `translate`.
#[test]
fn what_a_target_lacks_is_a_located_error_and_validate_agrees() {
    let inverse4 = "#version 450\nlayout(location=0) in vec4 v;\nlayout(location=0) out vec4 o;\nvoid main() {\n    o = inverse(mat4(v, v.yzwx, v.zwxy, v.wxyz)) * v;\n}\n";
    let compute = "#version 450\nlayout(local_size_x = 1) in;\nlayout(set=0, binding=0) buffer B { float x[]; } b;\nvoid main() {\n    b.x[0] = 1.0;\n}\n";
    let cases: [Lacking; 4] = [
        (
            "inverse4.frag",
            inverse4,
            MSL,
            "msl",
            (5, 9),
            "MSL output cannot hold `inverse` of a 4x4 matrix",
        ),
        (
            "inverse4.frag",
            inverse4,
            HLSL,
            "hlsl",
            (5, 9),
            "HLSL output cannot hold `inverse` of a 4x4 matrix",
        ),
        (
            "compute.comp",
            compute,
            ES300,
            "glsl",
            (4, 1),
            "GLSL ES 3.00 has no compute shaders",
        ),
        (
            "compute.comp",
            compute,
            Target::Glsl(GlslVersion::Desktop330),
            "",
            (4, 1),
            "GLSL 3.30 has no compute shaders",
        ),
    ];
    let dir = tempfile::tempdir().unwrap();
    for (name, text, target, to, at, message) in cases {
        let errors =
            translate(name, text.as_bytes(), target, &FrontOptions::default()).unwrap_err();
        let (line_col, first) = located(name, text.as_bytes(), &errors);
        assert_eq!(line_col, at, "{name} → {target:?}: {first}");
        assert!(first.contains(message), "{name} → {target:?}: {first}");
        if to.is_empty() {
            continue;
        }
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        let expected = format!("{}:{}:{}: error: {message}", path.display(), at.0, at.1);
        for command in ["translate", "validate"] {
            let out = halfway_cli()
                .arg(command)
                .arg(&path)
                .args(["--to", to])
                .args(if command == "translate" {
                    &["-o", "-"][..]
                } else {
                    &[][..]
                })
                .output()
                .unwrap();
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert_eq!(
                out.status.code(),
                Some(1),
                "{command} {name} --to {to}: {stderr}"
            );
            assert!(
                stderr.contains(&expected),
                "{command} {name} --to {to}: {stderr}"
            );
        }
        // Without --to, validate answers for the front end only, which accepts both.
        let out = halfway_cli().arg("validate").arg(&path).output().unwrap();
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// A fragment shader whose matrix changes with the pixel; `RESULT` is what it writes.
fn matrix_shader(size: usize, result: &str) -> String {
    let matrix = match size {
        2 => "mat2(2.0 + c.x, c.y, 0.5 - c.x, 3.0 - c.y)",
        _ => "mat3(2.0 + c.x, c.y, 0.5, 0.25, 3.0 - c.y, c.x, c.y * 0.5, 0.75, 2.5 + c.x * c.y)",
    };
    format!(
        "#version 450\nlayout(location=0) out vec4 o;\nvoid main() {{\n    vec2 c = gl_FragCoord.xy / 8.0;\n    mat{size} m = {matrix};\n    mat{size} i = inverse(m);\n    o = {result};\n}}\n"
    )
}

/// The RGBA32F image of `frag` (a file) drawn over a full-screen triangle on lavapipe, and the
/// number of pixels it covered (its alpha is 0.25, the clear colour's is not).
fn draw(dir: &std::path::Path, frag: &std::path::Path) -> (Vec<[f32; 4]>, usize) {
    let vert = dir.join("full.vert");
    std::fs::write(
        &vert,
        "#version 450\nvoid main() {\n    vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));\n    gl_Position = vec4(p * 2.0 - 1.0, 0.5, 1.0);\n}\n",
    )
    .unwrap();
    let scene = Scene {
        width: 16,
        height: 16,
        ..Scene::default()
    };
    let rendered = Program::from_files(&vert, frag)
        .unwrap()
        .scene(scene)
        .render()
        .unwrap_or_else(|e| panic!("{}: {e}", frag.display()));
    rendered.assert_no_validation_messages();
    let pixels = rendered.float_image().pixels.clone();
    let covered = pixels.iter().filter(|p| p[3] == 0.25).count();
    (pixels, covered)
}

/// The MSL and HLSL `inverse` helpers compute the inverse: the HLSL halfway writes, read by
/// glslang's HLSL front end (the independent reader) and drawn on lavapipe, gives per pixel
/// what the GLSL source gives through SPIR-V's own `MatrixInverse` (lavapipe's inverse), and
/// times the matrix it gives the identity.
#[test]
fn inverse_helpers_draw_what_spirvs_matrix_inverse_draws() {
    let dir = tempfile::tempdir().unwrap();
    let columns = |size: usize, of: &str| -> Vec<String> {
        match size {
            2 => vec![
                format!("vec4({of}[0], {of}[1].x, 0.25)"),
                format!("vec4({of}[1].y, 0.0, 0.0, 0.25)"),
            ],
            _ => (0..3).map(|k| format!("vec4({of}[{k}], 0.25)")).collect(),
        }
    };
    let mut checked = 0;
    for size in [2, 3] {
        let product = "(i * m)".to_owned();
        for (k, (inverse, identity)) in columns(size, "i")
            .into_iter()
            .zip(columns(size, &product))
            .enumerate()
        {
            let glsl = matrix_shader(size, &inverse);
            let native = dir.path().join(format!("native{size}_{k}.frag"));
            std::fs::write(&native, &glsl).unwrap();
            let (expected, covered) = draw(dir.path(), &native);
            assert!(covered >= 128, "mat{size}: {covered} pixels drawn");
            for (text, truth) in [
                (glsl, expected.clone()),
                (matrix_shader(size, &identity), vec![]),
            ] {
                let parsed = halfway::parse(
                    &Source::new("m.frag", text.as_str()),
                    &FrontOptions::default(),
                )
                .unwrap();
                let hlsl = halfway::write(&parsed, HLSL).unwrap();
                let hlsl_text = hlsl.as_text().unwrap();
                assert!(
                    hlsl_text.contains(&format!("halfway_inverse{size}x{size}")),
                    "{hlsl_text}"
                );
                let hlsl_path = dir.path().join("m.hlsl");
                std::fs::write(&hlsl_path, hlsl_text).unwrap();
                let spv = tools::glslang_validator_hlsl(
                    hlsl_path.to_str().unwrap(),
                    Stage::Fragment,
                    "main",
                    true,
                )
                .unwrap_or_else(|e| panic!("{e}\n{hlsl_text}"));
                let spv_path = dir.path().join(format!("helper{size}_{k}.spv"));
                std::fs::write(&spv_path, spv).unwrap();
                let (got, _) = draw(dir.path(), &spv_path);
                for (p, pixel) in got.iter().enumerate().filter(|(_, p)| p[3] == 0.25) {
                    for c in 0..3 {
                        let want = match truth.is_empty() {
                            // The identity's column k (2×2: (m00, m01, m10), then (m11, 0, 0)).
                            true => match size {
                                2 => [1.0, 0.0, 0.0][c],
                                _ => f32::from(u8::from(c == k)),
                            },
                            false => truth[p][c],
                        };
                        assert!(
                            (pixel[c] - want).abs() <= 1e-5 * want.abs().max(1.0),
                            "mat{size} column {k}, pixel {p}, channel {c}: {} where {want}",
                            pixel[c]
                        );
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked > 1000, "{checked} values checked");
}
