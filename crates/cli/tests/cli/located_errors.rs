//! Robustness, second round: the inputs of `tests/robustness/` whose errors had no place or
//! the wrong one (`unlocated_*`, `misplaced_*`, `inconsistent_*`), the macro bombs that
//! aborted every front end (`abort_macro_bomb*`), and the limits on messages and input size.
//! Every location is the physical line and column of the file as written, whichever front end
//! reads it, and `translate` and `validate` name the same one.

use std::time::Duration;

use halfway::{FrontOptions, Stage, Target, Via};

use crate::robustness::{halfway_cli, located, read, translate, DIR};

/// How a case is read: the default path, glslang's GLSL path, or `validate`'s reference
/// check (glslang on the file as written, then the default path).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Path {
    Translate,
    ViaGlslang,
    Validate,
}

fn options(name: &str, path: Path) -> FrontOptions {
    let mut options = match path {
        Path::Translate => FrontOptions::new(),
        Path::ViaGlslang => FrontOptions::new().via(Via::Glslang),
        Path::Validate => FrontOptions::new().reference_check(true),
    };
    if name.ends_with(".hlsl") {
        options = options.stage(Stage::Fragment).entry("PSMain");
    }
    options
}

/// An input, the ways it is read, where its first error is and what its message holds.
type Case = (&'static str, &'static [Path], (usize, usize), &'static str);

/// Each input, each way it is read, and where its first error is. `translate` and `validate`
/// of the same file name the same place (the message may differ: glslang words its own).
#[test]
fn second_round_inputs_are_located_where_the_error_is() {
    use Path::{Translate, Validate, ViaGlslang};
    #[rustfmt::skip]
    let cases: &[Case] = &[
        ("inconsistent_nul_in_comment.frag", &[Translate, Validate], (2, 4), "NUL byte"),
        ("misplaced_nul_in_code.frag", &[Translate, ViaGlslang, Validate], (3, 28), "NUL byte"),
        ("misplaced_line_directive.frag", &[Translate, ViaGlslang, Validate], (4, 23), "undefinedVar"),
        ("misplaced_via_glslang_line.frag", &[Translate, ViaGlslang, Validate], (4, 23), "undefinedVar"),
        ("unlocated_precision_no_semicolon.frag", &[Translate, Validate], (2, 1), ""),
        ("unlocated_version_999.frag", &[ViaGlslang], (1, 1), "version not supported"),
        ("unlocated_float_inf_literal.hlsl", &[Translate], (1, 48), "Float literal is infinite"),
        ("unlocated_hlsl_define_bad_arg.hlsl", &[Translate], (2, 1), "'#define' : bad argument"),
    ];
    for &(name, paths, at, message) in cases {
        let text = read(name);
        for &path in paths {
            let options = options(name, path);
            let errors = match path {
                Path::Validate => {
                    halfway::parse(&halfway::Source::new(name, text.clone()), &options).map(drop)
                }
                _ => translate(name, &text, Target::SpirV, &options).map(drop),
            }
            .expect_err(name);
            let (line_col, first) = located(name, &text, &errors);
            assert_eq!(line_col, at, "{name} ({path:?}): {first}");
            assert!(first.contains(message), "{name} ({path:?}): {first}");
            // glslang's own positions (`0:-1:`, `-1:1:`) never pass through as text.
            assert!(
                !first.contains(":-1:") && !first.starts_with("-1:"),
                "{first}"
            );
        }
    }
}

/// naga's GLSL front end gives a block's type no span: the validator's refusal of a
/// runtime-sized array that is not the last member (here a duplicate) points at the member.
#[test]
fn a_runtime_array_before_the_last_member_is_located_at_the_member() {
    for second in ["a", "c"] {
        let text = format!("#version 450\nlayout(local_size_x = 1) in;\nlayout(std430, binding = 0) buffer B {{ float a[]; float {second}[]; }} b;\nvoid main() {{ b.a[0] = 1.0; }}\n");
        let errors = translate(
            "r.comp",
            text.as_bytes(),
            Target::SpirV,
            &FrontOptions::new(),
        )
        .unwrap_err();
        let (at, message) = located("r.comp", text.as_bytes(), &errors);
        assert_eq!(at, (3, 46), "{message}");
        assert!(
            message.contains("Field 'a' can't be dynamically-sized"),
            "{message}"
        );
    }
}

/// `#line` changes the numbers glslang prints, not the line halfway points at: the header
/// names the physical line, and a note the logical one, on every path, through the CLI.
#[test]
fn a_line_directive_gives_the_physical_line_and_a_note_with_the_logical_one() {
    let path = format!("{DIR}/misplaced_line_directive.frag");
    for args in [
        &["translate", "--to", "spv", "-o", "-"][..],
        &["translate", "--via", "glslang", "--to", "spv", "-o", "-"],
        &["validate"],
    ] {
        let out = halfway_cli().args(args).arg(&path).output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(
            stderr.starts_with(&format!("{path}:4:23: error: ")),
            "{args:?}: {stderr}"
        );
        assert!(
            stderr.contains("`#line` (at line 2) numbers this line 101 of source string 0"),
            "{args:?}: {stderr}"
        );
    }
}

/// Thirty macros that each use the last one twice (2^30 tokens) took every front end to an
/// allocation failure and SIGABRT after 25-40 s; now each stops at the use that crosses the
/// token budget, in legacy GLSL, GLSL 450 (naga and glslang), HLSL and `validate`. The
/// command's timeout is a bound on a hang, not a measurement.
#[test]
fn macro_bombs_stop_at_the_use_that_crosses_the_budget() {
    let cases: &[(&str, &[&str], (usize, usize))] = &[
        ("abort_macro_bomb_chain.frag", &[], (33, 35)),
        ("abort_macro_bomb_450.frag", &[], (34, 24)),
        ("abort_macro_bomb_450.frag", &["--via", "glslang"], (34, 24)),
        // A stray `#endif` before the bomb: pp-rs's error there must not end the count.
        ("abort_macro_bomb_stray_endif.frag", &[], (36, 24)),
        (
            "abort_macro_bomb_stray_endif.frag",
            &["--via", "glslang"],
            (36, 24),
        ),
        (
            "abort_macro_bomb.hlsl",
            &["--stage", "frag", "--entry", "PSMain"],
            (32, 45),
        ),
    ];
    for &(name, extra, (line, col)) in cases {
        let path = format!("{DIR}/{name}");
        for command in [&["translate", "--to", "spv", "-o", "-"][..], &["validate"]] {
            let out = halfway_cli()
                .timeout(Duration::from_secs(60))
                .args(command)
                .args(extra)
                .arg(&path)
                .output()
                .unwrap();
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(1), "{name} {command:?}: {stderr}");
            assert!(
                stderr.starts_with(&format!(
                    "{path}:{line}:{col}: error: macro expansion too large: the file's macros produce more than 1048576 tokens"
                )),
                "{name} {command:?} {extra:?}: {stderr}"
            );
        }
    }
}

/// A chain of macros each naming the last: 128 deep is read, 129 deep is refused at its use,
/// in every GLSL front end and in HLSL.
#[test]
fn macro_chains_deeper_than_the_budget_are_refused_at_their_use() {
    let chain = |hlsl: bool, depth: usize| {
        let mut text = if hlsl {
            String::new()
        } else {
            "#version 450\nlayout(location = 0) out vec4 o;\n".to_owned()
        };
        text.push_str("#define A1 1.0\n");
        for i in 2..=depth {
            text.push_str(&format!("#define A{i} A{}\n", i - 1));
        }
        text.push_str(&if hlsl {
            format!("float4 PSMain() : SV_Target {{ return float4(A{depth}, 0, 0, 1); }}\n")
        } else {
            format!("void main() {{ o = vec4(A{depth}); }}\n")
        });
        text
    };
    for (name, hlsl, via) in [
        ("c.frag", false, Via::Naga),
        ("c.frag", false, Via::Glslang),
        ("c.hlsl", true, Via::Naga),
    ] {
        let options = options(name, Path::Translate).via(via);
        let ok = chain(hlsl, 128);
        translate(name, ok.as_bytes(), Target::SpirV, &options).unwrap();
        let deep = chain(hlsl, 129);
        let errors = translate(name, deep.as_bytes(), Target::SpirV, &options).unwrap_err();
        let ((line, _), message) = located(name, deep.as_bytes(), &errors);
        assert_eq!(line, deep.lines().count(), "{name} {via:?}: {message}");
        assert!(
            message.starts_with(
                "macro expansion too deep: `A129` expands through 129 nested macros (at most 128)"
            ),
            "{name} {via:?}: {message}"
        );
    }
    // The same in the legacy lowering, which preprocesses on its own.
    let legacy = chain(false, 129)
        .replace(
            "#version 450\nlayout(location = 0) out vec4 o;\n",
            "precision mediump float;\n",
        )
        .replace("o = vec4", "gl_FragColor = vec4");
    let errors = translate(
        "l.frag",
        legacy.as_bytes(),
        Target::SpirV,
        &FrontOptions::new(),
    )
    .unwrap_err();
    let (_, message) = located("l.frag", legacy.as_bytes(), &errors);
    assert!(message.starts_with("macro expansion too deep"), "{message}");
}

/// A two-million-character identifier: every message that names it (naga's, the lowering's,
/// glslang's) is cut like an excerpt's line, not repeated whole.
#[test]
fn a_huge_token_gives_a_small_message() {
    let name = "x".repeat(2_000_000);
    let dir = tempfile::tempdir().unwrap();
    let files = [
        (
            "n.frag",
            format!("#version 450\nlayout(location = 0) out vec4 o;\nvoid main() {{ o = vec4({name}); }}\n"),
        ),
        (
            "l.frag",
            format!("precision mediump float;\nvoid main() {{ gl_FragColor = vec4({name}); }}\n"),
        ),
    ];
    for (file, text) in files {
        let path = dir.path().join(file);
        std::fs::write(&path, text).unwrap();
        for command in [&["translate", "--to", "wgsl", "-o", "-"][..], &["validate"]] {
            let out = halfway_cli().args(command).arg(&path).output().unwrap();
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(1), "{file} {command:?}");
            assert!(
                stderr.len() < 2_000,
                "{file} {command:?}: {} bytes",
                stderr.len()
            );
            assert!(stderr.contains(&format!("{}…", "x".repeat(79))), "{stderr}");
        }
    }
}

/// An endless input (`/dev/zero` as a file and on stdin) stops at the size limit with an
/// error that names the flag; the flag raises or lowers the limit.
#[test]
fn inputs_past_the_size_limit_are_refused_and_the_flag_moves_the_limit() {
    let limit_error = "error: the input is larger than 67108864 bytes, the most halfway reads";
    let out = halfway_cli()
        .args([
            "translate",
            "/dev/zero",
            "--lang",
            "glsl",
            "--stage",
            "frag",
        ])
        .args(["--to", "spv", "-o", "-"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.starts_with(&format!("/dev/zero: {limit_error}")),
        "{stderr}"
    );
    assert!(stderr.contains("--max-input-size"), "{stderr}");
    let stdin = std::process::Command::new(assert_cmd::cargo::cargo_bin("halfway"))
        .args(["validate", "-", "--lang", "glsl", "--stage", "frag"])
        .stdin(std::fs::File::open("/dev/zero").unwrap())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&stdin.stderr);
    assert_eq!(stdin.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.starts_with(&format!("<stdin>: {limit_error}")),
        "{stderr}"
    );
    let shader = "shaders/blinn_phong.frag";
    let size = std::fs::metadata(crate::tools::workspace_root().join(shader))
        .unwrap()
        .len();
    let with_limit = |limit: u64| {
        halfway_cli()
            .args(["translate", shader, "--to", "spv", "-o", "-"])
            .args(["--max-input-size", &limit.to_string()])
            .output()
            .unwrap()
    };
    let out = with_limit(size - 1);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.starts_with(&format!(
            "{shader}: error: the input is larger than {} bytes",
            size - 1
        )),
        "{stderr}"
    );
    assert_eq!(with_limit(size).status.code(), Some(0));
}
