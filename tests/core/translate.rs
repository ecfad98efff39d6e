//! The translator end to end: every canonical shader × every target, pinned by snapshots and
//! held to the external checkers.

use halfway::emit::{self, CanonicalStage};
use halfway::{EsslPrecision, GlslVersion, MslVersion, ShaderModel};
use halfway::{FrontOptions, Output, Target};

use crate::tools;

fn stages() -> Vec<CanonicalStage> {
    emit::canonical_stages(&FrontOptions::default())
        .unwrap_or_else(|(file, d)| panic!("{file}: {d}"))
}

#[test]
fn every_canonical_shader_in_every_target_matches_its_snapshot() {
    let stages = stages();
    let files = emit::write_targets(&stages, &Target::ALL)
        .unwrap_or_else(|(file, d)| panic!("{file}: {d}"));
    assert_eq!(files.len(), stages.len() * Target::ALL.len());
    for file in files {
        let text = match &file.output {
            Output::Text(text) => text.clone(),
            // Binary SPIR-V is pinned by its disassembly, which a reviewer can read.
            Output::SpirV(words) => tools::spirv_dis(words),
        };
        insta::assert_snapshot!(file.file_name.clone(), text);
    }
}

#[test]
fn every_spirv_output_passes_spirv_val() {
    let stages = stages();
    for file in
        emit::write_targets(&stages, &[Target::SpirV]).unwrap_or_else(|(f, d)| panic!("{f}: {d}"))
    {
        let Output::SpirV(words) = &file.output else {
            unreachable!()
        };
        tools::spirv_val(words);
    }
}

#[test]
fn every_glsl_output_passes_glslang_validator() {
    let stages = stages();
    let versions = [
        GlslVersion::Es300,
        GlslVersion::Es310,
        GlslVersion::Desktop330,
        GlslVersion::Desktop450,
    ];
    for version in versions {
        for file in emit::write_targets(&stages, &[Target::Glsl(version)])
            .unwrap_or_else(|(f, d)| panic!("{f}: {d}"))
        {
            let stage = file.stage.expect("canonical shaders have one stage each");
            tools::glslang_validator(file.output.as_text().unwrap(), stage);
        }
    }
}

#[test]
fn every_essl100_output_passes_glslang_validator_as_es_100() {
    let stages = stages();
    let files = emit::write_targets(&stages, &[Target::Essl100(EsslPrecision::DEFAULT)])
        .unwrap_or_else(|(f, d)| panic!("{f}: {d}"));
    assert_eq!(files.len(), stages.len());
    for file in files {
        let stage = file.stage.expect("canonical shaders have one stage each");
        tools::essl100_validator(file.output.as_text().unwrap(), stage);
    }
}

/// The checker above reads `#version 100` as ES 1.00: a shader valid but for one ES 3.00
/// addition (`uint`, `%`, `switch`) is rejected.
#[test]
fn essl100_checker_rejects_what_es_100_lacks() {
    let body = |line: &str| {
        format!("#version 100\nprecision highp float;\nvoid main() {{\n    int i = 3;\n    {line}\n    gl_FragColor = vec4(float(i));\n}}\n")
    };
    tools::essl100_validator(&body("i = i + 1;"), halfway::Stage::Fragment);
    for added in [
        "uint u = 1u; i = int(u);",
        "i = i % 2;",
        "switch (i) { default: i = 1; }",
    ] {
        assert!(
            tools::glslang_validator_accepts(&body(added), halfway::Stage::Fragment).is_err(),
            "glslang took `{added}` as ES 1.00"
        );
    }
}

#[test]
fn every_wgsl_output_parses_and_validates_again() {
    let stages = stages();
    for file in
        emit::write_targets(&stages, &[Target::Wgsl]).unwrap_or_else(|(f, d)| panic!("{f}: {d}"))
    {
        tools::wgsl_roundtrip(file.output.as_text().unwrap());
    }
}

#[test]
fn msl_and_hlsl_versions_are_honoured() {
    let stages = stages();
    let frag = stages
        .iter()
        .find(|s| s.name == "blinn_phong.frag")
        .unwrap();
    for (version, header) in [
        (MslVersion(1, 2), "// language: metal1.2"),
        (MslVersion(2, 3), "// language: metal2.3"),
    ] {
        let msl = text(halfway::write(&frag.parsed, Target::Msl(version)).unwrap());
        assert!(msl.contains(header), "no `{header}`:\n{msl}");
    }
    // A packed 8-bit dot product: SM 6.4 has an intrinsic for it, earlier models get
    // arithmetic; MSL 2.1 packs with `packed_char4`, earlier versions with shifts.
    let wgsl = "@fragment fn main(@location(0) @interpolate(flat) a: vec4<i32>) -> @location(0) vec4<f32> {\n\
                let p = pack4xI8(a);\n\
                return vec4<f32>(f32(dot4I8Packed(p, p)));\n}\n";
    let parsed = halfway::parse(
        &halfway::Source::new("packed.wgsl", wgsl),
        &FrontOptions::default(),
    )
    .unwrap();
    let hlsl = |model: &str| {
        text(halfway::write(&parsed, Target::Hlsl(ShaderModel::parse(model).unwrap())).unwrap())
    };
    assert!(hlsl("6.4").contains("dot4add_i8packed("), "{}", hlsl("6.4"));
    assert!(
        !hlsl("5.1").contains("dot4add_i8packed("),
        "{}",
        hlsl("5.1")
    );
    let msl = |version| text(halfway::write(&parsed, Target::Msl(version)).unwrap());
    assert!(msl(MslVersion(2, 1)).contains("packed_char4"));
    assert!(!msl(MslVersion(2, 0)).contains("packed_char4"));
}

#[test]
fn shader_models_are_the_ones_naga_writes_and_another_is_an_error() {
    // halfway's own MAJOR.MINOR pair (it exists without the `hlsl` feature), read as the CLI
    // spells it and mapped to naga's enum only by the writer.
    for (text, model) in [
        ("5.0", (5, 0)),
        ("5.1", (5, 1)),
        ("6.0", (6, 0)),
        ("sm_6_9", (6, 9)),
    ] {
        assert_eq!(
            ShaderModel::parse(text),
            Some(ShaderModel(model.0, model.1)),
            "{text}"
        );
    }
    for text in ["5.2", "7.0", "6", "6.10", "4.0", "x.y", ""] {
        assert_eq!(ShaderModel::parse(text), None, "{text}");
    }
    let parsed = halfway::parse(
        &halfway::Source::new("f.wgsl", "@fragment fn main() {}"),
        &FrontOptions::default(),
    )
    .unwrap();
    let error = halfway::write(&parsed, Target::Hlsl(ShaderModel(7, 0))).unwrap_err();
    assert!(
        error.first_message().contains("shader model 7.0"),
        "{}",
        error.first_message()
    );
}

fn text(output: Output) -> String {
    output.as_text().expect("a text target").to_owned()
}

#[test]
fn no_output_has_a_placeholder_binding() {
    // naga writes `[[user(fakeN)]]` (not MSL) for a resource without a slot unless told not
    // to; every canonical shader in every target, at each MSL version halfway offers.
    let stages = stages();
    let mut targets = Target::ALL.to_vec();
    targets.extend([MslVersion(1, 2), MslVersion(2, 3)].map(Target::Msl));
    for file in emit::write_targets(&stages, &targets).unwrap_or_else(|(f, d)| panic!("{f}: {d}")) {
        if let Output::Text(text) = &file.output {
            tools::assert_no_placeholder_bindings(&file.file_name, text);
        }
    }
}

#[test]
fn msl_slots_follow_the_documented_rule_and_are_listed() {
    // Buffers, textures and samplers in (set, binding) order, each numbered from 0.
    let frag = "precision mediump float;\nuniform sampler2D a;\nuniform samplerCube b;\nuniform vec4 tint;\nvarying vec2 uv;\nvoid main() { gl_FragColor = tint * texture2D(a, uv) * textureCube(b, vec3(uv, 1.0)); }\n";
    let parsed = halfway::parse(
        &halfway::Source::new("slots.frag", frag),
        &FrontOptions::default(),
    )
    .unwrap();
    let slots: Vec<(u32, String, u32)> = parsed
        .interface()
        .msl
        .resources
        .iter()
        .map(|s| (s.binding, format!("{:?}", s.table), s.slot))
        .collect();
    let expected = [
        (0, "Buffer", 0),
        (1, "Texture", 0),
        (2, "Sampler", 0),
        (3, "Texture", 1),
        (4, "Sampler", 1),
    ]
    .map(|(b, t, s)| (b, t.to_owned(), s));
    assert_eq!(slots, expected);
    let msl = text(halfway::write(&parsed, Target::Msl(MslVersion::DEFAULT)).unwrap());
    for attribute in [
        "[[buffer(0)]]",
        "[[texture(0)]]",
        "[[sampler(0)]]",
        "[[texture(1)]]",
        "[[sampler(1)]]",
    ] {
        assert!(msl.contains(attribute), "no {attribute}:\n{msl}");
    }
    let json = serde_json::to_value(parsed.interface()).unwrap();
    assert_eq!(json["msl"]["resources"][0]["name"], "halfway_Uniforms");
    assert_eq!(json["msl"]["resources"][3]["table"], "texture");
    assert_eq!(json["msl"]["resources"][3]["slot"], 1);
}

#[test]
fn wgsl_and_spirv_outputs_translate_again() {
    // Round trips: the WGSL and the SPIR-V halfway writes are inputs it reads.
    let stages = stages();
    for stage in stages
        .iter()
        .filter(|s| s.source_name.ends_with(".frag") || s.source_name.ends_with(".vert"))
    {
        for target in [Target::Wgsl, Target::SpirV] {
            let output = halfway::write(&stage.parsed, target).unwrap();
            let name = format!("{}.{}", stage.name, target.extension());
            let source = halfway::Source::new(name, output.to_bytes());
            let again =
                halfway::parse(&source, &FrontOptions::default()).unwrap_or_else(|d| panic!("{d}"));
            halfway::write(&again, Target::Msl(MslVersion::DEFAULT)).unwrap();
        }
    }
}

#[test]
fn glsl_versions_naga_cannot_read_say_what_can() {
    let cases = [
        ("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", "--via glslang"),
        ("#version 300 es\nprecision mediump float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", "WebGL2"),
    ];
    for (text, hint) in cases {
        let source = halfway::Source::new("modern.frag", text);
        let error = halfway::parse(&source, &FrontOptions::default()).unwrap_err();
        let first = &error.0[0];
        assert_eq!(first.line_col(text), Some((1, 10)), "{first:?}");
        assert!(first.notes.iter().any(|n| n.contains(hint)), "{first:?}");
    }
}

/// A pass hands its module back through `Parsed::with_module`, which validates it: a module
/// the pass broke is refused with the validator's error, located in the user's file through
/// the input's maps (here the legacy lowering's source map), and a sound one comes back
/// without the lowered text it no longer matches.
#[test]
fn with_module_validates_what_a_pass_returns() {
    let frag = halfway::shaders::find("blinn_phong.frag").unwrap().source();
    let text = frag.text().unwrap().to_owned();
    let parsed = halfway::parse(&frag, &FrontOptions::default()).unwrap();
    assert!(parsed.lowered().is_some());
    let same = parsed.with_module(parsed.module().clone()).unwrap();
    assert_eq!(same.lowered(), None);
    assert_eq!(same.interface(), parsed.interface());
    let mut broken = parsed.module().clone();
    let stores = broken
        .functions
        .iter_mut()
        .map(|(_, f)| f)
        .chain(broken.entry_points.iter_mut().map(|ep| &mut ep.function))
        .flat_map(|f| f.body.iter_mut())
        .find_map(|s| match s {
            naga::Statement::Store { pointer, value } => Some((pointer, value)),
            _ => None,
        });
    let (pointer, value) = stores.expect("the canonical fragment shader stores");
    std::mem::swap(pointer, value);
    let error = parsed.with_module(broken).unwrap_err();
    assert!(error.message.starts_with("invalid shader"), "{error:?}");
    assert_eq!(error.file, frag.name);
    let (line, _) = error.line_col(&text).expect("located in the user's file");
    assert!(text.lines().nth(line - 1).is_some(), "{error:?}");
}

/// Without the `glslang` feature, `front::glslang` is a stub: every request that needs
/// glslang is refused, naming what asked and the feature, and nothing else changes.
#[cfg(not(feature = "glslang"))]
#[test]
fn without_the_glslang_feature_each_glslang_request_is_refused() {
    use halfway::{Source, Stage, Via};
    let shader = |name: &str| halfway::shaders::find(name).unwrap().source();
    let (vert, frag) = (shader("blinn_phong.vert"), shader("blinn_phong.frag"));
    let modern = Source::new(
        "m.frag",
        "#version 450\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n",
    );
    let hlsl = Source::new("b.hlsl", "float4 PSMain() : SV_Target { return 1; }\n");
    let via = FrontOptions::new().via(Via::Glslang);
    let check = FrontOptions::new().reference_check(true);
    let cases = [
        (
            halfway::parse(&frag, &via),
            "blinn_phong.frag",
            "--via glslang",
        ),
        (halfway::parse(&modern, &via), "m.frag", "--via glslang"),
        (
            halfway::parse_pair(&vert, &frag, &via).map(|(v, _)| v),
            "blinn_phong.vert",
            "--via glslang",
        ),
        (
            halfway::parse(&frag, &check),
            "blinn_phong.frag",
            "the reference check",
        ),
        (
            halfway::parse(&modern, &check),
            "m.frag",
            "the reference check",
        ),
        (
            halfway::parse(
                &hlsl,
                &FrontOptions::new().stage(Stage::Fragment).entry("PSMain"),
            ),
            "b.hlsl",
            "HLSL input",
        ),
    ];
    for (result, file, what) in cases {
        let error = result.unwrap_err();
        assert_eq!(
            error.first_message(),
            format!("{what} needs glslang, and halfway was built without the `glslang` feature")
        );
        assert!(error.0[0].file.ends_with(file), "{error:?}");
    }
    // The same sources read without glslang.
    halfway::parse(&modern, &FrontOptions::default()).unwrap();
    halfway::parse_pair(&vert, &frag, &FrontOptions::default()).unwrap();
}
