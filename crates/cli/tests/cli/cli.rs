//! The CLI contract: exit 0 on success, 1 on invalid input with located diagnostics, 2 on
//! usage errors, and never a panic or a signal, whatever the input.

use assert_cmd::Command;
use predicates::prelude::*;

fn halfway() -> Command {
    let mut cmd = crate::halfway();
    cmd.env("NO_COLOR", "1")
        .timeout(std::time::Duration::from_secs(60));
    cmd
}

/// Runs `halfway translate` on `bytes` saved as `name` and checks that it failed cleanly:
/// status 1 (never 101, a panic, nor a signal), an `error:` on stderr, no panic text, and no
/// caught panic either (`internal error`): a diagnostic that says what is wrong.
fn assert_rejected(name: &str, bytes: &[u8], extra: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, bytes).unwrap();
    let out = halfway()
        .arg("translate")
        .arg(&path)
        .args(["--to", "wgsl"])
        .args(extra)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(
        out.status.code(),
        Some(1),
        "{name}: expected exit 1, got {:?}\n{stderr}",
        out.status
    );
    assert!(
        stderr.contains("error"),
        "{name}: no error message:\n{stderr}"
    );
    assert!(
        !stderr.contains("panicked"),
        "{name}: a panic reached the user:\n{stderr}"
    );
    assert!(
        !stderr.contains("internal error"),
        "{name}: a caught panic, not a diagnostic:\n{stderr}"
    );
    stderr
}

#[test]
fn translates_a_canonical_shader_to_every_target_by_extension() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("blinn_phong.frag");
    std::fs::write(
        &input,
        halfway::shaders::find("blinn_phong.frag").unwrap().text,
    )
    .unwrap();
    for ext in [
        "spv",
        "wgsl",
        "metal",
        "msl",
        "glsl",
        "hlsl",
        "essl100.frag",
    ] {
        let output = dir.path().join(format!("out.{ext}"));
        halfway()
            .arg("translate")
            .arg(&input)
            .arg("-o")
            .arg(&output)
            .assert()
            .success();
        // Each file is in the language its extension names, as that language's reader says.
        let bytes = std::fs::read(&output).unwrap();
        let text = String::from_utf8_lossy(&bytes);
        match ext {
            "spv" => {
                assert_eq!(
                    &bytes[..4],
                    &[0x03, 0x02, 0x23, 0x07],
                    "SPIR-V magic number"
                );
                let words: Vec<u32> = bytes
                    .chunks_exact(4)
                    .map(|w| u32::from_le_bytes([w[0], w[1], w[2], w[3]]))
                    .collect();
                crate::tools::spirv_val(&words);
            }
            "wgsl" => crate::tools::wgsl_roundtrip(&text),
            "metal" | "msl" => {
                assert!(text.contains("#include <metal_stdlib>"), "{ext}: {text}");
                assert!(text.contains("fragment "), "{ext}: {text}");
                crate::tools::assert_no_placeholder_bindings(ext, &text);
            }
            "glsl" => {
                assert!(text.starts_with("#version 300 es"), "{text}");
                crate::tools::glslang_validator(&text, halfway::Stage::Fragment);
            }
            "hlsl" => {
                let path = output.to_str().unwrap();
                crate::tools::glslang_validator_hlsl(path, halfway::Stage::Fragment, "main", true)
                    .unwrap_or_else(|r| panic!("{r}"));
            }
            "essl100.frag" => crate::tools::essl100_validator(&text, halfway::Stage::Fragment),
            _ => unreachable!(),
        }
    }
}

#[test]
fn reads_stdin_and_writes_stdout() {
    let text = halfway::shaders::find("blinn_phong.vert").unwrap().text;
    halfway()
        .args(["translate", "-", "--stage", "vert", "--to", "wgsl"])
        .write_stdin(text)
        .assert()
        .success()
        .stdout(predicate::str::contains("@vertex"));
}

#[test]
fn reflect_prints_the_interface_map_as_json() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("blinn_phong.vert");
    std::fs::write(
        &input,
        halfway::shaders::find("blinn_phong.vert").unwrap().text,
    )
    .unwrap();
    let out = halfway()
        .arg("translate")
        .arg(&input)
        .arg("--reflect")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let attributes = json["attributes"].as_array().unwrap();
    assert_eq!(attributes[0]["name"], "inputPosition");
    assert_eq!(attributes[0]["location"], 0);
    assert_eq!(attributes[1]["name"], "inputNormal");
    assert!(json["uniform_blocks"][0]["members"]
        .as_array()
        .unwrap()
        .iter()
        .any(|m| m["name"] == "normalMat"));
}

#[test]
fn shaders_lists_and_prints_the_canonical_shaders() {
    let listing = halfway().arg("shaders").output().unwrap();
    let listing = String::from_utf8(listing.stdout).unwrap();
    for shader in halfway::shaders::ALL {
        assert!(listing.contains(shader.name), "{listing}");
    }
    halfway()
        .args(["shaders", "blinn_phong.frag"])
        .assert()
        .success()
        .stdout(predicate::str::contains("gl_FragColor"));
    halfway().args(["shaders", "nope.frag"]).assert().code(1);
}

/// ES 1.00 has three spellings: `--to essl100`, `--glsl-version 100es` with `--to glsl`, and
/// an output named `x.essl100.vert`; all three write the same file.
#[test]
fn the_three_ways_to_ask_for_essl100_write_the_same_file() {
    let input = crate::tools::workspace_path("shaders/blinn_phong.vert");
    let dir = tempfile::tempdir().unwrap();
    let mut texts = Vec::new();
    for (name, args) in [
        ("a.glsl", &["--to", "essl100"][..]),
        ("b.glsl", &["--to", "glsl", "--glsl-version", "100es"][..]),
        ("c.essl100.vert", &[][..]),
    ] {
        let output = dir.path().join(name);
        halfway()
            .args(["translate", &input, "-o"])
            .arg(&output)
            .args(args)
            .assert()
            .success();
        texts.push(std::fs::read_to_string(&output).unwrap());
    }
    crate::tools::essl100_validator(&texts[0], halfway::Stage::Vertex);
    assert!(
        texts[0].contains("attribute vec3 inputPosition;"),
        "{}",
        texts[0]
    );
    assert!(texts.iter().all(|t| *t == texts[0]));
}

#[test]
fn essl_precision_as_written_gives_the_source_s_mediump_back() {
    let input = crate::tools::workspace_path("shaders/blinn_phong.frag");
    let out = |extra: &[&str]| {
        let output = halfway()
            .args(["translate", &input, "--to", "essl100", "-o", "-"])
            .args(extra)
            .output()
            .unwrap();
        assert!(output.status.success(), "{output:?}");
        String::from_utf8(output.stdout).unwrap()
    };
    assert!(out(&[]).contains("precision highp float;"));
    let as_written = out(&["--essl-precision", "as-written"]);
    assert!(
        as_written.contains("precision mediump float;"),
        "{as_written}"
    );
}

#[test]
fn emit_writes_every_canonical_shader_in_every_target() {
    let dir = tempfile::tempdir().unwrap();
    halfway()
        .arg("emit")
        .arg("-o")
        .arg(dir.path())
        .assert()
        .success();
    let stages = [
        "blinn_phong.vert",
        "blinn_phong.frag",
        "blinn_phong_gouraud.vert",
        "blinn_phong_gouraud.frag",
        "blinn_phong.VSMain",
        "blinn_phong.PSMain",
    ];
    for stage in stages {
        for ext in ["spv", "wgsl", "metal", "glsl", "hlsl", "essl100"] {
            let path = dir.path().join(format!("{stage}.{ext}"));
            assert!(path.exists(), "missing {}", path.display());
        }
    }
    assert!(dir.path().join("blinn_phong.interface.json").exists());
}

#[test]
fn validate_exits_zero_on_valid_and_one_on_invalid_input() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("good.frag");
    std::fs::write(
        &good,
        halfway::shaders::find("blinn_phong.frag").unwrap().text,
    )
    .unwrap();
    let bad = dir.path().join("bad.frag");
    std::fs::write(
        &bad,
        "void main() {\n  gl_FragColor = vec4(undefinedThing);\n}\n",
    )
    .unwrap();
    halfway().arg("validate").arg(&good).assert().success();
    halfway()
        .arg("validate")
        .arg("--fast")
        .arg(&good)
        .assert()
        .success();
    let out = halfway()
        .arg("validate")
        .arg(&good)
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("bad.frag:2:"),
        "diagnostic without a location:\n{stderr}"
    );
}

#[test]
fn errors_carry_file_line_column_and_an_excerpt() {
    let stderr = assert_rejected(
        "broken.frag",
        b"precision mediump float;\nvoid main() {\n    gl_FragColor = vec4(1.0) +;\n}\n",
        &[],
    );
    let first = stderr.lines().next().unwrap();
    assert!(
        first.contains("broken.frag:3:"),
        "first line should be path:line:col: {first}"
    );
    assert!(first.contains(": error: "), "{first}");
    assert!(
        stderr.contains("gl_FragColor = vec4(1.0) +;"),
        "no source excerpt:\n{stderr}"
    );
}

#[test]
fn usage_errors_exit_two() {
    halfway().assert().code(2);
    halfway().args(["translate"]).assert().code(2);
    halfway()
        .args(["translate", "x.frag", "--to", "pdf"])
        .assert()
        .code(2);
    halfway()
        .args(["translate", "x.frag", "-o", "out.pdf"])
        .assert()
        .code(2);
    halfway()
        .args([
            "translate",
            "x.frag",
            "--msl-version",
            "banana",
            "--to",
            "msl",
        ])
        .assert()
        .code(2);
    halfway()
        .args(["translate", "x.frag", "-D", "=1", "--to", "wgsl"])
        .assert()
        .code(2);
}

#[test]
fn missing_files_and_folders_are_errors_not_crashes() {
    halfway()
        .args(["translate", "/nonexistent/x.frag", "--to", "wgsl"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("cannot read"));
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("folder.frag");
    std::fs::create_dir(&folder).unwrap();
    halfway()
        .arg("translate")
        .arg(&folder)
        .args(["--to", "wgsl"])
        .assert()
        .code(1);
}

/// Hostile and broken inputs: each must end as a clean error. (Twenty and more, as the
/// translator issue asks; the names say what each probes.)
#[test]
fn hostile_inputs_are_rejected_cleanly() {
    let deep_parens = format!(
        "void main() {{ float x = {}1.0{}; gl_FragColor = vec4(x); }}",
        "(".repeat(100_000),
        ")".repeat(100_000)
    );
    let deep_blocks = format!("void main() {{ {} }}", "{".repeat(50_000));
    let wgsl_deep = format!(
        "@fragment fn main() -> @location(0) vec4<f32> {{ return vec4<f32>({}1.0{}); }}",
        "(".repeat(100_000),
        ")".repeat(100_000)
    );
    let long_ident = format!(
        "void main() {{ float {} = 1.0; gl_FragColor = vec4(undefined); }}",
        "a".repeat(1 << 20)
    );
    let many_lines = "\n".repeat(2_000_000) + "void main() { gl_FragColor = vec4(nope); }";
    let big_garbage: Vec<u8> = (0..4_000_000u32)
        .map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8)
        .collect();
    let spirv_header_only: Vec<u8> = [0x0723_0203u32, 0x0001_0000, 0, 1, 0]
        .iter()
        .flat_map(|w| w.to_le_bytes())
        .collect();
    let spirv_bad_magic: Vec<u8> = [0xdead_beefu32, 0x0001_0000, 0, 1, 0, 0]
        .iter()
        .flat_map(|w| w.to_le_bytes())
        .collect();
    let spirv_lying_word_count: Vec<u8> = [0x0723_0203u32, 0x0001_0000, 0, 8, 0, 0xffff_0011, 1]
        .iter()
        .flat_map(|w| w.to_le_bytes())
        .collect();
    let spirv_random: Vec<u8> = std::iter::once(0x0723_0203u32)
        .chain([0x0001_0000, 0, 64, 0])
        .chain((0..256u32).map(|i| i.wrapping_mul(2_654_435_761)))
        .flat_map(|w| w.to_le_bytes())
        .collect();
    let macro_bomb = "#define A0 x\n#define A1 A0 A0\n#define A2 A1 A1\n#define A3 A2 A2\n#define A4 A3 A3\n#define A5 A4 A4\n#define A6 A5 A5\n#define A7 A6 A6\n#define A8 A7 A7\n#define A9 A8 A8\n#define B0 A9 A9 A9 A9\n#define B1 B0 B0 B0 B0\n#define B2 B1 B1 B1 B1\n#define B3 B2 B2 B2 B2\nvoid main() { B3 }\n";

    let cases: Vec<(&str, Vec<u8>, Vec<&str>)> = vec![
        ("empty.frag", vec![], vec![]),
        ("only_whitespace.vert", b"   \n\t\n".to_vec(), vec![]),
        ("nul_bytes.frag", b"void main() {\0\0 gl_FragColor = vec4(1.0); }".to_vec(), vec![]),
        ("invalid_utf8.frag", b"void main() { \xff\xfe gl_FragColor = vec4(1.0); }".to_vec(), vec![]),
        ("binary_garbage.frag", big_garbage.clone(), vec![]),
        ("binary_garbage.wgsl", big_garbage[..65_536].to_vec(), vec![]),
        ("garbage.spv", big_garbage[..4096].to_vec(), vec![]),
        ("truncated.spv", spirv_header_only[..10].to_vec(), vec![]),
        ("header_only.spv", spirv_header_only, vec![]),
        ("bad_magic.spv", spirv_bad_magic, vec![]),
        ("lying_word_count.spv", spirv_lying_word_count, vec![]),
        ("random_words.spv", spirv_random, vec![]),
        ("deep_parens.frag", deep_parens.into_bytes(), vec![]),
        ("deep_blocks.frag", deep_blocks.into_bytes(), vec![]),
        ("deep_parens.wgsl", wgsl_deep.into_bytes(), vec![]),
        ("long_identifier.frag", long_ident.into_bytes(), vec![]),
        ("many_lines.frag", many_lines.into_bytes(), vec![]),
        ("macro_bomb.frag", macro_bomb.as_bytes().to_vec(), vec![]),
        ("recursive_macro.frag", b"#define A A\n#define B(x) B(x)\nvoid main() { A; B(1); }\n".to_vec(), vec![]),
        ("unterminated_comment.frag", b"void main() { /* gl_FragColor = vec4(1.0); }".to_vec(), vec![]),
        ("unterminated_if.frag", b"#ifdef GL_ES\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n".to_vec(), vec![]),
        ("unknown_version.frag", b"#version 999\nvoid main() {}\n".to_vec(), vec![]),
        ("version_garbage.frag", b"#version banana\nvoid main() {}\n".to_vec(), vec![]),
        ("huge_array.frag", b"uniform vec4 big[2147483647];\nvoid main() { gl_FragColor = big[0]; }\n".to_vec(), vec![]),
        ("huge_array.wgsl", b"var<private> a: array<f32, 4294967295>;\n@fragment fn main() -> @location(0) vec4<f32> { return vec4<f32>(a[0]); }\n".to_vec(), vec![]),
        ("bad_define_value.frag", b"void main() { gl_FragColor = vec4(X); }".to_vec(), vec!["-D", "X=\u{1}\u{7f}"]),
        ("bad_define_name.frag", b"void main() { gl_FragColor = vec4(1.0); }".to_vec(), vec!["-D", "1X=2"]),
        ("hlsl_without_entry.hlsl", b"float4 PSMain() : SV_Target { return 1; }".to_vec(), vec!["--stage", "frag"]),
        ("stageless.glsl", b"void main() {}".to_vec(), vec![]),
        ("unknown.extension", b"void main() {}".to_vec(), vec![]),
        ("wgsl_syntax.wgsl", b"@fragment fn main( -> {".to_vec(), vec![]),
        ("glsl450_error.frag", b"#version 450\nlayout(location=0) out vec4 c;\nvoid main() { c = vec4(1.0) * mat2(1.0); }\n".to_vec(), vec![]),
    ];
    assert!(cases.len() >= 20);
    for (name, bytes, extra) in cases {
        assert_rejected(name, &bytes, &extra);
    }
}

/// Nesting just under the limit the guard enforces must translate, not overflow a stack: the
/// stack the guard provides has to carry naga's recursion at its deepest. WGSL holds no more
/// than 127 nested blocks, so there the nested `if`s are refused with that limit.
#[test]
fn nesting_at_the_limit_translates() {
    let depth = halfway::guard::MAX_NESTING - 4;
    let parens = format!(
        "precision mediump float;\nvoid main() {{ float x = {}1.0{}; gl_FragColor = vec4(x); }}\n",
        "(".repeat(depth),
        ")".repeat(depth)
    );
    let blocks = format!("precision mediump float;\nuniform float u;\nvoid main() {{ {} gl_FragColor = vec4(1.0); {} }}\n", "if (u > 0.0) {".repeat(depth), "}".repeat(depth));
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in [("parens.frag", parens), ("blocks.frag", blocks)] {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        for target in ["spv", "wgsl", "msl", "glsl", "hlsl"] {
            let run = halfway()
                .arg("translate")
                .arg(&path)
                .args(["--to", target, "-o", "-"])
                .assert();
            if name == "blocks.frag" && target == "wgsl" {
                run.code(1).stdout("").stderr(predicate::str::contains(
                    "WGSL allows at most 127 nested blocks",
                ));
            } else {
                run.success();
            }
        }
    }
}

/// `halfway crosscheck`: exit 0 when GL's drawing of the original and lavapipe's drawing of
/// the translation agree, 1 past the tolerance, 1 with a located error for an attribute the
/// mesh cannot feed; images written only on success or mismatch, never on bad input.
mod crosscheck {
    use super::halfway;
    use predicates::prelude::*;

    const GRADIENT: &str = "precision highp float;\nvarying vec2 uv;\nuniform vec3 tint;\nvoid main() { gl_FragColor = vec4(uv * tint.rg, tint.b, 1.0); }\n";

    #[test]
    fn lone_fragment_shader_matches_and_writes_its_images() {
        let dir = tempfile::tempdir().unwrap();
        let frag = dir.path().join("g.frag");
        let uniforms = dir.path().join("u.toml");
        std::fs::write(&frag, GRADIENT).unwrap();
        std::fs::write(&uniforms, "tint = [1.0, 0.5, 0.25]\n").unwrap();
        let (png, heat) = (dir.path().join("gl.png"), dir.path().join("h.png"));
        halfway()
            .arg("crosscheck")
            .arg(&frag)
            .arg("--uniforms")
            .arg(&uniforms)
            .arg("-o")
            .arg(&png)
            .arg("--heatmap")
            .arg(&heat)
            .assert()
            .code(0)
            .stdout(predicate::str::contains("via naga").and(predicate::str::contains("match")));
        assert!(png.exists() && heat.exists());
    }

    #[test]
    fn mediump_canonical_pair_fails_a_zero_tolerance() {
        let dir = tempfile::tempdir().unwrap();
        let (vert, frag) = (dir.path().join("b.vert"), dir.path().join("b.frag"));
        for (path, name) in [(&vert, "blinn_phong.vert"), (&frag, "blinn_phong.frag")] {
            let text = halfway::shaders::find(name).unwrap().source();
            std::fs::write(path, &text.bytes).unwrap();
        }
        halfway()
            .arg("crosscheck")
            .arg(&vert)
            .arg(&frag)
            .args(["--tolerance", "0", "--json"])
            .assert()
            .code(1)
            .stdout(predicate::str::contains("\"passed\": false"));
    }

    #[test]
    fn unfed_uniform_is_a_located_error_when_strict_and_nothing_is_written() {
        let dir = tempfile::tempdir().unwrap();
        let frag = dir.path().join("g.frag");
        std::fs::write(&frag, GRADIENT).unwrap();
        let png = dir.path().join("gl.png");
        halfway()
            .arg("crosscheck")
            .arg(&frag)
            .arg("--strict")
            .arg("-o")
            .arg(&png)
            .assert()
            .code(1)
            .stderr(predicate::str::contains(
                "g.frag:3:14: error: uniform `tint` (vec3) has no value",
            ));
        assert!(!png.exists());
    }

    /// Without `--strict`, an unfed uniform keeps GL's initial 0 on both sides: the pictures
    /// match, and a note located at its declaration names it.
    #[test]
    fn unfed_uniform_is_zero_on_both_sides_with_a_note() {
        let dir = tempfile::tempdir().unwrap();
        let frag = dir.path().join("g.frag");
        std::fs::write(&frag, GRADIENT).unwrap();
        halfway()
            .arg("crosscheck")
            .arg(&frag)
            .assert()
            .success()
            .stdout(predicate::str::contains("match"))
            .stderr(predicate::str::contains(
                "g.frag:3:14: note: uniform `tint` (vec3) has no value in the feed",
            ));
    }

    #[test]
    fn mistyped_uniform_name_is_a_located_error_in_the_uniforms_file() {
        let dir = tempfile::tempdir().unwrap();
        let frag = dir.path().join("g.frag");
        let uniforms = dir.path().join("u.toml");
        std::fs::write(&frag, GRADIENT).unwrap();
        std::fs::write(&uniforms, "tint = [1.0, 0.5, 0.25]\ntnit = 1.0\n").unwrap();
        let png = dir.path().join("gl.png");
        halfway()
            .arg("crosscheck")
            .arg(&frag)
            .arg("--uniforms")
            .arg(&uniforms)
            .arg("-o")
            .arg(&png)
            .assert()
            .code(1)
            .stderr(predicate::str::contains(
                "u.toml:2:1: error: the program has no uniform `tnit`",
            ));
        assert!(!png.exists());
    }

    #[test]
    fn unfed_attribute_is_a_located_error() {
        let dir = tempfile::tempdir().unwrap();
        let (vert, frag) = (dir.path().join("a.vert"), dir.path().join("a.frag"));
        std::fs::write(&vert, "attribute vec3 position;\nattribute vec2 wobble;\nvarying vec2 w;\nvoid main() { w = wobble; gl_Position = vec4(position, 1.0); }\n").unwrap();
        std::fs::write(&frag, "precision highp float;\nvarying vec2 w;\nvoid main() { gl_FragColor = vec4(w, 0.0, 1.0); }\n").unwrap();
        halfway()
            .arg("crosscheck")
            .arg(&vert)
            .arg(&frag)
            .assert()
            .code(1)
            .stderr(predicate::str::contains(
                "a.vert:2:16: error: cannot feed attribute `wobble`",
            ));
    }

    /// A sampler is no longer refused: both sides bind the generated texture of its name.
    #[test]
    fn textured_fragment_shader_matches() {
        let dir = tempfile::tempdir().unwrap();
        let frag = dir.path().join("t.frag");
        std::fs::write(&frag, "precision highp float;\nvarying vec2 uv;\nuniform sampler2D tex;\nvoid main() { gl_FragColor = texture2D(tex, uv * 2.0, 1.0); }\n").unwrap();
        halfway()
            .arg("crosscheck")
            .arg(&frag)
            .assert()
            .code(0)
            .stdout(predicate::str::contains("via naga").and(predicate::str::contains("match")));
    }
}

/// The number printed between `before` and `after` on `line`.
fn figure(line: &str, before: &str, after: &str) -> f64 {
    let start = line
        .find(before)
        .unwrap_or_else(|| panic!("no `{before}` in {line}"))
        + before.len();
    let rest = &line[start..];
    let end = rest
        .find(after)
        .unwrap_or_else(|| panic!("no `{after}` in {line}"));
    rest[..end]
        .trim()
        .parse()
        .unwrap_or_else(|e| panic!("{e}: {line}"))
}

/// `halfway render --backend gl`: the original and every GLSL output drawn by GL, each
/// compared with lavapipe's render and the reference, and each printed comparison holds:
/// within 1 LSB of the f64 reference on identical inputs (every covered pixel), and of
/// lavapipe's image on every pixel of the 64×64 target.
#[test]
fn render_backend_gl_prints_every_gl_row() {
    let out = halfway()
        .args([
            "render",
            "--backend",
            "gl",
            "--size",
            "64x64",
            "--shader",
            "blinn_phong_gouraud",
        ])
        .assert()
        .code(0);
    let stdout = String::from_utf8_lossy(&out.get_output().stdout).into_owned();
    let line = |prefix: &str| {
        stdout
            .lines()
            .find(|l| l.starts_with(prefix))
            .unwrap_or_else(|| panic!("no `{prefix}` line: {stdout}"))
    };
    for row in [
        "original",
        "glsl es 3.00 output",
        "glsl es 3.10 output",
        "glsl 3.30 output",
        "glsl 4.50 output",
    ] {
        for (against, min_pixels) in [("f64 (identical inputs)", 1000.0), ("lavapipe", 4096.0)] {
            let l = line(&format!("GL {row} vs {against}: "));
            let pixels = figure(l, ": ", " pixels");
            assert!(pixels >= min_pixels, "{l}");
            assert_eq!(figure(l, "pixels, ", "% within 1 LSB"), 100.0, "{l}");
            assert!(figure(l, "max ", " LSB") <= 1.0, "{l}");
        }
    }
}

#[test]
fn lang_names_the_input_language_where_the_name_does_not() {
    let hlsl = std::fs::read(crate::tools::workspace_path("tests/hlsl/texture_ps.hlsl")).unwrap();
    let args = [
        "translate",
        "-",
        "--stage",
        "frag",
        "--entry",
        "PSMain",
        "--to",
        "wgsl",
    ];
    // Sniffed from stdin, HLSL reads as GLSL and fails.
    halfway()
        .args(args)
        .write_stdin(hlsl.clone())
        .assert()
        .code(1);
    let out = halfway()
        .args(args)
        .args(["--lang", "hlsl"])
        .write_stdin(hlsl)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    crate::tools::wgsl_roundtrip(&String::from_utf8(out.stdout).unwrap());
    halfway()
        .args(["translate", "x.frag", "--lang", "cobol", "--to", "wgsl"])
        .assert()
        .code(2);
}
