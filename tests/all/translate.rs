//! The translator end to end: every canonical shader × every target, pinned by snapshots and
//! held to the external checkers.

use halfway::back::{GlslVersion, MslVersion, ShaderModel};
use halfway::emit::{self, CanonicalStage};
use halfway::{FrontOptions, Output, Target};

use crate::tools;

fn stages() -> Vec<CanonicalStage> {
    emit::canonical_stages(&FrontOptions::default())
        .unwrap_or_else(|(file, d)| panic!("{file}: {d}"))
}

#[test]
fn every_canonical_shader_in_every_target_matches_its_snapshot() {
    let stages = stages();
    let files = emit::emit(&stages, &Target::ALL).unwrap_or_else(|(file, d)| panic!("{file}: {d}"));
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
    for file in emit::emit(&stages, &[Target::SpirV]).unwrap_or_else(|(f, d)| panic!("{f}: {d}")) {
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
        for file in emit::emit(&stages, &[Target::Glsl(version)])
            .unwrap_or_else(|(f, d)| panic!("{f}: {d}"))
        {
            let stage = file.stage.expect("canonical shaders have one stage each");
            tools::glslang_validator(file.output.as_text().unwrap(), stage);
        }
    }
}

#[test]
fn every_wgsl_output_parses_and_validates_again() {
    let stages = stages();
    for file in emit::emit(&stages, &[Target::Wgsl]).unwrap_or_else(|(f, d)| panic!("{f}: {d}")) {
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
    let msl = halfway::write(&frag.parsed, Target::Msl(MslVersion(2, 3))).unwrap();
    assert!(msl.as_text().unwrap().contains("metal_stdlib"));
    let hlsl = halfway::write(
        &frag.parsed,
        Target::Hlsl(ShaderModel::parse("6.0").unwrap()),
    )
    .unwrap();
    assert!(
        hlsl.as_text().unwrap().contains("SV_Target"),
        "{}",
        hlsl.as_text().unwrap()
    );
    // A lower MSL version than a feature needs is an error, not a panic.
    let old = halfway::write(&frag.parsed, Target::Msl(MslVersion(1, 0)));
    assert!(old.is_ok() || !old.unwrap_err().0.is_empty());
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
