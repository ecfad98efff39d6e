//! HLSL through halfway against the baseline `glslangValidator -Od` + naga, on the shaders of
//! `tests/hlsl/` (HLSL features one by one) and `tests/hlsl/legalise/` (what needs glslang's
//! legalisation: opaque values in functions, structs and locals; a loop that returns; a
//! multidimensional constant table; 1D and arrayed textures). Every output halfway writes
//! with success is checked by an independent reader: spirv-val, naga's WGSL front end,
//! glslangValidator for GLSL, glslang's HLSL front end for HLSL; MSL must hold no placeholder
//! binding (no Metal compiler runs on Linux).

use std::path::PathBuf;

use halfway::back::{GlslVersion, MslVersion, ShaderModel};
use halfway::{FrontOptions, InputLanguage, Output, Source, Stage, Target};

use crate::tools;

/// `(path, stage, entry)` of every corpus shader: `*_vs.hlsl` is `VSMain`, `*_ps.hlsl` `PSMain`.
fn corpus() -> Vec<(String, Stage, &'static str)> {
    let mut paths: Vec<PathBuf> = ["tests/hlsl", "tests/hlsl/legalise"]
        .iter()
        .flat_map(|dir| std::fs::read_dir(dir).unwrap())
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "hlsl"))
        .collect();
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let name = p.to_str().unwrap().to_owned();
            if name.ends_with("_vs.hlsl") {
                (name, Stage::Vertex, "VSMain")
            } else {
                assert!(name.ends_with("_ps.hlsl"), "{name}: name it *_vs or *_ps");
                (name, Stage::Fragment, "PSMain")
            }
        })
        .collect()
}

fn options(stage: Stage, entry: &str) -> FrontOptions {
    FrontOptions::new().stage(stage).entry(entry)
}

/// HLSL naga writes that glslang's HLSL front end does not read, listed in the README.
/// Checked to still fail, so that this list stays true.
const HLSL_GLSLANG_CANNOT_READ: [&str; 2] = [
    // A local array zero-initialised as `(float[4])0`, which DXC accepts.
    "tests/hlsl/loops_ps.hlsl",
    // A nested array initialised from arrays (`float ret[2][3] = { arg0, arg1 };`, which
    // DXC accepts).
    "tests/hlsl/legalise/multidim_array_ps.hlsl",
];

/// GLSL 4.50 naga writes that glslangValidator rejects, with its reason: naga's GLSL writer
/// gaps and GL limits, listed in the README. Checked to still fail, so that the list stays true.
const GLSL_GLSLANG_REJECTS: [&str; 1] = [
    // "sampler binding not less than gl_MaxCombinedTextureImageUnits" for its
    // `image1DArray` at unit 160 (halfway's HLSL `u` registers start at binding 160).
    "tests/hlsl/legalise/texture_1d_ps.hlsl",
];

/// Checks one output with its independent reader; panics with the reader's report.
fn check(name: &str, target: Target, output: &Output, stage: Stage, entry: &str) {
    match (target, output) {
        (Target::SpirV, Output::SpirV(words)) => tools::spirv_val(words),
        (Target::Wgsl, Output::Text(text)) => tools::wgsl_roundtrip(text),
        (Target::Glsl(_), Output::Text(text)) => {
            let accepted = tools::glslang_validator_accepts(text, stage);
            if GLSL_GLSLANG_REJECTS.contains(&name) {
                assert!(
                    accepted.is_err(),
                    "{name}: glslang reads it now; update the list"
                );
            } else {
                accepted.unwrap_or_else(|r| panic!("{name}: {r}"));
            }
        }
        (Target::Msl(_), Output::Text(text)) => tools::assert_no_placeholder_bindings(name, text),
        (Target::Hlsl(_), Output::Text(text)) => {
            tools::assert_no_placeholder_bindings(name, text);
            let dir = tempfile::tempdir().unwrap();
            let out = dir.path().join("out.hlsl");
            std::fs::write(&out, text).unwrap();
            let read = tools::glslang_validator_hlsl(out.to_str().unwrap(), stage, entry, true);
            if HLSL_GLSLANG_CANNOT_READ.contains(&name) {
                assert!(
                    read.is_err(),
                    "{name}: glslang reads it now; update the list"
                );
            } else {
                read.unwrap_or_else(|r| {
                    panic!("{name}: glslang rejects the HLSL output: {r}\n{text}")
                });
            }
        }
        _ => panic!("{name}: {target:?} wrote the wrong kind of output"),
    }
}

#[test]
fn every_hlsl_output_halfway_writes_is_valid_and_legalisation_makes_the_difference() {
    let targets = [
        Target::SpirV,
        Target::Wgsl,
        Target::Msl(MslVersion::DEFAULT),
        Target::Glsl(GlslVersion::Desktop450),
        Target::Hlsl(ShaderModel::DEFAULT),
    ];
    let mut baseline_wgsl = Vec::new();
    let mut halfway_wgsl = Vec::new();
    let corpus = corpus();
    for (path, stage, entry) in &corpus {
        let source = Source::new(path.as_str(), std::fs::read(path).unwrap());
        let parsed = halfway::parse(&source, &options(*stage, entry))
            .unwrap_or_else(|d| panic!("{path}: {d}"));
        for target in targets {
            match halfway::write(&parsed, target) {
                Ok(output) => {
                    check(path, target, &output, *stage, entry);
                    if target == Target::Wgsl {
                        halfway_wgsl.push(path.clone());
                    }
                }
                // A refusal is allowed (a construct the target lacks); a crash or a file
                // nobody can read is not.
                Err(d) => assert!(
                    !d.to_string().contains("internal error"),
                    "{path} {target:?}: {d}"
                ),
            }
        }
        // The baseline: glslang without legalisation, then naga on its SPIR-V.
        let spv = tools::glslang_validator_hlsl(path, *stage, entry, false)
            .unwrap_or_else(|r| panic!("{path}: glslangValidator -Od: {r}"));
        let from_spv = halfway::parse(
            &Source::new("baseline.spv", spv),
            &FrontOptions::new()
                .language(InputLanguage::SpirV)
                .stage(*stage),
        );
        if let Ok(wgsl) = from_spv.map(|p| halfway::write(&p, Target::Wgsl)) {
            if wgsl.is_ok() {
                baseline_wgsl.push(path.clone());
            }
        }
    }
    eprintln!(
        "valid WGSL: halfway {}/{}, glslangValidator -Od + naga {}/{}",
        halfway_wgsl.len(),
        corpus.len(),
        baseline_wgsl.len(),
        corpus.len()
    );
    // What the README's table says: every shader but the one WGSL cannot express (1D depth
    // and 1D-array storage textures) gives valid WGSL; without legalisation four more fail.
    let unwritable = ["tests/hlsl/legalise/texture_1d_ps.hlsl"];
    let expected: Vec<&String> = corpus
        .iter()
        .map(|(p, _, _)| p)
        .filter(|p| !unwritable.contains(&p.as_str()))
        .collect();
    assert_eq!(halfway_wgsl.iter().collect::<Vec<_>>(), expected);
    for needs_legalising in [
        "do_loop_return_ps",
        "opaque_local_ps",
        "opaque_params_ps",
        "opaque_struct_ps",
    ] {
        let path = format!("tests/hlsl/legalise/{needs_legalising}.hlsl");
        assert!(
            !baseline_wgsl.contains(&path),
            "{path} translates without legalisation: it tests nothing"
        );
        assert!(halfway_wgsl.contains(&path), "{path}");
    }
}

#[test]
fn hlsl_in_a_frag_file_is_read_with_lang_hlsl() {
    let text = std::fs::read("tests/hlsl/texture_ps.hlsl").unwrap();
    let source = Source::new("texture.frag", text);
    // By its extension a `.frag` is GLSL, and glslang's GLSL reading fails.
    assert!(halfway::parse(&source, &options(Stage::Fragment, "PSMain")).is_err());
    let parsed = halfway::parse(
        &source,
        &options(Stage::Fragment, "PSMain").language(InputLanguage::Hlsl),
    )
    .unwrap_or_else(|d| panic!("{d}"));
    assert_eq!(parsed.language, halfway::Language::Hlsl);
    assert_eq!(parsed.entry.as_deref(), Some("PSMain"));
}

#[test]
fn a_texture_wgsl_lacks_is_refused_by_name() {
    let path = "tests/hlsl/legalise/texture_1d_ps.hlsl";
    let source = Source::new(path, std::fs::read(path).unwrap());
    let parsed = halfway::parse(&source, &options(Stage::Fragment, "PSMain")).unwrap();
    let error = halfway::write(&parsed, Target::Wgsl).unwrap_err();
    let text = error.to_string();
    assert!(
        text.contains("1D depth texture") && text.contains("`shadow`"),
        "{text}"
    );
    // Declarations read from SPIR-V have no line; the first use of the texture has one.
    let source = std::fs::read_to_string(path).unwrap();
    assert_eq!(error.0[0].line_col(&source), Some((11, 5)), "{text}");
}

/// naga's HLSL writer indexes a `RWTexture1DArray` store with `int3(x, layer)`, two values for
/// three components, which glslang (and any HLSL compiler) rejects: refused at the store for
/// HLSL output, while the other targets write it and the loads stay.
#[test]
fn a_store_to_a_1d_array_storage_texture_is_refused_for_hlsl_only() {
    let path = "tests/hlsl/legalise/texture_1d_ps.hlsl";
    let source = Source::new(path, std::fs::read(path).unwrap());
    let parsed = halfway::parse(&source, &options(Stage::Fragment, "PSMain")).unwrap();
    let error = halfway::write(&parsed, Target::Hlsl(ShaderModel::DEFAULT)).unwrap_err();
    let text = std::fs::read_to_string(path).unwrap();
    assert!(
        error.first_message().contains("`RWTexture1DArray`"),
        "{error}"
    );
    assert_eq!(error.0[0].line_col(&text), Some((13, 5)), "{error}");
    let output = halfway::write(&parsed, Target::SpirV).unwrap();
    check(path, Target::SpirV, &output, Stage::Fragment, "PSMain");
}
