//! The external checkers the tests hold outputs to: Debian's `spirv-val` and
//! `glslangValidator`. A missing tool fails the test with the package to install; it never
//! skips.

use std::io::Write;
use std::process::{Command, Stdio};

use halfway::Stage;

fn run_tool(program: &str, package: &str, args: &[&str], stdin: Option<&[u8]>) -> (bool, String) {
    let mut child = Command::new(program)
        .args(args)
        .stdin(if stdin.is_some() { Stdio::piped() } else { Stdio::null() })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot run `{program}` ({e}): install it with `apt-get install {package}` (scripts/setup.sh does)"));
    if let Some(bytes) = stdin {
        child.stdin.take().unwrap().write_all(bytes).unwrap();
    }
    let out = child.wait_with_output().unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.success(), text)
}

/// Checks a SPIR-V module with `spirv-val` under the rules of the oldest Vulkan that takes its
/// SPIR-V version (1.0 for 1.0); panics with its report.
pub fn spirv_val(words: &[u32]) {
    let bytes = halfway::Output::SpirV(words.to_vec()).to_bytes();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("module.spv");
    std::fs::write(&path, bytes).unwrap();
    // The oldest Vulkan whose SPIR-V holds the module's version (header word 1: 0x00MMmm00),
    // so that a 1.0 module is still held to Vulkan 1.0.
    let env = match words.get(1).map(|v| (v >> 8) & 0xff) {
        Some(0) | None => "vulkan1.0",
        Some(1..=3) => "vulkan1.1",
        Some(4 | 5) => "vulkan1.2",
        Some(_) => "vulkan1.3",
    };
    let (ok, report) = run_tool(
        "spirv-val",
        "spirv-tools",
        &["--target-env", env, path.to_str().unwrap()],
        None,
    );
    assert!(ok, "spirv-val rejected the module:\n{report}");
}

/// Disassembles SPIR-V with `spirv-dis`, for snapshots a reviewer can read.
pub fn spirv_dis(words: &[u32]) -> String {
    let bytes = halfway::Output::SpirV(words.to_vec()).to_bytes();
    let (ok, text) = run_tool(
        "spirv-dis",
        "spirv-tools",
        &["--no-color", "-"],
        Some(&bytes),
    );
    assert!(ok, "spirv-dis failed:\n{text}");
    text
}

/// Checks GLSL text with `glslangValidator` as a `stage` shader; panics with its report.
pub fn glslang_validator(text: &str, stage: Stage) {
    glslang_validator_accepts(text, stage).unwrap_or_else(|report| panic!("{report}"));
}

/// GLSL text through `glslangValidator` as a `stage` shader: its report when it rejects.
pub fn glslang_validator_accepts(text: &str, stage: Stage) -> Result<(), String> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(format!("shader.{}", stage.extension()));
    std::fs::write(&path, text).unwrap();
    let (ok, report) = run_tool(
        "glslangValidator",
        "glslang-tools",
        &[path.to_str().unwrap()],
        None,
    );
    if ok {
        Ok(())
    } else {
        Err(format!(
            "glslangValidator rejected:\n{report}\n--- source ---\n{text}"
        ))
    }
}

/// Checks GLSL ES 1.00 text with `glslangValidator`: it must open with `#version 100`, which
/// glslang reads as the ES profile of 1.00 (it then rejects `uint`, `%`, `switch` and
/// every other ES 3.00 addition), and be a valid `stage` shader of that dialect.
pub fn essl100_validator(text: &str, stage: Stage) {
    assert!(
        text.starts_with("#version 100\n"),
        "a GLSL ES 1.00 output opens with `#version 100`:\n{text}"
    );
    glslang_validator(text, stage);
}

/// Parses and validates WGSL with naga again, with the capabilities a WebGPU implementation
/// has ([`wgsl_capabilities`]), not `Capabilities::all()`: a WGSL output must be WGSL that
/// WebGPU takes, not only WGSL naga can represent.
pub fn wgsl_roundtrip(text: &str) {
    let module = naga::front::wgsl::parse_str(text).unwrap_or_else(|e| {
        panic!(
            "WGSL does not parse again: {}\n{text}",
            e.emit_to_string(text)
        )
    });
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), wgsl_capabilities(text))
        .validate(&module)
        .unwrap_or_else(|e| {
            panic!(
                "WGSL does not validate again with WebGPU's capabilities: {}\n{text}",
                e.emit_to_string(text)
            )
        });
}

/// What WebGPU gives WGSL, as naga's capabilities: its core (cube array textures and
/// per-sample shading are core WebGPU: wgpu's `DownlevelFlags::compliant()`), plus the
/// optional features that the text turns on with `enable` (`f16` is the `shader-f16`
/// feature). wgpu maps its features to naga's capabilities the same way
/// (`wgpu_naga_bridge::features_to_naga_capabilities`). An extension this list does not know
/// fails the check, to be added here with the feature it stands for.
pub fn wgsl_capabilities(text: &str) -> naga::valid::Capabilities {
    use naga::valid::Capabilities as C;
    let mut caps = C::CUBE_ARRAY_TEXTURES | C::MULTISAMPLED_SHADING;
    let directives = text
        .lines()
        .map(str::trim)
        .filter_map(|line| line.strip_prefix("enable "));
    for directive in directives {
        for extension in directive.trim_end_matches(';').split(',').map(str::trim) {
            caps |= match extension {
                "f16" => C::SHADER_FLOAT16,
                "clip_distances" => C::CLIP_DISTANCES,
                "dual_source_blending" => C::DUAL_SOURCE_BLENDING,
                "subgroups" => C::SUBGROUP,
                // wgpu's own extension (its `TEXTURE_BINDING_ARRAY` and
                // `BUFFER_BINDING_ARRAY` features): a text that enables it asks for them.
                "wgpu_binding_array" => {
                    C::TEXTURE_AND_SAMPLER_BINDING_ARRAY
                        | C::BUFFER_BINDING_ARRAY
                        | C::STORAGE_TEXTURE_BINDING_ARRAY
                        | C::STORAGE_BUFFER_BINDING_ARRAY
                }
                other => panic!("WGSL enables `{other}`, which wgsl_capabilities does not know"),
            };
        }
    }
    caps
}

/// Reads one output back with its independent checker, panicking with the checker's report:
/// SPIR-V with spirv-val; WGSL with naga under WebGPU's capabilities; GLSL with
/// glslangValidator; HLSL with glslang's HLSL front end (`entry` as its entry point); MSL,
/// which nothing on Linux compiles, for placeholder bindings and its entry point's stage
/// qualifier only.
pub fn read_back(
    name: &str,
    target: halfway::Target,
    output: &halfway::Output,
    stage: Stage,
    entry: &str,
) {
    use halfway::{Output, Target};
    match (target, output) {
        (Target::SpirV, Output::SpirV(words)) => spirv_val(words),
        (Target::Wgsl, Output::Text(text)) => wgsl_roundtrip(text),
        (Target::Glsl(_), Output::Text(text)) => glslang_validator_accepts(text, stage)
            .unwrap_or_else(|report| panic!("{name}: {report}")),
        (Target::Essl100(_), Output::Text(text)) => essl100_validator(text, stage),
        (Target::Hlsl(_), Output::Text(text)) => {
            assert_no_placeholder_bindings(name, text);
            hlsl_validator(text, stage, entry);
        }
        (Target::Msl(_), Output::Text(text)) => {
            assert_no_placeholder_bindings(name, text);
            let qualifier = match stage {
                Stage::Vertex => "vertex ",
                Stage::Fragment => "fragment ",
                Stage::Compute => "kernel ",
            };
            assert!(
                text.lines()
                    .any(|l| l.starts_with(qualifier) && l.contains(entry)),
                "{name}: no `{qualifier}... {entry}(` entry point in the MSL:\n{text}"
            );
        }
        (target, _) => panic!("{name}: {target:?} wrote the other kind of output"),
    }
}

/// Fails when `text` holds a placeholder binding: naga's `[[user(fakeN)]]` (MSL with
/// `fake_missing_bindings`) or any other name with `fake`, and HLSL's placeholder register
/// space `space255`.
pub fn assert_no_placeholder_bindings(name: &str, text: &str) {
    for placeholder in ["fake", "space255"] {
        assert!(
            !text.contains(placeholder),
            "{name} has a placeholder binding (`{placeholder}`):\n{text}"
        );
    }
}

/// HLSL to SPIR-V with `glslangValidator -D -V` (halfway's register shifts: `s` +16, `t` +32,
/// `u` +160), legalised or not (`-Od`): the baseline halfway's HLSL path is compared with.
pub fn glslang_validator_hlsl(
    path: &str,
    stage: Stage,
    entry: &str,
    legalise: bool,
) -> Result<Vec<u8>, String> {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.spv");
    let mut args = vec![
        "-D",
        "-V",
        "-S",
        stage.extension(),
        "-e",
        entry,
        "--ssb",
        "16",
        "--stb",
        "32",
        "--suavb",
        "160",
        "--sib",
        "160",
        "-o",
    ];
    args.push(out.to_str().unwrap());
    if !legalise {
        args.push("-Od");
    }
    args.push(path);
    let (ok, report) = run_tool("glslangValidator", "glslang-tools", &args, None);
    if ok {
        Ok(std::fs::read(&out).unwrap())
    } else {
        Err(report)
    }
}

/// Checks HLSL text with glslang's HLSL front end (`glslangValidator -D -V`) as a `stage`
/// shader starting at `entry`; panics with its report.
pub fn hlsl_validator(text: &str, stage: Stage, entry: &str) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("shader.hlsl");
    std::fs::write(&path, text).unwrap();
    let out = dir.path().join("shader.spv");
    let (ok, report) = run_tool(
        "glslangValidator",
        "glslang-tools",
        &[
            "-D",
            "-V",
            "-S",
            stage.extension(),
            "-e",
            entry,
            path.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ],
        None,
    );
    assert!(
        ok,
        "glslangValidator rejected the HLSL:\n{report}\n--- source ---\n{text}"
    );
}

/// The naga HLSL idiom in `text` that FXC and DXC take and glslang's HLSL front end does not
/// (the README's known gaps), if any: a private array zero-initialised by a cast
/// (`static float g[4] = (float[4])0;`) or an array built from arrays
/// (`Constructarray2_array3_float__`).
pub fn hlsl_idiom_glslang_cannot_read(text: &str) -> Option<&'static str> {
    let cast_array = text.lines().any(|line| {
        let line = line.trim();
        line.starts_with("static ") && line.contains("[") && line.ends_with("])0;")
    });
    if cast_array {
        return Some("a private array zero-initialised by a cast");
    }
    let nested = text.match_indices("Constructarray").any(|(at, name)| {
        let rest = &text[at + name.len()..];
        rest.trim_start_matches(|c: char| c.is_ascii_digit())
            .starts_with("_array")
    });
    nested.then_some("an array built from arrays")
}

/// The workspace root. Every crate's tests name the shared files (`shaders/`, `tests/scenes/`)
/// from there, wherever Cargo runs them (a package's tests run in the package's folder).
pub fn workspace_root() -> &'static std::path::Path {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .find(|dir| dir.join("Cargo.lock").is_file())
        .expect("the workspace root holds Cargo.lock")
}

/// A path under the workspace root, as a string for the APIs that take `&str`.
pub fn workspace_path(relative: &str) -> String {
    workspace_root()
        .join(relative)
        .to_string_lossy()
        .into_owned()
}

/// Whether `d` is a panic that halfway caught, in either of the forms it reports one: an
/// "internal error" (`halfway::guard::isolate`), or a located error whose note carries the
/// panic ("naga's GLSL front end cannot read the code here", "naga stopped with a panic:
/// ..."). Either way a third-party parser or writer crashed on the input, which no input may
/// make it do: the tests that hold halfway to that treat both alike.
pub fn caught_panic(d: &halfway::Diagnostic) -> bool {
    d.message.contains("internal error") || d.notes.iter().any(|n| n.contains("with a panic"))
}
