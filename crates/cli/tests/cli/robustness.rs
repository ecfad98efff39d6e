//! Robustness: the inputs in `tests/robustness/` (found by mutation testing; see its README)
//! and the classes they stand for. Every input ends either as a file its independent checker
//! accepts (spirv-val, naga's WGSL parser, glslangValidator) or as a located error that is
//! not a caught panic; no input aborts the process.

use assert_cmd::Command;
use halfway::{Diagnostics, FrontOptions, Output, Source, Stage, Target};
use halfway::{GlslVersion, MslVersion, ShaderModel};

use crate::tools;

pub(crate) const DIR: &str = "tests/robustness";

pub(crate) fn halfway_cli() -> Command {
    let mut cmd = crate::halfway();
    cmd.env("NO_COLOR", "1")
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .timeout(std::time::Duration::from_secs(120));
    cmd
}

/// Reads `name` (a file in [`DIR`] or a generated text) and writes it to `target`.
pub(crate) fn translate(
    name: &str,
    text: &[u8],
    target: Target,
    options: &FrontOptions,
) -> Result<Output, Diagnostics> {
    let parsed = halfway::parse(&Source::new(name, text), options)?;
    halfway::write(&parsed, target)
}

pub(crate) fn read(name: &str) -> Vec<u8> {
    std::fs::read(crate::tools::workspace_root().join(DIR).join(name)).unwrap()
}

/// Holds an output to its independent checker.
pub(crate) fn check_output(output: &Output, target: Target, stage: Stage) {
    match (output, target) {
        (Output::SpirV(words), _) => tools::spirv_val(words),
        (Output::Text(text), Target::Wgsl) => tools::wgsl_roundtrip(text),
        (Output::Text(text), Target::Glsl(_)) => tools::glslang_validator(text, stage),
        (Output::Text(text), Target::Essl100(_)) => tools::essl100_validator(text, stage),
        (Output::Text(text), Target::Hlsl(_)) => tools::hlsl_validator(text, stage, "main"),
        // No Metal compiler runs on Linux (NOTES.md); naga validated the module it wrote.
        (Output::Text(_), Target::Msl(_)) => {}
        (Output::Text(_), Target::SpirV) => panic!("SPIR-V output as text"),
    }
}

/// Asserts that every diagnostic is located and none is a caught panic, in either form
/// (`tools::caught_panic`); returns the first's line and column and message.
pub(crate) fn located(name: &str, text: &[u8], errors: &Diagnostics) -> ((usize, usize), String) {
    let text = String::from_utf8_lossy(text);
    for d in &errors.0 {
        assert!(
            !tools::caught_panic(d),
            "{name}: a caught panic, not a diagnostic: {} ({})",
            d.message,
            d.notes.join("; ")
        );
        assert!(
            d.line_col(&text).is_some(),
            "{name}: an error without a location: {}",
            d.message
        );
    }
    (
        errors.0[0].line_col(&text).unwrap(),
        errors.first_message().to_owned(),
    )
}

/// Where the error is (line, column) and what its message says; `None`: a valid output.
pub(crate) type Expected = Option<((usize, usize), &'static str)>;

/// A generated input at a nesting depth.
type Generator<'a> = &'a dyn Fn(usize) -> String;

pub(crate) const WGSL: Target = Target::Wgsl;
pub(crate) const SPV: Target = Target::SpirV;
pub(crate) const ES300: Target = Target::Glsl(GlslVersion::Es300);
pub(crate) const MSL: Target = Target::Msl(MslVersion::DEFAULT);
pub(crate) const HLSL: Target = Target::Hlsl(ShaderModel::DEFAULT);

/// Each stored input, the target it was found with, and where and what the error is (`None`:
/// it must translate to a valid file). The `glslang_*` ones need the worker process and are
/// tested through the CLI below.
#[test]
fn each_stored_input_is_a_located_error_or_a_valid_file() {
    #[rustfmt::skip]
    let cases: &[(&str, Target, Expected)] = &[
        ("contained_hlsl_immediates.vert", HLSL, None),
        ("contained_hlsl_immediates.vert", WGSL, Some(((5, 31), "WGSL has no immediate data (push constants): `VertexPushConstants`"))),
        ("contained_msl_f64.frag", MSL, Some(((4, 18), "Metal has no 64-bit floating point"))),
        ("contained_msl_f64.frag", WGSL, Some(((4, 18), "WGSL has no 64-bit floating point"))),
        ("contained_wgsl_unreachable.wgsl", WGSL, Some(((2, 11), "cannot write this `override`'s initializer"))),
        ("contained_wgsl_unreachable.wgsl", SPV, Some(((1, 11), "the file declares no entry point, and SPIR-V output needs one"))),
        ("glsl_out_bitcount.frag", ES300, Some(((5, 9), "GLSL ES 3.00 has no `bitCount`"))),
        ("invalid_spv_case_construct_min.wgsl", SPV, Some(((12, 17), "two `switch` statements that `continue`"))),
        ("invalid_spv_samplemask_min.wgsl", SPV, Some(((2, 31), "`sample_mask` built-in"))),
        ("invalid_spv_workgroup_in_fragment.wgsl", SPV, Some(((4, 1), "the fragment entry point `main` uses the workgroup variable `shared_sum`"))),
        ("invalid_spv_workgroup_in_fragment.wgsl", WGSL, Some(((4, 1), "only compute shaders have workgroup memory"))),
        ("invalid_wgsl_array_nesting.frag", WGSL, Some(((3, 7), "array types nested more than 190 deep"))),
        ("invalid_wgsl_legacy_if_127.frag", WGSL, Some(((3, 1286), "at most 127 nested blocks"))),
        ("invalid_wgsl_uniform_array.frag", WGSL, None),
        ("invalid_wgsl_uniform_float_array.frag", WGSL, None),
        ("invalid_wgsl_uniform_mat2.frag", WGSL, None),
        ("partly_unlocated_nbit_literal.frag", WGSL, Some(((4, 14), "NotSupported64BitLiteral"))),
        ("partly_unlocated_unexpected_char.frag", WGSL, Some(((4, 19), "UnexpectedCharacter"))),
        ("unlocated_float_parsing.frag", WGSL, Some(((3, 10), "FloatParsingError"))),
        ("unlocated_integer_overflow.frag", WGSL, Some(((3, 2), "IntegerOverflow"))),
        ("unlocated_nbit_literal.frag", WGSL, Some(((3, 3), "NotSupported64BitLiteral"))),
        ("unlocated_unexpected_char.frag", WGSL, Some(((5, 10), "UnexpectedCharacter"))),
        ("unlocated_wgsl_builtin_type.wgsl", WGSL, Some(((2, 18), "Built-in type for ViewIndex is invalid"))),
        ("unlocated_wgsl_index_oob.wgsl", WGSL, Some(((8, 29), "Index 2147483648 is out of bounds"))),
        ("unlocated_wgsl_internal_fe.wgsl", WGSL, Some(((1, 1), "internal WGSL front end error"))),
        ("unlocated_wgsl_type_too_large.wgsl", WGSL, Some(((1, 37), "type is too large"))),
    ];
    for &(name, target, expected) in cases {
        assert_stored_input(name, target, expected);
    }
}

/// The stored input `name` translated to `target`: a file its checker accepts where
/// `expected` is `None`, else the error at `expected`'s line and column with its words.
pub(crate) fn assert_stored_input(name: &str, target: Target, expected: Expected) {
    let text = read(name);
    let stage = Source::new(name, text.clone())
        .stage_from_extension()
        .unwrap_or(Stage::Fragment);
    let what = format!("{name} → {}", target.name());
    match (
        translate(name, &text, target, &FrontOptions::default()),
        expected,
    ) {
        (Ok(output), None) => check_output(&output, target, stage),
        (Err(errors), Some((at, message))) => {
            let (line_col, first) = located(name, &text, &errors);
            assert_eq!(line_col, at, "{what}: {first}");
            assert!(first.contains(message), "{what}: {first}");
        }
        (Ok(_), Some(_)) => panic!("{what}: translated, but should be refused"),
        (Err(e), None) => panic!("{what}: refused, but should translate: {e}"),
    }
}

/// glslang rejects a file that is only `}` as HLSL; the error names line 1, column 1 (the
/// stored input was reported without a location once).
#[test]
fn glslang_rejecting_hlsl_is_located() {
    let name = "unlocated_hlsl_glslang_rejected.hlsl";
    let out = halfway_cli()
        .args(["translate", &format!("{DIR}/{name}")])
        .args(["--stage", "frag", "--entry", "PSMain", "--to", "wgsl"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.starts_with(&format!("{DIR}/{name}:1:1: error: HLSL parsing failed\n")),
        "{stderr}"
    );
    assert!(stderr.contains("1 │ }"), "no excerpt: {stderr}");
    assert!(out.stdout.is_empty(), "wrote output");
}

/// glslang segfaults on these HLSL inputs (Debian's glslangValidator too): the worker process
/// dies, halfway reports it at the file and exits 1.
#[test]
fn glslang_crashes_on_hlsl_end_as_located_errors_through_the_cli() {
    for name in ["glslang_segv_decrement.hlsl", "glslang_segv_struct.hlsl"] {
        let out = halfway_cli()
            .args(["translate", &format!("{DIR}/{name}")])
            .args(["--stage", "frag", "--entry", "PSMain", "--to", "wgsl"])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}: {stderr}");
        assert!(
            stderr.starts_with(&format!(
                "{DIR}/{name}:1:1: error: glslang crashed on this input"
            )),
            "{name}: {stderr}"
        );
    }
}

/// glslang prints its built-in declarations to stdout for a file with two `#version` lines;
/// the worker's answer travels on its own channel, so the errors come through located.
#[test]
fn glslang_printing_to_stdout_does_not_hide_the_workers_answer() {
    let path = format!("{DIR}/glslang_worker_noanswer.comp");
    let out = halfway_cli().args(["validate", &path]).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(!stderr.contains("gave no answer"), "{stderr}");
    assert!(
        stderr.contains(&format!("{path}:2:1: error: '#version' : must occur first")),
        "{stderr}"
    );
}

/// The three generated inputs of the robustness README (each aborted the process with a stack
/// overflow) and variants of each class: braceless statement chains, `else if` chains,
/// conditionals, prefix operators and binary-operator chains, in legacy GLSL, GLSL 450, WGSL
/// and HLSL.
#[test]
fn deep_statement_and_expression_chains_are_refused_with_the_limit() {
    let legacy = |body: String| {
        format!("precision mediump float;\nuniform float u;\nvoid main() {{\n{body}\n}}\n")
    };
    let glsl450 = |body: String| {
        format!("#version 450\nlayout(location=0) out vec4 o;\nlayout(location=0) in float u;\nvoid main() {{\n{body}\n}}\n")
    };
    let wgsl = |body: String| {
        format!("@fragment fn main(@location(0) u: f32) -> @location(0) vec4<f32> {{\n{body}\n}}\n")
    };
    let cases = [
        (
            "deep_if.frag",
            legacy("if (true) ".repeat(5000) + "gl_FragColor = vec4(1.0);"),
        ),
        (
            "deep_while.frag",
            glsl450("while (false) ".repeat(5000) + "o = vec4(1.0);"),
        ),
        (
            "deep_unary.wgsl",
            wgsl(format!("return vec4<f32>({}1.0);", "- ".repeat(20_000))),
        ),
        (
            "deep_for.frag",
            legacy("for (int i = 0; i < 2; i++) ".repeat(3000) + "gl_FragColor = vec4(1.0);"),
        ),
        (
            "deep_else_if.frag",
            glsl450(
                "if (u > 0.0) { o = vec4(0.0); } ".to_owned()
                    + &"else if (u > 1.0) { o = vec4(1.0); } ".repeat(3000),
            ),
        ),
        (
            "deep_ternary.frag",
            legacy(format!(
                "gl_FragColor = vec4({}1.0);",
                "u > 0.0 ? 0.5 : ".repeat(3000)
            )),
        ),
        (
            "deep_not.frag",
            glsl450(format!(
                "bool b = {}(u > 0.0); o = vec4(float(b));",
                "!".repeat(5000)
            )),
        ),
        (
            "deep_if.wgsl",
            wgsl(
                "if u > 0.0 { ".repeat(3000)
                    + "return vec4<f32>(1.0);"
                    + &"}".repeat(3000)
                    + " return vec4<f32>(0.0);",
            ),
        ),
        (
            "deep_neg.wgsl",
            wgsl(format!(
                "return vec4<f32>({}u);",
                "-(".repeat(3000) + &")".repeat(3000)
            )),
        ),
        // A macro hides the depth until naga expands it.
        (
            "deep_macro.frag",
            format!(
                "#version 450\nlayout(location=0) out vec4 o;\n#define X while (false)\nvoid main() {{\n{}o = vec4(1.0);\n}}\n",
                "X ".repeat(5000)
            ),
        ),
        // Binary chains close every level, but naga's expression trees are as deep.
        (
            "deep_sum.frag",
            glsl450(format!("o = vec4(u{});", " + u".repeat(20_000))),
        ),
        (
            "deep_product.wgsl",
            wgsl(format!("return vec4<f32>(u{});", " * u".repeat(20_000))),
        ),
        (
            "deep_sum.hlsl",
            format!(
                "float4 PSMain(float4 p : SV_Position) : SV_Target {{ float u = p.x; return float4(u{}, 1, 1, 1); }}",
                " + u".repeat(20_000)
            ),
        ),
    ];
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in cases {
        let path = dir.path().join(name);
        std::fs::write(&path, &text).unwrap();
        for target in ["spv", "wgsl", "msl"] {
            let out = halfway_cli()
                .arg("translate")
                .arg(&path)
                .args(["--to", target, "-o", "-"])
                .args(["--stage", "frag", "--entry", "PSMain"])
                .output()
                .unwrap();
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(1), "{name} → {target}: {stderr}");
            let first = stderr.lines().next().unwrap_or("");
            let limit = if name.starts_with("deep_sum") || name.starts_with("deep_product") {
                ": error: an expression chains more than 1024 binary operators"
            } else {
                ": error: nesting deeper than 256 levels"
            };
            assert!(first.contains(limit), "{name} → {target}: {first}");
            let place = first.strip_prefix(path.to_str().unwrap()).unwrap();
            assert!(
                place.starts_with(':')
                    && place[1..]
                        .split(':')
                        .take(2)
                        .all(|n| n.parse::<usize>().is_ok()),
                "{name}: not located: {first}"
            );
            assert!(out.stdout.is_empty(), "{name}: wrote output");
        }
    }
}

/// Just under the limit, the same chains translate: SPIR-V (control-flow depth about 1024)
/// holds them, WGSL refuses more than 127 nested blocks with its own error, and every output
/// written passes its checker.
#[test]
fn chains_under_the_limit_translate_where_the_target_holds_them() {
    let depth = halfway::guard::MAX_NESTING - 8;
    let text = format!(
        "precision mediump float;\nuniform float u;\nvoid main() {{\n{}gl_FragColor = vec4({}1.0);\n}}\n",
        "if (u > 0.0) ".repeat(depth),
        "- ".repeat(4)
    );
    let options = FrontOptions::default();
    for target in [SPV, MSL, HLSL, ES300] {
        let output = translate("chain.frag", text.as_bytes(), target, &options)
            .unwrap_or_else(|e| panic!("{target:?}: {e}"));
        check_output(&output, target, Stage::Fragment);
    }
    let error = translate("chain.frag", text.as_bytes(), WGSL, &options).unwrap_err();
    let (_, message) = located("chain.frag", text.as_bytes(), &error);
    assert!(message.contains("at most 127 nested blocks"), "{message}");
}

/// The WGSL limits are exact: every nesting the check lets through reads back in naga's WGSL
/// parser, and the first one it refuses names the limit.
#[test]
fn wgsl_nesting_limits_are_exact() {
    let blocks = |k: usize| {
        format!(
            "precision mediump float;\nuniform float u;\nvoid main() {{\n{}gl_FragColor = vec4(1.0);\n}}\n",
            "if (u > 0.0) ".repeat(k),
        )
    };
    let arrays = |k: usize| {
        format!(
            "#version 450\nlayout(location = 0) out vec4 o;\nfloat x{};\nvoid main() {{ o = vec4(1.0); }}\n",
            "[1]".repeat(k)
        )
    };
    let chain = |k: usize| {
        format!(
            "#version 450\nlayout(location = 0) out vec4 o;\nlayout(location = 0) in float y;\nvoid main() {{ float x = y; o = vec4(x{}); }}\n",
            " + x".repeat(k)
        )
    };
    let cases: [(&str, Generator, std::ops::Range<usize>, &str); 3] = [
        (
            "chain.frag",
            &chain,
            50..80,
            "expressions nested more than 64 deep",
        ),
        (
            "blocks.frag",
            &blocks,
            120..132,
            "at most 127 nested blocks",
        ),
        (
            "arrays.frag",
            &arrays,
            180..200,
            "array types nested more than 190 deep",
        ),
    ];
    for (name, make, range, limit) in cases {
        let (mut accepted, mut refused) = (0, 0);
        for k in range {
            let text = make(k);
            match translate(name, text.as_bytes(), WGSL, &FrontOptions::default()) {
                Ok(output) => {
                    assert_eq!(
                        refused, 0,
                        "{name}: {k} accepted after a shallower one was refused"
                    );
                    tools::wgsl_roundtrip(output.as_text().unwrap());
                    accepted += 1;
                }
                Err(e) => {
                    let (_, message) = located(name, text.as_bytes(), &e);
                    assert!(message.contains(limit), "{name} at {k}: {message}");
                    refused += 1;
                }
            }
        }
        assert!(
            accepted > 0 && refused > 0,
            "{name}: the range must straddle the limit"
        );
    }
}

/// `@builtin(sample_mask)` in every position an entry point can have it: SPIR-V and GLSL
/// refuse it (naga would write a scalar where both need an array), the other targets write
/// it (HLSL checked by glslang's HLSL front end).
#[test]
fn sample_mask_is_refused_for_spirv_and_glsl_in_every_position() {
    let inputs = [
        "@fragment fn main(@builtin(sample_mask) m: u32) -> @location(0) vec4<f32> { return vec4<f32>(f32(m)); }",
        "struct In { @builtin(sample_mask) m: u32, @location(0) c: f32 }\n@fragment fn main(i: In) -> @location(0) vec4<f32> { return vec4<f32>(f32(i.m) * i.c); }",
        "struct Out { @builtin(sample_mask) m: u32, @location(0) c: vec4<f32> }\n@fragment fn main() -> Out { return Out(1u, vec4<f32>(1.0)); }",
    ];
    for text in inputs {
        for target in [SPV, ES300, Target::Glsl(GlslVersion::Desktop450)] {
            let error =
                translate("m.wgsl", text.as_bytes(), target, &FrontOptions::default()).unwrap_err();
            let (_, message) = located("m.wgsl", text.as_bytes(), &error);
            assert!(
                message.contains("cannot carry a `sample_mask` built-in"),
                "{message}"
            );
        }
        for target in [WGSL, MSL, HLSL] {
            let output =
                translate("m.wgsl", text.as_bytes(), target, &FrontOptions::default()).unwrap();
            check_output(&output, target, Stage::Fragment);
        }
    }
}

/// One `switch` that `continue`s a loop is written correctly; two in one loop are refused;
/// two in separate loops are fine.
#[test]
fn switches_that_continue_are_refused_only_where_naga_breaks_them() {
    let switch = "switch y { case 1 { y = 2; } default { continue; } }";
    let one = format!("@compute @workgroup_size(1) fn main() {{ var y: i32; loop {{ {switch} y = y + 1; if y > 3 {{ break; }} }} }}");
    let separate = format!("@compute @workgroup_size(1) fn main() {{ var y: i32; loop {{ {switch} if y > 3 {{ break; }} }} loop {{ {switch} if y > 3 {{ break; }} }} }}");
    let two = format!("@compute @workgroup_size(1) fn main() {{ var y: i32; loop {{ {switch} {switch} if y > 3 {{ break; }} }} }}");
    for ok in [&one, &separate] {
        let output = translate("s.wgsl", ok.as_bytes(), SPV, &FrontOptions::default()).unwrap();
        check_output(&output, SPV, Stage::Compute);
    }
    let error = translate("s.wgsl", two.as_bytes(), SPV, &FrontOptions::default()).unwrap_err();
    let (_, message) = located("s.wgsl", two.as_bytes(), &error);
    assert!(message.contains("two `switch`"), "{message}");
}

/// GLSL ES 3.10 added the integer bit functions and 4x8 packing (ESSL 3.10 section 8.8 and
/// 8.4): each is refused for ES 3.00 by its name, and written for ES 3.10, which glslang
/// accepts. What ES 3.00 has (`packHalf2x16`, `floatBitsToUint`) translates.
#[test]
fn glsl_es_300_output_has_only_es_300_functions() {
    let shader = |expr: &str| {
        format!("#version 450\nlayout(location = 0) out vec4 o;\nlayout(location = 0) flat in uint u;\nlayout(location = 1) flat in int i;\nlayout(location = 2) in vec4 v;\nvoid main() {{ o = vec4(float({expr})); }}\n")
    };
    let es310 = [
        ("bitCount", "bitCount(u)"),
        ("bitfieldReverse", "bitfieldReverse(u)"),
        ("bitfieldExtract", "bitfieldExtract(i, 1, 2)"),
        ("bitfieldInsert", "bitfieldInsert(u, 1u, 1, 2)"),
        ("findLSB", "findLSB(u)"),
        ("findMSB", "findMSB(i)"),
        ("packUnorm4x8", "packUnorm4x8(v)"),
        ("packSnorm4x8", "packSnorm4x8(v)"),
        ("unpackUnorm4x8", "unpackUnorm4x8(u).x"),
        ("unpackSnorm4x8", "unpackSnorm4x8(u).x"),
    ];
    for (name, expr) in es310 {
        let text = shader(expr);
        let error =
            translate("f.frag", text.as_bytes(), ES300, &FrontOptions::default()).unwrap_err();
        let (_, message) = located("f.frag", text.as_bytes(), &error);
        assert_eq!(message, format!("GLSL ES 3.00 has no `{name}`"));
        let target = Target::Glsl(GlslVersion::Es310);
        let output =
            translate("f.frag", text.as_bytes(), target, &FrontOptions::default()).unwrap();
        check_output(&output, target, Stage::Fragment);
    }
    for expr in ["packHalf2x16(v.xy)", "floatBitsToUint(v.x)"] {
        let text = shader(expr);
        let output = translate("f.frag", text.as_bytes(), ES300, &FrontOptions::default()).unwrap();
        check_output(&output, ES300, Stage::Fragment);
    }
}

/// Doubles: MSL, GLSL ES and GLSL 3.30 have none, so they are refused there at the first
/// use; GLSL 4.50 and SPIR-V output carry them.
#[test]
fn doubles_are_refused_only_where_the_target_has_none() {
    let text = "#version 450\nlayout(location = 0) out vec4 o;\nlayout(location = 0) in float x;\nvoid main() {\n    double d = double(x) * double(2.0);\n    o = vec4(float(d));\n}\n";
    for target in [MSL, ES300, Target::Glsl(GlslVersion::Desktop330)] {
        let error =
            translate("d.frag", text.as_bytes(), target, &FrontOptions::default()).unwrap_err();
        let (at, message) = located("d.frag", text.as_bytes(), &error);
        assert_eq!(at.0, 5, "{target:?}: {message}");
        assert!(message.contains("64-bit floating point"), "{message}");
    }
    for target in [SPV, Target::Glsl(GlslVersion::Desktop450)] {
        let output =
            translate("d.frag", text.as_bytes(), target, &FrontOptions::default()).unwrap();
        check_output(&output, target, Stage::Fragment);
    }
}

/// A million-character line: the message stays small, and the header and the excerpt agree
/// on the column.
#[test]
fn a_huge_line_gives_a_small_message() {
    let text = format!("{}nope{}\n", "x".repeat(900_000), "y".repeat(100_000));
    let diag = halfway::Diagnostic::error("long.frag", "Unknown variable: nope")
        .with_span(900_000..900_004)
        .with_label("here");
    let rendered = diag.render(&text, false);
    assert!(rendered.len() < 1_000, "{} bytes", rendered.len());
    assert!(
        rendered.starts_with("long.frag:1:900001: error: "),
        "{rendered}"
    );
    assert_eq!(
        rendered.matches("long.frag:1:900001").count(),
        2,
        "{rendered}"
    );
    assert!(rendered.contains("xnopey"), "{rendered}");
    // The same through naga's own spans, on a line of 50,000 characters.
    let text = format!(
        "#version 450\nlayout(location = 0) out vec4 o;\nvoid main() {{ float a = 0.0; {} o = vec4(nope); }}\n",
        "a += 1.0; ".repeat(5_000)
    );
    let errors =
        translate("long.frag", text.as_bytes(), WGSL, &FrontOptions::default()).unwrap_err();
    let rendered = errors.render(&text, false);
    assert!(rendered.len() < 1_000, "{} bytes", rendered.len());
    let (line, col) = errors.0[0].line_col(&text).unwrap();
    assert_eq!(line, 3);
    assert_eq!(
        rendered.matches(&format!("long.frag:3:{col}")).count(),
        2,
        "{rendered}"
    );
    assert!(rendered.contains("vec4(nope)"), "{rendered}");
}

/// Found by the fuzzer: a function with a result that ends in `discard` leaves naga's GLSL
/// writer without a `return`, which GLSL rejects. GLSL output is refused, located; the other
/// targets write it validly. (The fuzzer's HLSL original, with `return color;` after the
/// `discard`, now reaches naga legalised: the dead `return` and the result are gone, and every
/// target holds it.)
#[test]
fn a_function_ending_in_discard_is_refused_for_glsl_only() {
    let text = "#version 450\nlayout(location=0) out vec4 o;\nfloat f() { discard; }\nvoid main() { o = vec4(f()); }\n";
    for target in [ES300, Target::Glsl(GlslVersion::Desktop450)] {
        let error = translate(
            "kill.frag",
            text.as_bytes(),
            target,
            &FrontOptions::default(),
        )
        .unwrap_err();
        let (at, message) = located("kill.frag", text.as_bytes(), &error);
        assert_eq!(at, (3, 13), "{message}");
        assert!(
            message.contains("returns a value but ends in `discard`"),
            "{message}"
        );
    }
    for target in [SPV, WGSL] {
        let output = translate(
            "kill.frag",
            text.as_bytes(),
            target,
            &FrontOptions::default(),
        )
        .unwrap();
        check_output(&output, target, Stage::Fragment);
    }
    let hlsl = "float4 PSMain(float4 color : COLOR0) : SV_Target\n{\n    {\n        discard;\n    }\n    return color;\n}\n";
    let options = FrontOptions::new().stage(Stage::Fragment).entry("PSMain");
    for target in [ES300, Target::Glsl(GlslVersion::Desktop450), SPV, WGSL] {
        let output = translate("kill.hlsl", hlsl.as_bytes(), target, &options).unwrap();
        check_output(&output, target, Stage::Fragment);
    }
}

/// glslang's HLSL grammar errors come as `(LINE): error at column COL, ...`, not in its
/// `ERROR: 0:LINE:` form: the column is taken as given.
#[test]
fn glslang_grammar_errors_keep_their_column() {
    let text = "// a comment line\nfloat4 PSMain() : SV_Target { return 1; } }\n";
    let options = FrontOptions::new().stage(Stage::Fragment).entry("PSMain");
    let error = translate("g.hlsl", text.as_bytes(), WGSL, &options).unwrap_err();
    let (at, message) = located("g.hlsl", text.as_bytes(), &error);
    assert_eq!(at, (2, 41), "{message}");
    assert_eq!(message, "HLSL parsing failed");
}

/// Errors found in a module that glslang compiled from HLSL name the HLSL line: glslang's
/// `OpLine`s map the module's spans (SPIR-V offsets) back to the source. Each back end's
/// refusal is checked at the line of the statement that holds the construct.
#[test]
fn errors_in_modules_compiled_from_hlsl_name_the_hlsl_line() {
    let hlsl = "cbuffer Params { uint mask; float scale; };\n\
                \n\
                float4 PSMain(float4 pos : SV_Position) : SV_Target\n\
                {\n\
                \x20   uint n = countbits(mask);\n\
                \x20   double d = (double)scale * 2.0;\n\
                \x20   return float4(n, (float)d, 0, 1);\n\
                }\n";
    let options = FrontOptions::new()
        .stage(Stage::Fragment)
        .entry("PSMain")
        .language(halfway::InputLanguage::Hlsl);
    for (target, line, message) in [
        (ES300, 5, "GLSL ES 3.00 has no `bitCount`"),
        (MSL, 6, "Metal has no 64-bit floating point (`double`)"),
    ] {
        let error = translate("p.hlsl", hlsl.as_bytes(), target, &options).unwrap_err();
        let ((at_line, at_column), got) = located("p.hlsl", hlsl.as_bytes(), &error);
        assert_eq!(got, message);
        assert_eq!((at_line, at_column), (line, 5), "{target:?}: {error}");
    }
}

/// Debug SPIR-V, as `glslangValidator -g` writes it, has `OpLine` before each `OpFunction`,
/// which naga's reader refuses; halfway reads it (and writes the same shader as without -g).
#[test]
fn spirv_with_debug_lines_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let frag = dir.path().join("s.frag");
    std::fs::write(
        &frag,
        "#version 450\nlayout(location = 0) in vec3 n;\nlayout(location = 0) out vec4 o;\nvoid main() {\n    o = vec4(normalize(n), 1.0);\n}\n",
    )
    .unwrap();
    let compile = |debug: bool| {
        let out = dir.path().join(if debug { "g.spv" } else { "plain.spv" });
        let mut cmd = std::process::Command::new("glslangValidator");
        cmd.arg("-V").arg(&frag).arg("-o").arg(&out);
        if debug {
            cmd.arg("-g");
        }
        let status = cmd
            .output()
            .expect("glslangValidator (scripts/setup.sh installs it)");
        assert!(status.status.success(), "{status:?}");
        std::fs::read(&out).unwrap()
    };
    let (debug, plain) = (compile(true), compile(false));
    let wgsl = |bytes: &[u8]| match translate("s.spv", bytes, Target::Wgsl, &FrontOptions::new()) {
        Ok(Output::Text(text)) => text,
        other => panic!("{other:?}"),
    };
    let from_debug = wgsl(&debug);
    assert_eq!(from_debug, wgsl(&plain));
    tools::wgsl_roundtrip(&from_debug);
}

/// A macro can hide depth from the text check in HLSL as in GLSL; glslang expands it and
/// writes SPIR-V nested as deep (5,000 `if`s: spirv-val's control-flow limit is 1,023), so
/// HLSL is counted after expansion too, and the error points into the macro's body.
#[test]
fn macro_hidden_depth_in_hlsl_is_counted_after_expansion() {
    let deep = |n: usize| {
        format!(
            "#define W if (c.x < 2.0)\nfloat4 PSMain(float4 p : SV_Position) : SV_Target {{\n    float4 c = p;\n    {}c = 1;\n    return c;\n}}\n",
            "W ".repeat(n)
        )
    };
    let options = FrontOptions::new()
        .stage(Stage::Fragment)
        .entry("PSMain")
        .language(halfway::InputLanguage::Hlsl);
    let text = deep(5000);
    let error = translate("m.hlsl", text.as_bytes(), SPV, &options).unwrap_err();
    let ((line, _), message) = located("m.hlsl", text.as_bytes(), &error);
    assert_eq!(line, 1, "{error}");
    assert!(
        message.starts_with("nesting deeper than 256 levels"),
        "{message}"
    );
    let shallow = deep(100);
    let output = translate("m.hlsl", shallow.as_bytes(), SPV, &options).unwrap();
    check_output(&output, SPV, Stage::Fragment);
}

/// naga's GLSL writer panics on an array of textures (GLSL combines each texture with its
/// sampler); GLSL output refuses it at the declaration, SPIR-V and WGSL hold it.
#[test]
fn an_array_of_textures_is_refused_for_glsl_at_its_declaration() {
    let text = "enable wgpu_binding_array;\n\
                @group(0) @binding(0) var textures: binding_array<texture_2d<f32>, 2>;\n\
                @group(0) @binding(1) var smp: sampler;\n\
                @fragment fn main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {\n\
                \x20   return textureSample(textures[1], smp, uv);\n\
                }\n";
    let glsl = Target::Glsl(GlslVersion::Desktop450);
    let error = translate("a.wgsl", text.as_bytes(), glsl, &FrontOptions::default()).unwrap_err();
    let (at, message) = located("a.wgsl", text.as_bytes(), &error);
    assert_eq!(at.0, 2, "{error}");
    assert_eq!(
        message,
        "GLSL output cannot hold the array of resources `textures`"
    );
    let output = translate("a.wgsl", text.as_bytes(), WGSL, &FrontOptions::default()).unwrap();
    check_output(&output, WGSL, Stage::Fragment);
}

/// The validator's entry-point interface errors carry no span; they are placed at the entry
/// point's declaration (here a `bool` varying, which no stage can pass), in HLSL and WGSL.
#[test]
fn entry_point_interface_errors_point_at_the_entry_point() {
    let hlsl = "// PSMain: the pixel shader\nstruct PSIn { float4 pos : SV_Position; nointerpolation bool b : FLAG; };\nfloat4 PSMain(PSIn i) : SV_Target\n{\n    return i.b ? float4(1, 0, 0, 1) : float4(0, 0, 0, 1);\n}\n";
    let options = FrontOptions::new()
        .stage(Stage::Fragment)
        .entry("PSMain")
        .language(halfway::InputLanguage::Hlsl);
    let error = translate("b.hlsl", hlsl.as_bytes(), WGSL, &options).unwrap_err();
    let (at, message) = located("b.hlsl", hlsl.as_bytes(), &error);
    assert!(message.contains("Entry point PSMain"), "{message}");
    assert_eq!(at, (3, 8), "{error}");
    let wgsl = "@fragment\nfn fs_main(@location(0) @interpolate(flat) b: bool) -> @location(0) vec4<f32> {\n    return select(vec4<f32>(0.0), vec4<f32>(1.0), b);\n}\n";
    let error = translate("b.wgsl", wgsl.as_bytes(), SPV, &FrontOptions::new()).unwrap_err();
    let (at, message) = located("b.wgsl", wgsl.as_bytes(), &error);
    assert!(message.contains("Entry point fs_main"), "{message}");
    assert_eq!(at, (2, 4), "{error}");
}
