//! The variants' source half: the forms of `shaders/variants/` written into the canonical
//! text (`halfway::shaders::Canonical::with_defines`). Each variant's text is pinned by a
//! snapshot, both programs that light side by side, and the two must light with the same
//! lines in every variant: the Gouraud vertex shader is the fragment shader's lighting, per
//! vertex.

use halfway::shaders::{self, Canonical};
use halfway::variant::Variant;
use halfway::{FrontOptions, Source};

/// Every source form alone, the combinations where the forms of two axes meet (the guards
/// of `stable` and `fp16_safe` read the specular form), and a few that `--variants all`
/// measures. The host's choices (`phong`, `gouraud`, the tessellations) and the passes write
/// no text of their own.
const VARIANTS: &[&str] = &[
    "exp2",
    "schlick",
    "squaring",
    "powi",
    "rsqrt",
    "no_renorm",
    "gamma_sqrt",
    "gamma_fit",
    "srgb",
    "stable",
    "fp16_safe",
    "stable+exp2",
    "fp16_safe+exp2",
    "fp16_safe+schlick",
    "fp16_safe+squaring",
    "squaring+no_renorm+gamma_sqrt",
];

/// The canonical shininess (the shaders' header): `squaring` takes 4 squarings.
const SHININESS: f64 = 16.0;

fn defines(name: &str) -> Vec<(String, String)> {
    let variant = Variant::parse(name).unwrap_or_else(|e| panic!("{name}: {e}"));
    variant.defines(variant.exponent(SHININESS)).unwrap()
}

fn shader(name: &str) -> &'static Canonical {
    shaders::find(name).unwrap()
}

/// `shader`'s text as `defines` write it, with the defines left for the preprocessor.
fn written(shader: &Canonical, defines: &[(String, String)]) -> (String, Vec<(String, String)>) {
    let (source, rest) = shader
        .with_defines(defines)
        .unwrap_or_else(|d| panic!("{}: {}", shader.name, d.message));
    (source.text().unwrap().to_owned(), rest)
}

/// The lines of `main` from the light vector to the linear colour: what both programs that
/// light share (the normal before it and the gamma-encoded output after it are the stage's).
fn lighting(text: &str) -> Vec<&str> {
    let lines: Vec<&str> = text.lines().collect();
    let start = lines
        .iter()
        .position(|l| l.trim() == "vec3 lightDir = lightPos - vertPos;")
        .expect("the light vector");
    let end = lines
        .iter()
        .position(|l| l.contains("(colorLinear") && !l.trim_start().starts_with("//"))
        .expect("the gamma encoding");
    lines[start..end].to_vec()
}

#[test]
fn with_no_form_chosen_a_canonical_shader_is_its_file() {
    let other = [("MY_DEFINE".to_owned(), "2".to_owned())];
    for c in shaders::ALL {
        for defines in [&[][..], &other[..]] {
            let (text, rest) = written(c, defines);
            assert_eq!(text, c.text, "{}", c.name);
            assert_eq!(rest, defines, "{}: the other defines go on", c.name);
        }
    }
}

#[test]
fn every_variants_text_matches_its_snapshot() {
    for name in VARIANTS {
        let defines = defines(name);
        let mut text = String::new();
        for file in shaders::LIGHTING {
            let (written, rest) = written(shader(file), &defines);
            assert!(rest.is_empty(), "{name}: the text says its defines");
            assert_ne!(
                written,
                shader(file).text,
                "{name} wrote nothing into {file}"
            );
            text += &format!("==== shaders/{file} ({name})\n{written}");
        }
        insta::assert_snapshot!(format!("variant_{}", name.replace('+', "_")), text);
    }
    // The benchmark's floor: the per-fragment program writing a constant colour.
    let (floor, _) = written(
        shader("blinn_phong.frag"),
        &halfway::variant::floor_defines(),
    );
    insta::assert_snapshot!("variant_floor", floor);
}

#[test]
fn the_gouraud_vertex_shader_lights_with_the_fragment_shaders_lines() {
    let canonical = [
        lighting(shader("blinn_phong.frag").text),
        lighting(shader("blinn_phong_gouraud.vert").text),
    ];
    assert_eq!(canonical[0], canonical[1]);
    for name in VARIANTS {
        let defines = defines(name);
        let (frag, _) = written(shader("blinn_phong.frag"), &defines);
        let (vert, _) = written(shader("blinn_phong_gouraud.vert"), &defines);
        assert_eq!(lighting(&frag), lighting(&vert), "{name}");
    }
}

#[test]
fn a_variants_main_calls_normalize_and_pow_only_through_its_forms() {
    for name in VARIANTS {
        for file in shaders::LIGHTING {
            let (text, _) = written(shader(file), &defines(name));
            let main = &text[text.find("\nvoid main() {").unwrap()..];
            for line in main.lines() {
                let code = line.split("//").next().unwrap();
                assert!(
                    !code.contains("normalize(") && !code.contains("pow("),
                    "{name}, {file}: `{line}` keeps its canonical call"
                );
            }
        }
    }
}

#[test]
fn every_form_file_is_written_by_some_variant_and_every_form_written_is_a_file() {
    let mut texts = String::new();
    for name in VARIANTS {
        for file in shaders::LIGHTING {
            texts += &written(shader(file), &defines(name)).0;
        }
    }
    texts += &written(
        shader("blinn_phong.frag"),
        &halfway::variant::floor_defines(),
    )
    .0;
    let root = crate::tools::workspace_root();
    let mut on_disk = Vec::new();
    let mut folders = vec![root.join("shaders/variants")];
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                folders.push(path);
            } else {
                on_disk.push(path.strip_prefix(root).unwrap().display().to_string());
            }
        }
    }
    for path in &on_disk {
        assert!(
            texts.contains(&format!("\n// {path}\n")),
            "no variant writes {path}"
        );
    }
    for line in texts.lines() {
        if let Some(path) = line.strip_prefix("// shaders/variants/") {
            let path = format!("shaders/variants/{path}");
            assert!(on_disk.contains(&path), "{path} is written but not on disk");
        }
    }
}

/// The SPIR-V of `source` (which carries no spans: two texts that say the same compile to the
/// same words).
fn spirv(source: &Source, defines: &[(String, String)]) -> Vec<u32> {
    let parsed =
        halfway::parse(source, &FrontOptions::new().defines(defines)).unwrap_or_else(|d| {
            panic!(
                "{}: {}",
                source.name,
                d.render(source.text().unwrap(), false)
            )
        });
    match halfway::write(&parsed, halfway::Target::SpirV).unwrap() {
        halfway::Output::SpirV(words) => words,
        halfway::Output::Text(_) => unreachable!("the SPIR-V writer writes words"),
    }
}

#[test]
fn every_variant_compiles_to_other_code_than_the_canonical_shader() {
    for file in shaders::LIGHTING {
        let canonical = spirv(&shader(file).source(), &[]);
        for name in VARIANTS {
            let (source, rest) = shader(file).with_defines(&defines(name)).unwrap();
            let words = spirv(&source, &rest);
            if *name == "no_renorm" && *file == "blinn_phong_gouraud.vert" {
                // Per fragment only: the Gouraud text takes every hook at its canonical
                // form, and they compile to the canonical calls' code.
                assert_eq!(words, canonical, "{name}, {file}");
            } else {
                assert_ne!(words, canonical, "{name}, {file}");
            }
        }
    }
}

#[test]
fn forms_that_cannot_go_together_are_refused() {
    let frag = shader("blinn_phong.frag");
    let d = |pairs: &[(&str, &str)]| -> Vec<(String, String)> {
        pairs
            .iter()
            .map(|(n, v)| (n.to_string(), v.to_string()))
            .collect()
    };
    for (defines, expected) in [
        (
            d(&[("HALFWAY_SPEC_EXP2", "1"), ("HALFWAY_SPEC_SCHLICK", "1")]),
            "two forms of one axis",
        ),
        (d(&[("HALFWAY_FP16_SAFE", "1")]), "define both"),
        (
            d(&[("HALFWAY_STABLE", "1"), ("HALFWAY_NORM_RSQRT", "1")]),
            "its own zero-safe normalisation",
        ),
        (d(&[("HALFWAY_SPEC_SQUARINGS", "4\n")]), "invalid -D value"),
    ] {
        let error = frag
            .with_defines(&defines)
            .expect_err(&format!("{defines:?}"));
        assert!(error.message.contains(expected), "{}", error.message);
        assert_eq!(error.file, "shaders/blinn_phong.frag");
    }
}

#[test]
fn a_canonical_shader_is_known_by_its_file_name_and_its_text() {
    let frag = shader("blinn_phong.frag");
    let exp2 = defines("exp2");
    let copy = |name: &str, text: &str| Source::new(name, text.as_bytes().to_vec());
    let crlf = frag.text.replace('\n', "\r\n");
    for source in [
        copy("shaders/blinn_phong.frag", frag.text),
        copy("../../elsewhere/blinn_phong.frag", &crlf),
    ] {
        assert_eq!(shaders::identify(&source).map(|c| c.name), Some(frag.name));
        let (written, rest) = shaders::with_defines(&source, &exp2).unwrap();
        assert_eq!(written.name, source.name);
        assert!(written.text().unwrap().contains("exp2((s) * log2(x))"));
        assert!(rest.is_empty());
    }
    // A pair of canonical stages takes the forms' defines out; beside a user's stage, every
    // define stays (the user's text may test them, and the same `#define` twice is legal).
    let vert = shader("blinn_phong.vert");
    let (_, _, rest) = shaders::pair_with_defines(&vert.source(), &frag.source(), &exp2).unwrap();
    assert!(rest.is_empty());
    let mine = copy(
        "shaders/blinn_phong.vert",
        "void main() { gl_Position = vec4(0.0); }\n",
    );
    let (v, f, rest) = shaders::pair_with_defines(&mine, &frag.source(), &exp2).unwrap();
    assert_eq!((v.bytes, rest), (mine.bytes.clone(), exp2.clone()));
    assert!(f.text().unwrap().contains("exp2((s) * log2(x))"));
    // An edited copy, or the text under another name, is the user's own: it keeps its text
    // and every define (which its own `#if`s may test).
    let edited = frag.text.replace("shininess)", "shininess * 2.0)");
    for source in [
        copy("shaders/blinn_phong.frag", &edited),
        copy("shaders/mine.frag", frag.text),
    ] {
        assert!(shaders::identify(&source).is_none());
        let (written, rest) = shaders::with_defines(&source, &exp2).unwrap();
        assert_eq!(written.bytes, source.bytes);
        assert_eq!(rest, exp2);
    }
}

#[test]
fn a_build_scripts_error_in_a_variants_text_is_shown_in_that_text() {
    // `HALFWAY_SPEC_SQUARINGS` chooses repeated squaring; `k` is no loop bound. The error is
    // in the text the form wrote, and its excerpt must come from that text, not the file's.
    let dir = tempfile::tempdir().unwrap();
    for name in ["blinn_phong.vert", "blinn_phong.frag"] {
        let path = dir.path().join("shaders").join(name);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, shader(name).text).unwrap();
    }
    let failed = halfway::build::Shaders::new()
        .glob("shaders/blinn_phong.*")
        .define("HALFWAY_SPEC_SQUARINGS", "k")
        .compile_into(dir.path(), &dir.path().join("out"))
        .expect_err("a loop bound `k` compiled");
    let error = failed.errors.join("\n");
    assert!(error.contains("shaders/blinn_phong.frag:"), "{error}");
    assert!(error.contains("i < HALFWAY_SPEC_SQUARINGS"), "{error}");
}
