//! glslang integration (feature `glslang`): which library is linked, HLSL through glslang to
//! every target, reference validation's located errors, the second GLSL path, and the worker
//! isolation.

use std::path::{Path, PathBuf};
use std::time::Duration;

use halfway::glslang::job::{Client, Dialect, Job};
use halfway::glslang::{self, worker, Input, Isolation};
use halfway::{FrontOptions, Output, Source, Stage, Target, Via};

use crate::tools::{spirv_val, wgsl_roundtrip};

fn words(output: Output) -> Vec<u32> {
    match output {
        Output::SpirV(words) => words,
        Output::Text(_) => panic!("expected SPIR-V"),
    }
}

fn text(output: Output) -> String {
    match output {
        Output::Text(text) => text,
        Output::SpirV(_) => panic!("expected text"),
    }
}

fn hlsl_options(entry: &str, stage: Stage) -> FrontOptions {
    FrontOptions::new().entry(entry).stage(stage)
}

// ---------------------------------------------------------------------------------------
// Linking: Debian's 12.0.0, not glslang-sys's vendored 16.x.

#[test]
fn debian_glslang_12_is_linked() {
    // What build.rs saw: the override's metadata, and so the shim.
    let linked = glslang::linked();
    assert_eq!(linked.flavor, Some("Debian 12.0.0"), "{linked:?}");
    assert!(
        linked.shim,
        "the entry-point shim must be compiled for Debian's 12.0.0"
    );
    // The library's own default limits are there (libglslang-default-resource-limits, which
    // glslang-sys's build does not compile) and equal halfway's copy.
    assert_eq!(glslang::default_resource_matches_library(), Some(true));
    // A behaviour of the linked code itself: GL_EXT_maximal_reconvergence arrived in glslang
    // 14; 12.0.0 does not know it, the vendored 16.x accepts it.
    let text = "#version 450\n#extension GL_EXT_maximal_reconvergence : require\n\
                layout(location = 0) out vec4 color;\nvoid main() { color = vec4(1.0); }\n";
    let error = glslang::validate(
        "ext.frag",
        text,
        Stage::Fragment,
        &[],
        &Isolation::InProcess,
    )
    .unwrap_err();
    assert!(
        error
            .first_message()
            .contains("extension not supported: GL_EXT_maximal_reconvergence"),
        "{error}"
    );
    // The SPIR-V header names glslang's generator version 11 (12.0.0's; 16.x writes 11 too,
    // so this only proves the words come from glslang at all).
    let spv = glslang::compile(
        "ok.frag",
        GLSL_450_FRAG,
        Stage::Fragment,
        Input::Glsl,
        &[],
        &Isolation::InProcess,
    )
    .unwrap();
    assert_eq!(spv[2], (8 << 16) | 11, "generator word");
}

// ---------------------------------------------------------------------------------------
// HLSL.

/// Readable names: none of glslang's HLSL mangling (`@VSMain(struct-...;`) shows through
/// naga's escaping (`u0040`, `u0028`, `u003B`), and the entry point keeps its name.
fn assert_readable(name: &str, out: &str, entry: &str) {
    for mangled in [
        "u0040",
        "u0028",
        "u003b",
        "u003B",
        "@VS",
        "@PS",
        "entryPointOutput",
        "unnamed",
    ] {
        assert!(
            !out.contains(mangled),
            "{name}: mangled name `{mangled}` in the output:\n{out}"
        );
    }
    assert!(
        out.contains(entry),
        "{name}: entry point `{entry}` missing:\n{out}"
    );
}

fn translate_hlsl(name: &str, bytes: Vec<u8>, entry: &str, stage: Stage, targets: &[Target]) {
    let parsed = halfway::parse(&Source::new(name, bytes), &hlsl_options(entry, stage))
        .unwrap_or_else(|e| panic!("{name} {entry}: {e}"));
    assert_eq!(parsed.entry(), Some(entry));
    for &target in targets {
        let output = halfway::write(&parsed, target)
            .unwrap_or_else(|e| panic!("{name} {entry} → {target:?}: {e}"));
        match (target, output) {
            (Target::SpirV, output) => spirv_val(&words(output)),
            (Target::Wgsl, output) => {
                let wgsl = text(output);
                assert!(wgsl.contains(&format!("fn {entry}(")), "{name}:\n{wgsl}");
                assert_readable(name, &wgsl, entry);
                wgsl_roundtrip(&wgsl);
            }
            (Target::Msl(_), output) => {
                assert_readable(name, output.as_text().unwrap(), entry);
                crate::tools::read_back(name, target, &output, stage, entry);
            }
            (target, output) => crate::tools::read_back(name, target, &output, stage, entry),
        }
    }
}

#[test]
fn canonical_hlsl_translates_to_every_target_for_both_entry_points() {
    let bytes = std::fs::read(crate::tools::workspace_path("shaders/blinn_phong.hlsl")).unwrap();
    for (entry, stage) in [("VSMain", Stage::Vertex), ("PSMain", Stage::Fragment)] {
        translate_hlsl(
            "shaders/blinn_phong.hlsl",
            bytes.clone(),
            entry,
            stage,
            &Target::ALL,
        );
    }
}

#[test]
fn canonical_hlsl_keeps_its_cbuffer_struct_and_input_names() {
    let bytes = std::fs::read(crate::tools::workspace_path("shaders/blinn_phong.hlsl")).unwrap();
    let parsed = halfway::parse(
        &Source::new("b.hlsl", bytes),
        &hlsl_options("PSMain", Stage::Fragment),
    )
    .unwrap();
    let wgsl = text(halfway::write(&parsed, Target::Wgsl).unwrap());
    for name in [
        "var<uniform> material: Material",
        "struct PointLight",
        "fn PSMain(@location(0) input_viewPos: vec3<f32>",
    ] {
        assert!(wgsl.contains(name), "`{name}` missing:\n{wgsl}");
    }
}

#[test]
fn hlsl_test_shaders_translate_to_wgsl_msl_and_spirv() {
    let mut count = 0;
    let mut paths: Vec<PathBuf> = std::fs::read_dir(crate::tools::workspace_path("tests/hlsl"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "hlsl"))
        .collect();
    paths.sort();
    for path in paths {
        let stem = path.file_stem().unwrap().to_str().unwrap();
        let (entry, stage) = if stem.ends_with("_vs") {
            ("VSMain", Stage::Vertex)
        } else if stem.ends_with("_ps") {
            ("PSMain", Stage::Fragment)
        } else {
            panic!("{}: name it *_vs.hlsl or *_ps.hlsl", path.display());
        };
        let targets = [
            Target::SpirV,
            Target::Wgsl,
            Target::Msl(halfway::MslVersion::DEFAULT),
        ];
        translate_hlsl(
            path.to_str().unwrap(),
            std::fs::read(&path).unwrap(),
            entry,
            stage,
            &targets,
        );
        count += 1;
    }
    assert!(count >= 10, "only {count} HLSL test shaders");
}

#[test]
fn hlsl_register_classes_get_their_own_binding_ranges() {
    // t0 and s0 would both be binding 0; b → +0, s → +16, t → +32 (interface::hlsl_bindings).
    let bindings = |file: &str| {
        let parsed = halfway::parse(
            &Source::new(
                file,
                std::fs::read(crate::tools::workspace_path(file)).unwrap(),
            ),
            &hlsl_options("PSMain", Stage::Fragment),
        )
        .unwrap();
        let mut found: Vec<(String, u32, u32)> = parsed
            .module()
            .global_variables
            .iter()
            .filter_map(|(_, v)| Some((v.name.clone()?, v.binding?.group, v.binding?.binding)))
            .collect();
        found.sort();
        found
    };
    assert_eq!(
        bindings("tests/hlsl/texture_ps.hlsl"),
        [
            ("albedo".to_owned(), 0, 32),
            ("linearSampler".to_owned(), 0, 16)
        ]
    );
    assert_eq!(
        bindings("tests/hlsl/sample_level_ps.hlsl"),
        [
            ("heightMap".to_owned(), 0, 33),
            ("pointSampler".to_owned(), 0, 17)
        ]
    );
    assert_eq!(
        bindings("tests/hlsl/nested_struct_ps.hlsl"),
        [("sceneBuffer".to_owned(), 0, 1)]
    );
}

#[test]
fn hlsl_is_legalised_every_function_inlined_and_no_name_mangled() {
    // glslang's legalisation (as `glslangValidator -D` runs it) inlines every call, overloads
    // and `out`/`inout` parameters included; what stays keeps readable names.
    let bytes =
        std::fs::read(crate::tools::workspace_path("tests/hlsl/functions_ps.hlsl")).unwrap();
    let parsed = halfway::parse(
        &Source::new("f.hlsl", bytes),
        &hlsl_options("PSMain", Stage::Fragment),
    )
    .unwrap();
    let wgsl = text(halfway::write(&parsed, Target::Wgsl).unwrap());
    for gone in ["fn shade", "fn split", "u0040", "u0028"] {
        assert!(!wgsl.contains(gone), "`{gone}` in:\n{wgsl}");
    }
    assert!(wgsl.contains("fn PSMain_io("), "{wgsl}");
    assert!(
        wgsl.contains("fn PSMain(@location(0) color: vec4<f32>)"),
        "{wgsl}"
    );
}

#[test]
fn hlsl_matrices_read_column_major_memory_like_glsl() {
    // glslang turns HLSL's default (column_major) float4x4 into a SPIR-V `RowMajor` matrix of
    // the transposed type, and `mul(M, v)` into `v * M'`; naga loads a RowMajor matrix as
    // column-major memory and transposes it. Net effect: the host writes M column by column
    // (16 bytes a column, as for GLSL's `mat4` and `M * v`) and the shader computes M·v.
    let spv = glslang::compile(
        "t.hlsl",
        &std::fs::read_to_string(crate::tools::workspace_path("tests/hlsl/transform_vs.hlsl"))
            .unwrap(),
        Stage::Vertex,
        Input::Hlsl { entry: "VSMain" },
        &[],
        &Isolation::InProcess,
    )
    .unwrap();
    let dis = crate::tools::spirv_dis(&spv);
    assert!(dis.contains("OpMemberDecorate %Camera 0 RowMajor"), "{dis}");
    assert!(
        dis.contains("OpMemberDecorate %Camera 0 MatrixStride 16"),
        "{dis}"
    );
    assert!(dis.contains("OpVectorTimesMatrix"), "{dis}");
    let parsed = halfway::parse(
        &Source::new(
            "t.hlsl",
            std::fs::read(crate::tools::workspace_path("tests/hlsl/transform_vs.hlsl")).unwrap(),
        ),
        &hlsl_options("VSMain", Stage::Vertex),
    )
    .unwrap();
    let wgsl = text(halfway::write(&parsed, Target::Wgsl).unwrap());
    // v * transpose(X) == X * v, X being the column-major reading of the buffer.
    assert!(wgsl.contains("* transpose("), "{wgsl}");
}

#[test]
fn hlsl_cbuffer_packing_naga_cannot_represent_is_an_error() {
    // HLSL packs a float3 right after a float (offset 20, inside the second 16-byte
    // register); glslang keeps that offset (Vulkan's relaxed block layout), naga requires
    // vec3 in a uniform buffer at a multiple of 16. Refused with naga's message, no crash.
    let text = "cbuffer P : register(b0)\n{\n    float4 a;\n    float b;\n    float3 c;\n};\n\
                float4 PSMain() : SV_Target { return float4(c * b, a.x); }\n";
    let error = halfway::parse(
        &Source::new("p.hlsl", text),
        &hlsl_options("PSMain", Stage::Fragment),
    )
    .unwrap_err();
    assert!(
        error
            .first_message()
            .contains("offset 20 is not a multiple of the required alignment 16"),
        "{error}"
    );
}

#[test]
fn hlsl_without_an_entry_point_is_an_error() {
    let text = "float4 PSMain() : SV_Target\n{\n    return 1.0;\n}\n";
    let error = glslang::compile(
        "e.hlsl",
        text,
        Stage::Fragment,
        Input::Hlsl { entry: "Main" },
        &[],
        &Isolation::InProcess,
    )
    .unwrap_err();
    assert_eq!(error.first_message(), "entry point `Main` not found");
}

// ---------------------------------------------------------------------------------------
// Reference validation: located errors.

struct Case {
    name: &'static str,
    stage: Stage,
    hlsl_entry: Option<&'static str>,
    text: &'static str,
    line: usize,
    col: usize,
    message: &'static str,
}

const fn glsl(
    name: &'static str,
    text: &'static str,
    line: usize,
    col: usize,
    message: &'static str,
) -> Case {
    Case {
        name,
        stage: Stage::Fragment,
        hlsl_entry: None,
        text,
        line,
        col,
        message,
    }
}

const fn hlsl(
    name: &'static str,
    text: &'static str,
    line: usize,
    col: usize,
    message: &'static str,
) -> Case {
    Case {
        name,
        stage: Stage::Fragment,
        hlsl_entry: Some("PSMain"),
        text,
        line,
        col,
        message,
    }
}

const ERRORS: &[Case] = &[
    // ESSL 1.00 (no #version: WebGL 1's reading), rules halfway's lowering does not check.
    glsl("no precision", "void main() {\n  float x = 1.0;\n  gl_FragColor = vec4(x);\n}\n", 2, 3, "default precision qualifier"),
    glsl("reserved word", "precision mediump float;\nuniform float input;\nvoid main() { gl_FragColor = vec4(input); }\n", 2, 15, "Reserved word"),
    glsl("gl_ prefix", "precision mediump float;\nfloat gl_thing;\nvoid main() { gl_FragColor = vec4(1.0); }\n", 2, 7, "\"gl_\" are reserved"),
    glsl("double underscore", "precision mediump float;\nfloat a__b;\nvoid main() { gl_FragColor = vec4(a__b); }\n", 2, 7, "consecutive underscores"),
    glsl(
        "non-constant loop bound",
        "precision mediump float;\nuniform int n;\nvoid main() {\n  float s = 0.0;\n  for (int i = 0; i < n; i++) { s += 1.0; }\n  gl_FragColor = vec4(s);\n}\n",
        5, 3, "inductive-loop condition",
    ),
    glsl(
        "while loop",
        "precision mediump float;\nvoid main() {\n  float s = 0.0;\n  while (s < 1.0) { s += 0.5; }\n  gl_FragColor = vec4(s);\n}\n",
        4, 3, "while loops not available",
    ),
    glsl(
        "dynamic uniform index in a fragment shader",
        "precision mediump float;\nuniform vec4 a[4];\nuniform int k;\nvoid main() {\n  gl_FragColor = a[k];\n}\n",
        5, 3, "Non-constant-index-expression",
    ),
    // GLSL 1.20 as written: `texture()` is GLSL 1.30's.
    glsl("1.20 texture()", "#version 120\nuniform sampler2D t;\nvoid main() {\n  gl_FragColor = texture(t, vec2(0.5));\n}\n", 4, 18, "no matching overloaded function"),
    // Vulkan GLSL 450.
    glsl("undeclared", "#version 450\nlayout(location = 0) out vec4 color;\nvoid main() {\n  color = vec4(missing);\n}\n", 4, 16, "undeclared identifier"),
    glsl("type mismatch", "#version 450\nlayout(location = 0) out vec4 color;\nvoid main() {\n  vec3 c = vec4(1.0);\n  color = vec4(c, 1.0);\n}\n", 4, 10, "cannot convert"),
    glsl("missing semicolon", "#version 450\nlayout(location = 0) out vec4 color;\nvoid main() {\n  color = vec4(1.0)\n}\n", 5, 1, "syntax error"),
    glsl("#error", "#version 450\n#error this shader is unfinished\nvoid main() {}\n", 2, 1, "this shader is unfinished"),
    glsl("loose uniform in Vulkan GLSL", "#version 450\nuniform float f;\nlayout(location = 0) out vec4 color;\nvoid main() {\n  color = vec4(f);\n}\n", 2, 1, "non-opaque uniforms outside a block"),
    // HLSL.
    hlsl("HLSL undeclared", "float4 PSMain() : SV_Target\n{\n    return float4(missing, 1.0);\n}\n", 3, 19, "unknown variable"),
    hlsl("HLSL missing semicolon", "float4 PSMain() : SV_Target\n{\n    float x = 1.0\n    return x;\n}\n", 4, 5, "Expected"),
    hlsl("HLSL no such field", "struct S { float a; };\nfloat4 PSMain() : SV_Target\n{\n    S s;\n    s.a = 1.0;\n    return s.b;\n}\n", 6, 14, "no such field"),
    hlsl("HLSL bad mul", "float4 PSMain(float3 v : TEXCOORD0) : SV_Target\n{\n    float4x4 m = (float4x4)0;\n    return mul(m, v, v);\n}\n", 4, 5, "mul arguments"),
];

#[test]
fn invalid_inputs_give_located_errors() {
    assert!(ERRORS.len() >= 10);
    for case in ERRORS {
        let result = match case.hlsl_entry {
            None => glslang::validate(case.name, case.text, case.stage, &[], &Isolation::InProcess),
            Some(entry) => glslang::compile(
                case.name,
                case.text,
                case.stage,
                Input::Hlsl { entry },
                &[],
                &Isolation::InProcess,
            )
            .map(drop),
        };
        let errors = result.expect_err(case.name);
        let first = &errors.0[0];
        assert_eq!(first.file, case.name);
        assert!(
            first.message.contains(case.message),
            "{}: {:?}",
            case.name,
            errors.0
        );
        assert_eq!(
            first.line_col(case.text),
            Some((case.line, case.col)),
            "{}: {:?}",
            case.name,
            first
        );
        // It renders as `file:line:col: error: ...` with an excerpt.
        let rendered = errors.render(case.text, false);
        assert!(
            rendered.starts_with(&format!("{}:{}:{}: error:", case.name, case.line, case.col)),
            "{rendered}"
        );
    }
}

#[test]
fn legacy_canonical_shaders_pass_reference_validation() {
    for (file, stage) in [
        ("blinn_phong.frag", Stage::Fragment),
        ("blinn_phong.vert", Stage::Vertex),
        ("blinn_phong_gouraud.frag", Stage::Fragment),
        ("blinn_phong_gouraud.vert", Stage::Vertex),
    ] {
        let text =
            std::fs::read_to_string(crate::tools::workspace_path(&format!("shaders/{file}")))
                .unwrap();
        glslang::validate(file, &text, stage, &[], &Isolation::InProcess)
            .unwrap_or_else(|e| panic!("{}", e.render(&text, false)));
    }
}

#[test]
fn legacy_dialects_are_read_as_written() {
    // 1.10 has texture2D and gl_FragColor, no precision needed on desktop.
    let desktop = "#version 110\nuniform sampler2D t;\nvoid main() {\n  gl_FragColor = texture2D(t, vec2(0.5));\n}\n";
    glslang::validate(
        "a.frag",
        desktop,
        Stage::Fragment,
        &[],
        &Isolation::InProcess,
    )
    .unwrap();
    // ESSL 3.00 without a client API.
    let es3 =
        "#version 300 es\nprecision mediump float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
    glslang::validate("b.frag", es3, Stage::Fragment, &[], &Isolation::InProcess).unwrap();
    // A missing main is a link error: no line, but still this file's.
    let error = glslang::validate(
        "c.frag",
        "precision mediump float;\nvoid f() {}\n",
        Stage::Fragment,
        &[],
        &Isolation::InProcess,
    )
    .unwrap_err();
    assert!(
        error.first_message().contains("Missing entry point"),
        "{error}"
    );
    assert_eq!(error.0[0].file, "c.frag");
}

#[test]
fn defines_apply_without_shifting_line_numbers() {
    let defines = [("GAIN".to_owned(), "2.0".to_owned())];
    let text = "#version 450\nlayout(location = 0) out vec4 color;\nvoid main() {\n  color = vec4(GAIN) + nope;\n}\n";
    let error = glslang::validate(
        "d.frag",
        text,
        Stage::Fragment,
        &defines,
        &Isolation::InProcess,
    )
    .unwrap_err();
    assert_eq!(error.0[0].line_col(text), Some((4, 24)), "{:?}", error.0);
    // Without the define GAIN is undeclared, first.
    let error =
        glslang::validate("d.frag", text, Stage::Fragment, &[], &Isolation::InProcess).unwrap_err();
    assert_eq!(error.0[0].line_col(text), Some((4, 16)), "{:?}", error.0);
    // A define cannot smuggle in a second line.
    let evil = [("A".to_owned(), "1\n#error".to_owned())];
    assert!(glslang::validate(
        "d.frag",
        GLSL_450_FRAG,
        Stage::Fragment,
        &evil,
        &Isolation::InProcess
    )
    .is_err());
}

#[test]
fn include_and_nul_are_refused_before_glslang() {
    let text = "float4 PSMain() : SV_Target { return 1; }\n  #include \"/etc/passwd\"\n";
    let error = glslang::compile(
        "i.hlsl",
        text,
        Stage::Fragment,
        Input::Hlsl { entry: "PSMain" },
        &[],
        &Isolation::InProcess,
    )
    .unwrap_err();
    assert_eq!(error.0[0].line_col(text), Some((2, 3)));
    let text = "#version 450\nvoid main() {}\0\n";
    let error =
        glslang::validate("n.frag", text, Stage::Fragment, &[], &Isolation::InProcess).unwrap_err();
    assert_eq!(error.0[0].line_col(text), Some((2, 15)));
}

// ---------------------------------------------------------------------------------------
// The second GLSL path: glslang → SPIR-V → naga, against naga's own GLSL front end.

const GLSL_450_FRAG: &str = "#version 450
layout(location = 0) in vec3 normalInterp;
layout(location = 1) in vec3 vertPos;
layout(location = 0) out vec4 fragColor;
layout(set = 0, binding = 0) uniform Material {
    vec3 lightPos;
    float shininess;
    vec3 lightColor;
    float lightPower;
    vec3 ambientColor;
    float screenGamma;
    vec3 diffuseColor;
    int mode;
    vec3 specColor;
};
void main() {
    vec3 normal = normalize(normalInterp);
    vec3 lightDir = lightPos - vertPos;
    float distance = dot(lightDir, lightDir);
    lightDir = normalize(lightDir);
    float lambertian = max(dot(lightDir, normal), 0.0);
    float specular = 0.0;
    if (lambertian > 0.0) {
        vec3 viewDir = normalize(-vertPos);
        if (mode == 1) {
            vec3 reflectDir = reflect(-lightDir, normal);
            specular = pow(max(dot(reflectDir, viewDir), 0.0), shininess / 4.0);
        } else {
            vec3 halfDir = normalize(lightDir + viewDir);
            specular = pow(max(dot(halfDir, normal), 0.0), shininess);
        }
    }
    vec3 colorLinear = ambientColor
        + diffuseColor * lambertian * lightColor * lightPower / distance
        + specColor * specular * lightColor * lightPower / distance;
    fragColor = vec4(pow(colorLinear, vec3(1.0 / screenGamma)), 1.0);
}
";

const GLSL_450_VERT: &str = "#version 450
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 0) out vec3 normalInterp;
layout(location = 1) out vec3 vertPos;
layout(set = 0, binding = 1) uniform Transform {
    mat4 projection;
    mat4 modelview;
    mat4 normalMat;
};
void main() {
    vec4 vertPos4 = modelview * vec4(position, 1.0);
    vertPos = vec3(vertPos4) / vertPos4.w;
    normalInterp = vec3(normalMat * vec4(normal, 0.0));
    gl_Position = projection * vertPos4;
}
";

#[test]
fn both_glsl_paths_give_valid_spirv() {
    for (name, text) in [("bp.frag", GLSL_450_FRAG), ("bp.vert", GLSL_450_VERT)] {
        let source = Source::new(name, text);
        let mut outputs = Vec::new();
        for via in [Via::Naga, Via::Glslang] {
            let options = FrontOptions::new().via(via).reference_check(true);
            let parsed = halfway::parse(&source, &options)
                .unwrap_or_else(|e| panic!("{name} via {via:?}: {e}"));
            let spv = words(halfway::write(&parsed, Target::SpirV).unwrap());
            spirv_val(&spv);
            let wgsl = text_of(&parsed);
            wgsl_roundtrip(&wgsl);
            outputs.push((
                parsed.module().entry_points.len(),
                parsed.interface().clone(),
                wgsl,
            ));
        }
        // Same entry points and the same interface: locations, bindings, the uniform layout.
        // (Fragment output names differ: naga's SPIR-V reader does not carry the output
        // variable's name onto the entry point's result, so reflection calls it `out0`.)
        assert_eq!(outputs[0].0, outputs[1].0, "{name}");
        let (naga_map, glslang_map) = (&outputs[0].1, &outputs[1].1);
        assert_eq!(naga_map.attributes, glslang_map.attributes, "{name}");
        // (Varying names too, for vertex outputs: the same reader limitation.)
        let varyings = |map: &halfway::InterfaceMap| {
            let mut v: Vec<_> = map
                .varyings
                .iter()
                .map(|v| (v.location, v.ty.clone()))
                .collect();
            v.sort();
            v
        };
        assert_eq!(varyings(naga_map), varyings(glslang_map), "{name}");
        assert_eq!(
            naga_map.uniform_blocks, glslang_map.uniform_blocks,
            "{name}"
        );
        let locations = |map: &halfway::InterfaceMap| {
            map.outputs
                .iter()
                .map(|o| (o.location, o.ty.clone()))
                .collect::<Vec<_>>()
        };
        assert_eq!(locations(naga_map), locations(glslang_map), "{name}");
    }
}

#[test]
fn legacy_lowering_through_glslang_gives_valid_spirv() {
    // The legacy lowering's GLSL 450 compiled by glslang, against naga's GLSL front end.
    let read = |f: &str| {
        Source::new(
            format!("shaders/{f}"),
            std::fs::read(crate::tools::workspace_path(&format!("shaders/{f}"))).unwrap(),
        )
    };
    for (vert, frag) in [
        ("blinn_phong.vert", "blinn_phong.frag"),
        ("blinn_phong_gouraud.vert", "blinn_phong_gouraud.frag"),
    ] {
        for via in [Via::Naga, Via::Glslang] {
            let options = FrontOptions::new().via(via).reference_check(true);
            let (v, f) = halfway::parse_pair(&read(vert), &read(frag), &options)
                .unwrap_or_else(|e| panic!("{vert}+{frag} via {via:?}: {e}"));
            for parsed in [&v, &f] {
                spirv_val(&words(halfway::write(parsed, Target::SpirV).unwrap()));
                wgsl_roundtrip(&text_of(parsed));
            }
        }
    }
}

fn text_of(parsed: &halfway::Parsed) -> String {
    text(halfway::write(parsed, Target::Wgsl).unwrap())
}

// ---------------------------------------------------------------------------------------
// Worker isolation.

fn job(dialect: Dialect, stage: Stage, text: &str, entry: Option<&str>) -> Job {
    Job {
        dialect,
        client: Client::Vulkan,
        stage,
        text: text.to_owned(),
        preamble: String::new(),
        entry: entry.map(str::to_owned),
        default_version: 100,
        default_es: false,
        appendix_a: false,
        spirv: true,
    }
}

#[test]
fn worker_serves_one_job_over_streams() {
    let request =
        serde_json::to_vec(&job(Dialect::Glsl, Stage::Fragment, GLSL_450_FRAG, None)).unwrap();
    let mut answer = Vec::new();
    assert_eq!(worker::serve(&mut request.as_slice(), &mut answer), 0);
    let answer = String::from_utf8(answer).unwrap();
    let outcome: glslang::job::Outcome = serde_json::from_str(answer.trim()).unwrap();
    assert!(outcome.ok, "{}", outcome.log);
    let in_process = glslang::compile(
        "x.frag",
        GLSL_450_FRAG,
        Stage::Fragment,
        Input::Glsl,
        &[],
        &Isolation::InProcess,
    )
    .unwrap();
    assert_eq!(outcome.words, in_process);
    // A malformed job is refused with exit code 2, no answer.
    let mut answer = Vec::new();
    assert_eq!(worker::serve(&mut &b"{not json"[..], &mut answer), 2);
    assert!(answer.is_empty());
}

/// A shell script standing in for the worker executable.
fn script(dir: &Path, name: &str, body: &str) -> PathBuf {
    use std::os::unix::fs::PermissionsExt;
    let path = dir.join(name);
    std::fs::write(&path, format!("#!/bin/sh\n{body}\n")).unwrap();
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
    path
}

#[test]
fn a_worker_killed_by_a_signal_becomes_a_located_diagnostic() {
    let dir = tempfile::tempdir().unwrap();
    let exe = script(dir.path(), "segv", "cat > /dev/null; kill -SEGV $$");
    let text = "#version 450\nvoid main() {}\n";
    let error = glslang::validate(
        "s.frag",
        text,
        Stage::Fragment,
        &[],
        &Isolation::Worker(exe),
    )
    .unwrap_err();
    assert_eq!(
        error.first_message(),
        "glslang crashed on this input (signal 11, SIGSEGV)"
    );
    assert_eq!(error.0[0].line_col(text), Some((1, 1)));
}

/// A worker that would sleep for an hour: `run` reports the timeout and the process is gone
/// when it returns, which only a kill explains. No wall time is asserted; a watchdog thread
/// kills the sleeper itself (and fails the test) if `run` has not returned after two
/// minutes, so that a worker halfway fails to kill makes a failure, not a hang.
#[test]
fn a_hanging_worker_is_killed_after_the_timeout() {
    let dir = tempfile::tempdir().unwrap();
    let pid_file = dir.path().join("pid");
    let exe = script(
        dir.path(),
        "hang",
        &format!("echo $$ > {}\nexec sleep 3600", pid_file.display()),
    );
    let (done, finished) = std::sync::mpsc::channel();
    let runner = std::thread::spawn(move || {
        let outcome = worker::run(
            &exe,
            &job(Dialect::Glsl, Stage::Fragment, GLSL_450_FRAG, None),
            Duration::from_millis(300),
        );
        let _ = done.send(());
        outcome
    });
    let watchdog_fired = finished.recv_timeout(Duration::from_secs(120)).is_err();
    let pid: u32 = std::fs::read_to_string(&pid_file)
        .expect("the worker started")
        .trim()
        .parse()
        .unwrap();
    if watchdog_fired {
        let _ = std::process::Command::new("kill")
            .args(["-9", &pid.to_string()])
            .status();
    }
    let failure = runner.join().unwrap().unwrap_err();
    assert!(!watchdog_fired, "halfway did not kill the hanging worker");
    assert!(
        matches!(failure, worker::Failure::Timeout(t) if t == Duration::from_millis(300)),
        "{failure:?}"
    );
    assert!(
        !Path::new(&format!("/proc/{pid}")).exists(),
        "the worker {pid} still runs"
    );
}

/// A worker stopped at the timeout is an error located at the file, through the CLI: exit 1,
/// `path:1:1:` and what to set to allow longer. The timeout of 1 ms ends every compile
/// (starting the worker alone takes longer).
#[test]
fn a_worker_past_the_timeout_is_a_located_error() {
    let dir = tempfile::tempdir().unwrap();
    let frag = dir.path().join("slow.frag");
    std::fs::write(&frag, GLSL_450_FRAG).unwrap();
    let out = crate::halfway()
        .env(worker::TIMEOUT_ENV, "1")
        .arg("translate")
        .arg(&frag)
        .args(["--via", "glslang", "--to", "wgsl"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.starts_with(&format!(
            "{}:1:1: error: glslang did not finish on this input within 1 ms; it was stopped",
            frag.display()
        )),
        "{stderr}"
    );
    assert!(stderr.contains(worker::TIMEOUT_ENV), "{stderr}");
    assert!(out.stdout.is_empty());
}

#[test]
fn a_missing_or_silent_worker_is_an_error_not_a_hang() {
    let error = glslang::validate(
        "m.frag",
        GLSL_450_FRAG,
        Stage::Fragment,
        &[],
        &Isolation::Worker("/nonexistent/halfway".into()),
    )
    .unwrap_err();
    assert!(
        error
            .first_message()
            .starts_with("cannot start the glslang worker"),
        "{error}"
    );
    let dir = tempfile::tempdir().unwrap();
    let exe = script(
        dir.path(),
        "silent",
        "cat > /dev/null; echo oops >&2; exit 3",
    );
    let error = glslang::validate(
        "m.frag",
        GLSL_450_FRAG,
        Stage::Fragment,
        &[],
        &Isolation::Worker(exe),
    )
    .unwrap_err();
    assert_eq!(
        error.first_message(),
        "the glslang worker gave no answer (exit status 3)"
    );
    assert!(
        error.0[0].notes.iter().any(|n| n.contains("oops")),
        "{:?}",
        error.0[0].notes
    );
}

/// Set in the environment of [`worker_child`]'s process: the glslang stack it gets, in bytes.
const CHILD_ENV: &str = "HALFWAY_TEST_GLSLANG_WORKER_STACK";

/// Not a test: the body of a real glslang worker process, for the tests below. Until the lead
/// wires `__glslang-worker` into the halfway binary, this test binary plays the worker: a
/// script runs it with only this "test" selected and `CHILD_ENV` set, and it then serves one
/// job on its stdin socket exactly as `halfway __glslang-worker` does (`worker_main`).
#[test]
#[ignore = "runs only as a child process of the worker tests"]
fn worker_child() {
    let Some(stack) = std::env::var(CHILD_ENV).ok().and_then(|s| s.parse().ok()) else {
        return;
    };
    let code = worker::serve_with_stack(
        &mut std::io::stdin().lock(),
        &mut worker::answer_channel().unwrap(),
        stack,
    );
    std::process::exit(code);
}

fn test_binary_as_worker(dir: &Path, stack: usize) -> PathBuf {
    let me = std::env::current_exe().unwrap();
    script(
        dir,
        "worker",
        &format!(
            "{CHILD_ENV}={stack} exec '{}' glslang::worker_child --exact --ignored --nocapture --test-threads 1 -q",
            me.display()
        ),
    )
}

#[test]
fn a_real_worker_process_compiles_like_in_process() {
    let dir = tempfile::tempdir().unwrap();
    let exe = test_binary_as_worker(dir.path(), 256 << 20);
    let hlsl =
        std::fs::read_to_string(crate::tools::workspace_path("shaders/blinn_phong.hlsl")).unwrap();
    let input = || Input::Hlsl { entry: "PSMain" };
    let via_worker = glslang::compile(
        "b.hlsl",
        &hlsl,
        Stage::Fragment,
        input(),
        &[],
        &Isolation::Worker(exe.clone()),
    )
    .unwrap();
    let in_process = glslang::compile(
        "b.hlsl",
        &hlsl,
        Stage::Fragment,
        input(),
        &[],
        &Isolation::InProcess,
    )
    .unwrap();
    assert_eq!(via_worker, in_process);
    // Errors come back located, as in-process.
    let case = &ERRORS[0];
    let error = glslang::validate(
        case.name,
        case.text,
        case.stage,
        &[],
        &Isolation::Worker(exe),
    )
    .unwrap_err();
    assert_eq!(error.0[0].line_col(case.text), Some((case.line, case.col)));
}

/// `c = x+x+...+x`: glslang's tree walks recurse once per term. With 60 000 terms an 8 MiB
/// stack overflows (found by fuzzing; `glslangValidator` segfaults on 20 000).
fn stack_bomb() -> String {
    format!(
        "#version 450\nlayout(location = 0) in float y;\nlayout(location = 0) out float c;\n\
         void main() {{ float x = y; c = x{}; }}\n",
        "+x".repeat(60_000)
    )
}

#[test]
fn a_real_glslang_crash_in_the_worker_leaves_this_process_alive() {
    let dir = tempfile::tempdir().unwrap();
    let exe = test_binary_as_worker(dir.path(), 8 << 20);
    let text = stack_bomb();
    // The job goes to the worker directly: `compile` itself refuses so long a chain before
    // glslang sees it (below).
    let bomb = job(Dialect::Glsl, Stage::Fragment, &text, None);
    let failure = worker::run(&exe, &bomb, Duration::from_secs(60)).unwrap_err();
    // Rust's stack-overflow handler aborts (SIGABRT); a fault past the guard page is SIGSEGV.
    assert!(
        matches!(failure, worker::Failure::Signal(6 | 11)),
        "{failure:?}"
    );
    // In this process, glslang's 256 MiB stack takes the same input.
    let request = serde_json::to_vec(&bomb).unwrap();
    let mut answer = Vec::new();
    assert_eq!(worker::serve(&mut request.as_slice(), &mut answer), 0);
    let outcome: glslang::job::Outcome = serde_json::from_slice(&answer).unwrap();
    assert!(outcome.ok, "{}", outcome.log);
    // Through `compile`, the chain is refused, located, before glslang runs.
    let error = glslang::compile(
        "bomb.frag",
        &text,
        Stage::Fragment,
        Input::Glsl,
        &[],
        &Isolation::InProcess,
    )
    .unwrap_err();
    assert!(
        error
            .first_message()
            .starts_with("an expression chains more than"),
        "{error}"
    );
    assert_eq!(error.0[0].line_col(&text).map(|(line, _)| line), Some(4));
}

#[test]
fn the_halfway_binary_is_a_worker() {
    let exe = assert_cmd::cargo::cargo_bin("halfway");
    let hlsl =
        std::fs::read_to_string(crate::tools::workspace_path("shaders/blinn_phong.hlsl")).unwrap();
    let input = || Input::Hlsl { entry: "VSMain" };
    let via_worker = glslang::compile(
        "b.hlsl",
        &hlsl,
        Stage::Vertex,
        input(),
        &[],
        &Isolation::Worker(exe),
    )
    .unwrap();
    let in_process = glslang::compile(
        "b.hlsl",
        &hlsl,
        Stage::Vertex,
        input(),
        &[],
        &Isolation::InProcess,
    )
    .unwrap();
    assert_eq!(via_worker, in_process);
}
