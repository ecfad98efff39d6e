//! `halfway::build`, the build-script room: globbing and pairing, the outputs and the
//! generated module, the uniform structs' layout against std140, cargo's error lines.
//! (`tests/consumer/` compiles the generated module in a real crate; CI builds it.)

use std::path::{Path, PathBuf};

use halfway::build::{layout, Shaders};
use halfway::{FrontOptions, Source, Target};
use heck::ToUpperCamelCase;

use crate::tools;

/// A package folder holding `files` (path relative to it, text).
fn package(files: &[(&str, &str)]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for (path, text) in files {
        let path = dir.path().join(path);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }
    dir
}

fn canonical(name: &str) -> (String, &'static str) {
    let c = halfway::shaders::find(name).unwrap();
    (format!("shaders/{name}"), c.text)
}

fn canonical_package() -> tempfile::TempDir {
    let files: Vec<(String, &str)> = [
        "blinn_phong.vert",
        "blinn_phong.frag",
        "blinn_phong_gouraud.vert",
        "blinn_phong_gouraud.frag",
    ]
    .iter()
    .map(|n| canonical(n))
    .collect();
    let refs: Vec<(&str, &str)> = files.iter().map(|(p, t)| (p.as_str(), *t)).collect();
    package(&refs)
}

fn out_dir(package: &Path) -> PathBuf {
    let out = package.join("out");
    std::fs::create_dir_all(&out).unwrap();
    out
}

/// The words of the first `pub const SPIRV: &[u32] = &[...]` after `after` in the module.
fn spirv_literal(module: &str, after: &str) -> Vec<u32> {
    let start = module.find(after).unwrap_or_else(|| panic!("no `{after}`"));
    let rest = &module[start..];
    let open = rest.find("pub const SPIRV: &[u32] = &[").unwrap();
    let body = &rest[open + "pub const SPIRV: &[u32] = &[".len()..];
    let body = &body[..body.find("];").unwrap()];
    body.split(',')
        .map(str::trim)
        .filter(|w| !w.is_empty())
        .map(|w| u32::from_str_radix(w.trim_start_matches("0x"), 16).unwrap())
        .collect()
}

#[test]
fn canonical_pairs_compile_to_every_target_and_every_output_is_valid() {
    let dir = canonical_package();
    let out = out_dir(dir.path());
    let compiled = Shaders::new()
        .glob("shaders/*.vert")
        .glob("shaders/*.frag")
        .targets(Target::ALL)
        .compile_into(dir.path(), &out)
        .unwrap_or_else(|f| panic!("{f}"));
    // 2 pairs × 2 stages × 6 targets.
    assert_eq!(compiled.outputs.len(), 24);
    for path in &compiled.outputs {
        let bytes = std::fs::read(path).unwrap();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let stage = if name.contains(".vert.") {
            halfway::Stage::Vertex
        } else {
            halfway::Stage::Fragment
        };
        let (target, output) = match path.extension().unwrap().to_str().unwrap() {
            "spv" => (Target::SpirV, halfway::Output::SpirV(words(&bytes))),
            ext => {
                let target = *Target::ALL
                    .iter()
                    .find(|t| t.extension() == ext)
                    .unwrap_or_else(|| panic!("unexpected output {name}"));
                let text = String::from_utf8(bytes).unwrap();
                (target, halfway::Output::Text(text))
            }
        };
        tools::read_back(&name, target, &output, stage, "main");
    }
    // The module's SPIR-V is what the translator writes for the pair, lowered together.
    let module = std::fs::read_to_string(&compiled.module).unwrap();
    let read = |n: &str| {
        let (path, text) = canonical(n);
        Source::new(path, text)
    };
    let (v, f) = halfway::parse_pair(
        &read("blinn_phong.vert"),
        &read("blinn_phong.frag"),
        &FrontOptions::new(),
    )
    .unwrap();
    let write = |p: &halfway::Parsed| match halfway::write(p, Target::SpirV).unwrap() {
        halfway::Output::SpirV(w) => w,
        halfway::Output::Text(_) => unreachable!(),
    };
    let pair = &module[module
        .find("pub mod blinn_phong {")
        .expect("no blinn_phong module")..];
    assert_eq!(spirv_literal(pair, "pub mod vert {"), write(&v));
    assert_eq!(spirv_literal(pair, "pub mod frag {"), write(&f));
    assert!(module.contains("pub mod blinn_phong_gouraud {"));
    assert!(
        module.contains("ESSL100"),
        "the module names the GLSL ES 1.00 outputs"
    );
    assert!(module.contains("pub const INPUT_POSITION: u32 = 0;"));
}

fn words(bytes: &[u8]) -> Vec<u32> {
    bytes
        .chunks(4)
        .map(|c| u32::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

#[test]
fn uniform_struct_asserts_every_offset_of_the_interface_map() {
    let dir = canonical_package();
    let out = out_dir(dir.path());
    let compiled = Shaders::new()
        .glob("shaders/blinn_phong.*")
        .compile_into(dir.path(), &out)
        .unwrap_or_else(|f| panic!("{f}"));
    let module = std::fs::read_to_string(&compiled.module).unwrap();
    let (path, text) = canonical("blinn_phong.frag");
    let (_, vpath_text) = canonical("blinn_phong.vert");
    let (_, f) = halfway::parse_pair(
        &Source::new("shaders/blinn_phong.vert", vpath_text),
        &Source::new(path, text),
        &FrontOptions::new(),
    )
    .unwrap();
    let block = &f.interface().uniform_blocks[0];
    assert!(block.members.len() >= 10);
    let name = block.name.to_upper_camel_case();
    for m in &block.members {
        let line = format!(
            "offset_of!({name}, {}) == {});",
            layout::field_name(&m.name),
            m.offset
        );
        assert!(module.contains(&line), "no `{line}` in\n{module}");
    }
    let size = format!("size_of::<{name}>() == {});", block.size);
    assert!(module.contains(&size), "no `{size}`");
}

/// std140 (OpenGL 4.5 §7.6.2.2): a float at 0; a vec3 aligns to 16; a mat3 is three
/// vec4-aligned columns; a float array's elements are 16 bytes apart; a vec2 aligns to 8;
/// the block rounds up to 16.
#[test]
fn uniform_struct_fields_follow_std140() {
    let frag = "precision mediump float;\n\
        uniform float a;\nuniform vec3 b;\nuniform mat3 m;\nuniform float arr[3];\nuniform vec2 c;\n\
        void main() { gl_FragColor = vec4(a + b.x + m[0].x + arr[2] + c.y); }\n";
    let parsed = halfway::parse(&Source::new("u.frag", frag), &FrontOptions::new()).unwrap();
    let block = &parsed.interface().uniform_blocks[0];
    let laid = layout::layout(block).unwrap();
    let members: Vec<(String, String, u32)> = laid
        .fields
        .iter()
        .filter_map(|f| match f {
            layout::Field::Member {
                name, ty, offset, ..
            } => Some((name.clone(), ty.clone(), *offset)),
            layout::Field::Padding { .. } => None,
        })
        .collect();
    let expect = |name: &str, ty: &str, offset: u32| (name.to_owned(), ty.to_owned(), offset);
    assert_eq!(
        members,
        vec![
            expect("a", "f32", 0),
            expect("b", "[f32; 3]", 16),
            expect("m", "[[f32; 4]; 3]", 32),
            expect("arr", "[[f32; 4]; 3]", 80),
            expect("c", "[f32; 2]", 128),
        ]
    );
    let pads: Vec<(u32, u32)> = laid
        .fields
        .iter()
        .filter_map(|f| match f {
            layout::Field::Padding { offset, len } => Some((*offset, *len)),
            layout::Field::Member { .. } => None,
        })
        .collect();
    // After a (4 bytes), after b (12), after c (to the block's 144).
    assert_eq!(pads, vec![(4, 12), (28, 4), (136, 8)]);
    assert_eq!(laid.size, 144);
}

#[test]
fn field_names_are_snake_case_and_avoid_keywords() {
    assert_eq!(layout::field_name("lightPos"), "light_pos");
    assert_eq!(layout::field_name("light.position"), "light_position");
    assert_eq!(layout::field_name("type"), "type_");
    assert_eq!(layout::field_name("match"), "match_");
}

const BAD_FRAG: &str =
    "precision mediump float;\nvoid main() {\n    gl_FragColor = vec4(undefinedThing);\n}\n";
const BAD_VERT: &str = "attribute vec3 p;\nvoid main() {\n    gl_Position = vec4(p, 1.0) +;\n}\n";

#[test]
fn every_error_of_every_file_is_reported_with_its_location_and_nothing_is_written() {
    let dir = package(&[
        ("shaders/a.frag", BAD_FRAG),
        ("shaders/b.vert", BAD_VERT),
        (
            "shaders/ok.frag",
            "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n",
        ),
    ]);
    let out = out_dir(dir.path());
    let failed = Shaders::new()
        .glob("shaders/*.frag")
        .glob("shaders/*.vert")
        .compile_into(dir.path(), &out)
        .expect_err("two broken shaders compiled");
    let a = failed
        .errors
        .iter()
        .find(|e| e.starts_with("shaders/a.frag:3:"))
        .unwrap_or_else(|| panic!("no located error for a.frag in {:#?}", failed.errors));
    assert!(a.contains("undefinedThing"), "{a}");
    assert!(a.contains('│'), "no excerpt in {a}");
    assert!(
        failed
            .errors
            .iter()
            .any(|e| e.starts_with("shaders/b.vert:3:")),
        "no located error for b.vert in {:#?}",
        failed.errors
    );
    // cargo's protocol: every line an instruction of its own.
    let lines = failed.cargo_errors();
    assert!(lines.lines().all(|l| l.starts_with("cargo::error=")));
    assert!(lines.contains("cargo::error=shaders/a.frag:3:"));
    assert!(lines.contains("cargo::error=shaders/b.vert:3:"));
    assert_eq!(
        std::fs::read_dir(&out).unwrap().count(),
        0,
        "something was written"
    );
}

#[test]
fn the_watch_list_has_every_source_read_and_each_glob_folder() {
    let dir = canonical_package();
    let out = out_dir(dir.path());
    let compiled = Shaders::new()
        .glob("shaders/*.frag")
        .glob("shaders/blinn_phong.vert")
        .compile_into(dir.path(), &out)
        .unwrap_or_else(|f| panic!("{f}"));
    let mut expected: Vec<PathBuf> = [
        "shaders",
        "shaders/blinn_phong.frag",
        "shaders/blinn_phong.vert",
        "shaders/blinn_phong_gouraud.frag",
    ]
    .iter()
    .map(|p| dir.path().join(p))
    .collect();
    expected.sort();
    assert_eq!(compiled.watch, expected);
}

#[test]
fn a_pattern_that_matches_nothing_is_an_error() {
    let dir = canonical_package();
    let out = out_dir(dir.path());
    let failed = Shaders::new()
        .glob("shaders/*.frag")
        .glob("shader/*.vert")
        .compile_into(dir.path(), &out)
        .expect_err("a pattern without files passed");
    assert_eq!(failed.errors.len(), 1, "{:#?}", failed.errors);
    assert!(failed.errors[0].contains("`shader/*.vert` matches no file"));
}

#[test]
fn an_unpaired_stage_compiles_alone() {
    let (path, text) = canonical("blinn_phong_gouraud.frag");
    let dir = package(&[(&path, text)]);
    let out = out_dir(dir.path());
    let compiled = Shaders::new()
        .glob("shaders/*.frag")
        .compile_into(dir.path(), &out)
        .unwrap_or_else(|f| panic!("{f}"));
    let module = std::fs::read_to_string(&compiled.module).unwrap();
    assert!(
        module.contains("pub mod blinn_phong_gouraud_frag {"),
        "{module}"
    );
    assert!(module.contains("pub mod frag {"));
}

#[test]
fn diagnostics_display_keeps_file_line_and_column() {
    let err = halfway::parse(
        &Source::new("shaders/a.frag", BAD_FRAG),
        &FrontOptions::new(),
    )
    .expect_err("a broken shader parsed");
    let shown = err.to_string();
    assert!(shown.starts_with("shaders/a.frag:3:"), "{shown}");
}

#[cfg(feature = "glslang")]
#[test]
fn hlsl_entry_points_compile_one_module_each() {
    let (path, text) = canonical("blinn_phong.hlsl");
    let dir = package(&[(&path, text)]);
    let out = out_dir(dir.path());
    let compiled = Shaders::new()
        .glob("shaders/*.hlsl")
        .entry_point(path.as_str(), halfway::Stage::Vertex, "VSMain")
        .entry_point(path.as_str(), halfway::Stage::Fragment, "PSMain")
        .targets([Target::SpirV])
        .compile_into(dir.path(), &out)
        .unwrap_or_else(|f| panic!("{f}"));
    assert_eq!(compiled.outputs.len(), 2);
    for path in &compiled.outputs {
        tools::spirv_val(&words(&std::fs::read(path).unwrap()));
    }
    let module = std::fs::read_to_string(&compiled.module).unwrap();
    assert!(module.contains("pub mod blinn_phong_hlsl {"));
    assert!(module.contains("pub mod vs_main {") && module.contains("pub mod ps_main {"));
}

#[test]
fn hlsl_without_an_entry_point_is_a_located_error() {
    let (path, text) = canonical("blinn_phong.hlsl");
    let dir = package(&[(&path, text)]);
    let out = out_dir(dir.path());
    let failed = Shaders::new()
        .glob("shaders/*.hlsl")
        .compile_into(dir.path(), &out)
        .expect_err("HLSL without an entry point compiled");
    assert!(
        failed.errors[0].starts_with("shaders/blinn_phong.hlsl: error:"),
        "{:#?}",
        failed.errors
    );
}

#[test]
fn two_files_that_would_share_a_rust_module_are_an_error() {
    let frag = "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n";
    let dir = package(&[("shaders/a/x.frag", frag), ("shaders/b/x.frag", frag)]);
    let out = out_dir(dir.path());
    let failed = Shaders::new()
        .glob("shaders/**/*.frag")
        .compile_into(dir.path(), &out)
        .expect_err("two `x_frag` modules were generated");
    assert!(
        failed.errors.iter().any(|e| e.contains("`x_frag`")
            && e.contains("shaders/a/x.frag")
            && e.contains("shaders/b/x.frag")),
        "{:#?}",
        failed.errors
    );
    assert_eq!(
        std::fs::read_dir(&out).unwrap().count(),
        0,
        "something was written"
    );
}

#[test]
fn an_absolute_pattern_is_read_as_it_is() {
    let dir = canonical_package();
    let out = out_dir(dir.path());
    let pattern = format!("{}/shaders/blinn_phong.*", dir.path().display());
    let compiled = Shaders::new()
        .glob(pattern)
        .compile_into(Path::new("/nonexistent"), &out)
        .unwrap_or_else(|f| panic!("{f}"));
    assert_eq!(compiled.outputs.len(), 2);
}

/// The canonical pair through the translator itself, as the variant `defines` writes it, then
/// specialised.
fn translated_pair(
    defines: &[(String, String)],
    spec: &halfway::Specialization,
) -> (Vec<u32>, Vec<u32>) {
    let (vp, vt) = canonical("blinn_phong.vert");
    let (fp, ft) = canonical("blinn_phong.frag");
    let (vs, fs, defines) =
        halfway::shaders::pair_with_defines(&Source::new(vp, vt), &Source::new(fp, ft), defines)
            .unwrap();
    let (v, f) = halfway::parse_pair(&vs, &fs, &FrontOptions::new().defines(&defines)).unwrap();
    let (v, f) = if spec.constants.is_empty() {
        (v, f)
    } else {
        halfway::specialize_pair(&v, &f, spec).unwrap()
    };
    let words = |p: &halfway::Parsed| match halfway::write(p, Target::SpirV).unwrap() {
        halfway::Output::SpirV(w) => w,
        halfway::Output::Text(_) => unreachable!(),
    };
    (words(&v), words(&f))
}

/// The generated module's SPIR-V of the canonical pair's stages.
fn built_pair(module: &str) -> (Vec<u32>, Vec<u32>) {
    (
        spirv_literal(module, "/// `shaders/blinn_phong.vert`."),
        spirv_literal(module, "/// `shaders/blinn_phong.frag`."),
    )
}

fn compile_pair(dir: &Path, shaders: Shaders) -> Result<String, halfway::build::Failed> {
    let out = out_dir(dir);
    let compiled = shaders
        .glob("shaders/blinn_phong.*")
        .compile_into(dir, &out)?;
    Ok(std::fs::read_to_string(compiled.module).unwrap())
}

#[cfg(feature = "build-scene")]
fn constant(name: &str, value: &[f64]) -> halfway::specialize::Constant {
    halfway::specialize::Constant {
        name: name.into(),
        value: value
            .iter()
            .copied()
            .map(halfway::value::Scalar::Float)
            .collect(),
        origin: None,
    }
}

#[test]
fn a_variant_compiles_the_canonical_pair_with_its_defines() {
    let dir = canonical_package();
    let name = "squaring+gamma_sqrt";
    let module =
        compile_pair(dir.path(), Shaders::new().variant(name)).unwrap_or_else(|f| panic!("{f}"));
    // shininess 16 = 2^4: four squarings (shaders/blinn_phong.frag's header; the render
    // scene's default too).
    let defines = vec![
        ("HALFWAY_SPEC_SQUARINGS".to_owned(), "4".to_owned()),
        ("HALFWAY_GAMMA_SQRT".to_owned(), "1".to_owned()),
    ];
    let none = halfway::Specialization::default();
    let expected = translated_pair(&defines, &none);
    assert_eq!(built_pair(&module), expected);
    tools::spirv_val(&expected.1);
    assert_ne!(
        expected.1,
        translated_pair(&[], &none).1,
        "the defines changed nothing"
    );
}

#[cfg(feature = "build-scene")]
#[test]
fn a_variants_squarings_follow_the_scenes_shininess() {
    let dir = canonical_package();
    std::fs::write(
        dir.path().join("scene.toml"),
        "[constants]\nshininess = 64.0\n",
    )
    .unwrap();
    let module = compile_pair(
        dir.path(),
        Shaders::new().variant("squaring").scene("scene.toml"),
    )
    .unwrap_or_else(|f| panic!("{f}"));
    let defines = vec![("HALFWAY_SPEC_SQUARINGS".to_owned(), "6".to_owned())];
    let spec = halfway::Specialization {
        constants: vec![constant("shininess", &[64.0])],
    };
    let built = built_pair(&module);
    assert_eq!(built, translated_pair(&defines, &spec));
    tools::spirv_val(&built.1);

    // 20 is no power of two: repeated squaring cannot reach it.
    std::fs::write(
        dir.path().join("scene.toml"),
        "[constants]\nshininess = 20.0\n",
    )
    .unwrap();
    let failed = compile_pair(
        dir.path(),
        Shaders::new().variant("squaring").scene("scene.toml"),
    )
    .expect_err("squaring to the power 20 compiled");
    assert!(
        failed.errors[0].contains("`squaring`"),
        "{:#?}",
        failed.errors
    );
}

#[test]
fn variant_choices_the_host_makes_are_refused_and_nothing_is_written() {
    for name in [
        "phong",
        "phong_fit",
        "gouraud",
        "fine",
        "coarse",
        "exp2+phong",
    ] {
        let dir = canonical_package();
        let failed = compile_pair(dir.path(), Shaders::new().variant(name))
            .expect_err(&format!("variant `{name}` compiled"));
        assert_eq!(failed.errors.len(), 1, "{:#?}", failed.errors);
        assert!(
            failed.errors[0].starts_with(&format!("error: variant `{name}`: a build script")),
            "{}",
            failed.errors[0]
        );
        assert_eq!(
            std::fs::read_dir(dir.path().join("out")).unwrap().count(),
            0
        );
    }
}

#[test]
fn an_unknown_variant_is_an_error_that_lists_the_choices() {
    let dir = canonical_package();
    let failed = compile_pair(dir.path(), Shaders::new().variant("squaring+shiny"))
        .expect_err("an unknown variant compiled");
    assert!(
        failed.errors[0].contains("unknown variant `shiny`"),
        "{}",
        failed.errors[0]
    );
    assert!(failed.errors[0].contains("schlick"), "{}", failed.errors[0]);
}

#[cfg(feature = "build-scene")]
#[test]
fn a_scene_folds_its_constants_out_of_the_shaders_and_the_uniform_struct() {
    let dir = canonical_package();
    std::fs::write(
        dir.path().join("scene.toml"),
        "[constants]\nshininess = 16.0\nmode = 0\nlightPos = [1.0, 2.0, 3.0]\n",
    )
    .unwrap();
    let out = out_dir(dir.path());
    let compiled = Shaders::new()
        .glob("shaders/*.vert")
        .glob("shaders/*.frag")
        .scene("scene.toml")
        .compile_into(dir.path(), &out)
        .unwrap_or_else(|f| panic!("{f}"));
    assert!(compiled.watch.contains(&dir.path().join("scene.toml")));
    let module = std::fs::read_to_string(&compiled.module).unwrap();
    let spec = halfway::Specialization {
        constants: vec![
            constant("shininess", &[16.0]),
            constant("mode", &[0.0]),
            constant("lightPos", &[1.0, 2.0, 3.0]),
        ],
    };
    let built = built_pair(&module);
    assert_eq!(built, translated_pair(&[], &spec));
    tools::spirv_val(&built.0);
    tools::spirv_val(&built.1);
    // The pair's struct: folded members gone, the others kept (at the shrunk map's offsets,
    // which `uniform_struct_asserts_every_offset_of_the_interface_map` checks in general).
    let pair_struct = &module[module.find("pub mod blinn_phong {").unwrap()..];
    let pair_struct = &pair_struct[..pair_struct.find("pub mod vert").unwrap()];
    for gone in ["pub shininess:", "pub mode:", "pub light_pos:"] {
        assert!(
            !pair_struct.contains(gone),
            "`{gone}` stayed in\n{pair_struct}"
        );
    }
    assert!(pair_struct.contains("pub light_power:"), "{pair_struct}");
}

#[cfg(feature = "build-scene")]
#[test]
fn scene_errors_are_located_in_the_scene_file_and_nothing_is_written() {
    let cases = [
        // A name no shader has.
        (
            "[constants]\nshininess = 16.0\nnoSuchThing = 1.0\n",
            "scene.toml:3:15:",
            "noSuchThing",
        ),
        // Three components wanted.
        (
            "[constants]\nlightPos = 1.0\n",
            "scene.toml:2:12:",
            "3 components",
        ),
        // Not a number.
        (
            "[constants]\nshininess = \"high\"\n",
            "scene.toml:2:13:",
            "must be a number",
        ),
        // A render scene's field, which a build script cannot map to uniforms.
        ("[light]\npower = 3.0\n", "scene.toml:1:", "[constants]"),
        // Not TOML.
        ("[constants\n", "scene.toml:1:", "invalid scene"),
    ];
    for (text, at, says) in cases {
        let dir = canonical_package();
        std::fs::write(dir.path().join("scene.toml"), text).unwrap();
        let failed = compile_pair(dir.path(), Shaders::new().scene("scene.toml"))
            .expect_err(&format!("the scene {text:?} compiled"));
        assert_eq!(failed.errors.len(), 1, "{:#?}", failed.errors);
        let error = &failed.errors[0];
        assert!(error.starts_with(at), "{text:?}: not at {at}: {error}");
        assert!(error.contains(says), "{text:?}: {error}");
        assert!(error.contains('│'), "no excerpt in {error}");
        assert!(failed.watch.contains(&dir.path().join("scene.toml")));
        assert_eq!(
            std::fs::read_dir(dir.path().join("out")).unwrap().count(),
            0
        );
    }
}

#[cfg(not(feature = "build-scene"))]
#[test]
fn a_scene_without_the_build_scene_feature_says_how_to_enable_it() {
    let dir = canonical_package();
    std::fs::write(
        dir.path().join("scene.toml"),
        "[constants]\nshininess = 16.0\n",
    )
    .unwrap();
    let failed = compile_pair(dir.path(), Shaders::new().scene("scene.toml"))
        .expect_err("a scene compiled without a TOML parser");
    assert_eq!(failed.errors.len(), 1, "{:#?}", failed.errors);
    assert!(
        failed.errors[0].starts_with("scene.toml: error:")
            && failed.errors[0].contains(r#"features = ["build-scene"]"#),
        "{}",
        failed.errors[0]
    );
    assert!(failed.watch.contains(&dir.path().join("scene.toml")));
}

#[test]
fn a_tuning_report_compiles_its_winner_and_refuses_another_budget() {
    let dir = canonical_package();
    let report = |budget: u32, winner: &str| {
        format!("{{\"budget_lsb\": {budget}, \"winner\": \"{winner}\", \"tried\": []}}")
    };
    std::fs::write(
        dir.path().join("tune.json"),
        report(1, "squaring+gamma_fit"),
    )
    .unwrap();
    let module = compile_pair(dir.path(), Shaders::new().tune("tune.json", 1))
        .unwrap_or_else(|f| panic!("{f}"));
    // The winner's forms, as `.variant("squaring+gamma_fit")` compiles them.
    let defines = vec![
        ("HALFWAY_SPEC_SQUARINGS".to_owned(), "4".to_owned()),
        ("HALFWAY_GAMMA_FIT".to_owned(), "1".to_owned()),
    ];
    let expected = translated_pair(&defines, &halfway::Specialization::default());
    assert_eq!(built_pair(&module), expected);
    tools::spirv_val(&expected.1);

    // A report for another budget, a specialised winner without its scene, and a call beside
    // `variant` are errors, and the report stays watched so that a new one is seen.
    for (text, budget, extra, expected) in [
        (
            report(4, "squaring"),
            1,
            None,
            "tuned for a budget of 4 LSB",
        ),
        (report(0, "specialized"), 0, None, "add `.scene(...)`"),
        (report(1, "squaring"), 1, Some("exp2"), "keep one"),
        (
            "{\"winner\": 3}".to_owned(),
            1,
            None,
            "not a `halfway tune` report",
        ),
    ] {
        std::fs::write(dir.path().join("tune.json"), text).unwrap();
        let mut shaders = Shaders::new().tune("tune.json", budget);
        if let Some(v) = extra {
            shaders = shaders.variant(v);
        }
        let failed = compile_pair(dir.path(), shaders).expect_err(expected);
        assert!(failed.errors[0].contains(expected), "{:#?}", failed.errors);
        assert!(
            failed.watch.iter().any(|p| p.ends_with("tune.json")),
            "the report is watched: {:?}",
            failed.watch
        );
    }
}
