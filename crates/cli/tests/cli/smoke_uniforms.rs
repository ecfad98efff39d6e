//! A user's uniforms from a feed file (`--feed`, alias `--uniforms`) in `halfway_run::smoke`,
//! `halfway smoke` and `halfway render --vert/--frag`: the values reach the std140 block
//! through the interface map (the picture shows them), and a name the program lacks, a value
//! of the wrong length or kind is an error located in the file that says it (exit 1, nothing
//! written); a uniform with no value keeps GL's initial 0 with a note, or with `strict` is an
//! error at its declaration. These draw on lavapipe and fail without it.

use std::path::{Path, PathBuf};

use halfway_run::scene::Scene;
use halfway_run::smoke::Program;
use halfway_run::Error;

const SIZE: u32 = 32;

/// The canonical vertex stage and a fragment stage whose colour is its own uniforms only:
/// `tint * (weights[0] + weights[1] + weights[2]) * t.gain`, or black where `flip` is 1 —
/// a vec3, a float array, a struct member and an int, none of which the scene knows.
fn user_pair(dir: &Path) -> (PathBuf, PathBuf) {
    pair_with(
        dir,
        "struct Gain { float gain; };\nuniform float weights[3];\nuniform Gain t;\n",
        "(weights[0] + weights[1] + weights[2]) * t.gain",
    )
}

/// The canonical vertex stage and a fragment stage that declares `tint`, `flip` and
/// `declarations` (line 6 on), and shades `tint * scale` (black where `flip` is 1).
fn pair_with(dir: &Path, declarations: &str, scale: &str) -> (PathBuf, PathBuf) {
    let vert = dir.join("flat.vert");
    let frag = dir.join("flat.frag");
    std::fs::write(
        &vert,
        halfway::shaders::find("blinn_phong.vert").unwrap().text,
    )
    .unwrap();
    std::fs::write(
        &frag,
        format!(
            "precision mediump float;\n\
             varying vec3 normalInterp;\n\
             varying vec3 vertPos;\n\
             uniform vec3 tint;\n\
             uniform int flip;\n\
             {declarations}\
             void main() {{\n\
               vec3 c = tint * {scale};\n\
               gl_FragColor = flip == 1 ? vec4(0.0, 0.0, 0.0, 1.0) : vec4(c, 1.0);\n\
             }}\n"
        ),
    )
    .unwrap();
    (vert, frag)
}

fn scene() -> Scene {
    Scene {
        width: SIZE,
        height: SIZE,
        ..Scene::default()
    }
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

const GOOD: &str =
    "tint = [1.0, 0.5, 0.25]\nweights = [0.25, 0.25, 0.5]\nflip = 0\n[t]\ngain = 1.0\n";

/// The centre pixel (on the sphere) of a render with the uniforms file `text`.
fn centre(dir: &Path, text: &str) -> [u8; 4] {
    let (vert, frag) = user_pair(dir);
    let uniforms = write(dir, "u.toml", text);
    let rendered = Program::from_files(&vert, &frag)
        .unwrap()
        .feed(&uniforms)
        .unwrap()
        .scene(scene())
        .render()
        .unwrap_or_else(|e| panic!("{e}"));
    rendered.assert_no_validation_messages().assert_finite();
    let image = rendered.image();
    let mid = (SIZE / 2 * SIZE + SIZE / 2) as usize;
    image.pixels[mid]
}

fn near(got: [u8; 4], want: [f64; 3]) -> bool {
    got[..3]
        .iter()
        .zip(want)
        .all(|(g, w)| (*g as f64 - w * 255.0).abs() <= 1.0)
}

#[test]
fn smoke_uniforms_file_values_reach_the_picture() {
    let dir = tempfile::tempdir().unwrap();
    let got = centre(dir.path(), GOOD);
    assert!(near(got, [1.0, 0.5, 0.25]), "{got:?}");
    // Every kind of member is read: the array's sum, the struct member and the int each
    // change the colour.
    let got = centre(
        dir.path(),
        "tint = [0.0, 1.0, 0.0]\nweights = [0.1, 0.1, 0.2]\nflip = 0\n[t]\ngain = 2.0\n",
    );
    assert!(near(got, [0.0, 0.8, 0.0]), "{got:?}");
    let got = centre(dir.path(), &GOOD.replace("flip = 0", "flip = 1"));
    assert!(near(got, [0.0, 0.0, 0.0]), "{got:?}");
}

/// The error a render with the feed file `text` stops with, rendered as the CLI prints it.
fn failure(dir: &Path, text: &str) -> (halfway::Diagnostic, String) {
    failure_strict(dir, text, false)
}

/// [`failure`], with `strict` on or off.
fn failure_strict(dir: &Path, text: &str, strict: bool) -> (halfway::Diagnostic, String) {
    let (vert, frag) = user_pair(dir);
    let uniforms = write(dir, "u.toml", text);
    let err = Program::from_files(&vert, &frag)
        .unwrap()
        .feed(&uniforms)
        .and_then(|p| p.scene(scene()).strict(strict).render())
        .expect_err("the file is wrong");
    let Error::Shader(diagnostics) = err else {
        panic!("not a located error: {err}");
    };
    let d = diagnostics.0.into_iter().next().unwrap();
    let rendered = d.render(&std::fs::read_to_string(&d.file).unwrap(), false);
    (d, rendered)
}

#[test]
fn smoke_uniforms_a_mistyped_name_is_located_in_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let (d, shown) = failure(dir.path(), &GOOD.replace("weights", "wieghts"));
    assert!(d.file.ends_with("u.toml"), "{shown}");
    assert_eq!(d.line_col, Some((2, 1)), "{shown}");
    assert!(shown.contains("no uniform `wieghts`"), "{shown}");
    assert!(
        shown.contains("`weights`"),
        "the note lists the real names: {shown}"
    );
    // A struct member is named through its table.
    let (d, shown) = failure(dir.path(), &GOOD.replace("gain", "gian"));
    assert_eq!(d.line_col, Some((5, 1)), "{shown}");
    assert!(shown.contains("no uniform `t.gian`"), "{shown}");
}

#[test]
fn smoke_uniforms_a_wrong_length_or_kind_is_located_in_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let (d, shown) = failure(dir.path(), &GOOD.replace("[1.0, 0.5, 0.25]", "[1.0, 0.5]"));
    assert_eq!(d.line_col, Some((1, 1)), "{shown}");
    assert!(
        shown.contains("vec3") && shown.contains("takes 3 number(s), the file gives 2"),
        "{shown}"
    );
    let (d, shown) = failure(dir.path(), &GOOD.replace("[0.25, 0.25, 0.5]", "[0.5, 0.5]"));
    assert_eq!(d.line_col, Some((2, 1)), "{shown}");
    assert!(
        shown.contains("float[3]") && shown.contains("takes 3"),
        "{shown}"
    );
    let (d, shown) = failure(dir.path(), &GOOD.replace("flip = 0", "flip = 0.5"));
    assert_eq!(d.line_col, Some((3, 1)), "{shown}");
    assert!(
        shown.contains("int") && shown.contains("whole number"),
        "{shown}"
    );
    let (d, shown) = failure(dir.path(), &GOOD.replace("flip = 0", "flip = \"zero\""));
    assert_eq!(d.line_col, Some((3, 1)), "{shown}");
    assert!(shown.contains("no role is called `zero`"), "{shown}");
    let (d, shown) = failure(dir.path(), &GOOD.replace("flip = 0", "flip = { x = [] }"));
    assert_eq!(d.line_col, Some((3, 10)), "{shown}");
    assert!(shown.contains("expected a number"), "{shown}");
}

#[test]
fn smoke_uniforms_malformed_toml_is_located_in_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let (d, shown) = failure(dir.path(), "tint = [1.0, 0.5,\n");
    assert!(
        d.file.ends_with("u.toml") && d.line_col.is_some(),
        "{shown}"
    );
    assert!(shown.contains("invalid uniforms file"), "{shown}");
}

#[test]
fn smoke_uniforms_a_uniform_with_no_value_is_located_at_its_declaration_when_strict() {
    let dir = tempfile::tempdir().unwrap();
    let (d, shown) = failure_strict(dir.path(), &GOOD.replace("flip = 0\n", ""), true);
    assert!(d.file.ends_with("flat.frag"), "{shown}");
    assert_eq!(d.line_col, Some((5, 13)), "{shown}");
    assert!(
        shown.contains("uniform `flip` (int) has no value"),
        "{shown}"
    );
}

/// Without `strict`, a uniform the feed has no value for keeps GL's initial 0 (`flip` = 0
/// draws the tint, not black) and a note located at its declaration names it.
#[test]
fn smoke_uniforms_a_uniform_with_no_value_is_zero_with_a_note() {
    let dir = tempfile::tempdir().unwrap();
    let (vert, frag) = user_pair(dir.path());
    let with = |text: &str| {
        let uniforms = write(dir.path(), "u.toml", text);
        Program::from_files(&vert, &frag)
            .unwrap()
            .feed(&uniforms)
            .unwrap()
            .scene(scene())
            .render()
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let unset = with(&GOOD.replace("flip = 0\n", ""));
    let zero = with(GOOD);
    let centre = |r: &halfway_run::smoke::Rendered| r.image().get(SIZE / 2, SIZE / 2);
    assert_eq!(centre(&unset), centre(&zero));
    assert!(
        near(centre(&unset), [1.0, 0.5, 0.25]),
        "{:?}",
        centre(&unset)
    );
    let note = unset
        .notes()
        .iter()
        .find(|n| n.message.contains("`flip`"))
        .unwrap_or_else(|| panic!("no note names flip: {:?}", unset.notes()));
    assert_eq!(note.severity, halfway::Severity::Note);
    assert!(
        note.file.ends_with("flat.frag") && note.line_col == Some((5, 13)),
        "{note:?}"
    );
    assert!(
        zero.notes().iter().all(|n| !n.message.contains("`flip`")),
        "{:?}",
        zero.notes()
    );
}

#[test]
fn smoke_uniforms_are_outside_the_f64_reference() {
    let dir = tempfile::tempdir().unwrap();
    let uniforms = write(dir.path(), "u.toml", "shininess = 8.0\n");
    let rendered = Program::canonical(halfway_run::scene::Program::BlinnPhong)
        .feed(&uniforms)
        .unwrap()
        .scene(scene())
        .render()
        .unwrap();
    let why = rendered
        .check_matches_reference(1)
        .expect_err("the model does not know the file's values");
    assert!(why.contains("feed file"), "{why}");
}

fn halfway(args: &[&std::ffi::OsStr]) -> std::process::Output {
    crate::halfway()
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn smoke_uniforms_cli_smoke_and_render_take_the_file() {
    let dir = tempfile::tempdir().unwrap();
    // The float array of the library tests (the lowering stores its elements as `vec4`s, so
    // the WGSL that `smoke` draws on wgpu holds it), without their struct: a uniform struct
    // is lowered as an array of one whose stride (4 for `Gain`) WGSL's uniform address space
    // rejects, a gap of the WGSL path, not of the uniforms file.
    let (vert, frag) = pair_with(
        dir.path(),
        "uniform float weights[3];\n",
        "(weights[0] + weights[1] + weights[2])",
    );
    let size = write(dir.path(), "small.toml", "width = 32\nheight = 32\n");
    let text = "tint = [1.0, 0.5, 0.25]\nweights = [0.25, 0.25, 0.5]\nflip = 0\n";
    let good = write(dir.path(), "good.toml", text);
    let out = halfway(&[
        "smoke".as_ref(),
        vert.as_os_str(),
        frag.as_os_str(),
        "--scene".as_ref(),
        size.as_os_str(),
        "--uniforms".as_ref(),
        good.as_os_str(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("agree within 1 LSB"), "{stdout}");
    let png = dir.path().join("out.png");
    let render = |uniforms: &Path| {
        halfway(&[
            "render".as_ref(),
            "--vert".as_ref(),
            vert.as_os_str(),
            "--frag".as_ref(),
            frag.as_os_str(),
            "--scene".as_ref(),
            size.as_os_str(),
            "--uniforms".as_ref(),
            uniforms.as_os_str(),
            "-o".as_ref(),
            png.as_os_str(),
        ])
    };
    let out = render(&good);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let written = halfway_run::image::Image::load_png(&png).unwrap();
    let got = written.get(SIZE / 2, SIZE / 2);
    assert!(near(got, [1.0, 0.5, 0.25]), "{got:?}");
    std::fs::remove_file(&png).unwrap();

    // A mistyped name: exit 1, the file's line and column with an excerpt, nothing written.
    let bad = write(dir.path(), "bad.toml", &text.replace("tint", "tnit"));
    for out in [
        render(&bad),
        halfway(&[
            "smoke".as_ref(),
            vert.as_os_str(),
            frag.as_os_str(),
            "--uniforms".as_ref(),
            bad.as_os_str(),
        ]),
    ] {
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{stderr}");
        let located = format!(
            "{}:1:1: error: the program has no uniform `tnit`",
            bad.display()
        );
        assert!(stderr.contains(&located), "{stderr}");
        assert!(
            stderr.contains("tnit = [1.0, 0.5, 0.25]"),
            "an excerpt: {stderr}"
        );
        assert!(!png.exists(), "nothing is written on an error");
    }
}

/// The member shapes the file is held to, from the interface map's types alone (no draw):
/// a matrix takes columns × rows numbers, a bool 0/1, a uint a whole number from 0.
#[test]
fn smoke_uniforms_file_is_checked_by_the_members_type() {
    use halfway::interface::{UniformBlock, UniformMember};
    use halfway_run::values::UniformsFile;
    let member = |name: &str, ty: &str, offset: u32| UniformMember {
        name: name.into(),
        offset,
        size: 48,
        ty: ty.into(),
        array_len: None,
        array_stride: None,
        precision: None,
        default: None,
        note: None,
    };
    let blocks = [UniformBlock {
        name: "U".into(),
        set: 0,
        binding: 0,
        size: 96,
        members: vec![
            member("m", "mat3", 0),
            member("b", "bool", 48),
            member("u", "uint", 64),
        ],
    }];
    // The error, if any (`Option`: a closure returning the large `Result` upsets clippy).
    let check = |text: &str| {
        UniformsFile::from_toml("u.toml", text)
            .unwrap()
            .check(&blocks)
            .err()
    };
    let good = "m = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\nb = true\nu = 7\n";
    assert_eq!(check(good), None);
    let err = check(&good.replace("[0, 0, 1]]", "[0, 0]]")).expect("an error");
    assert_eq!(err.line_col, Some((1, 1)), "{err:?}");
    assert!(
        err.message.contains("takes 9 number(s), the file gives 8"),
        "{}",
        err.message
    );
    let err = check(&good.replace("b = true", "b = 2")).expect("an error");
    assert_eq!(err.line_col, Some((2, 1)), "{err:?}");
    assert!(err.message.contains("true or false"), "{}", err.message);
    let err = check(&good.replace("u = 7", "u = -1")).expect("an error");
    assert_eq!(err.line_col, Some((3, 1)), "{err:?}");
    assert!(err.message.contains("from 0"), "{}", err.message);
}
