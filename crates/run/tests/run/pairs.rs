//! `tests/pairs/`: small shader pairs in the styles users write (WebGL1 tutorials, three.js
//! names, loose matrices, int/bool uniforms, structs and arrays, varyings of every type,
//! point sprites, textures), each with a feed file only where its names say nothing, and a
//! scene file where it is drawn on the points or the square rather than the sphere. Every
//! pair is drawn by the cross-check (GL draws the original, lavapipe halfway's translation)
//! and by `smoke::Program`, through the one feed: GL and lavapipe agree within 1 LSB where
//! the pair is `highp` and within the f16 bound where it says `mediump` or `lowp` (Mesa's GL
//! honours them; halfway computes in f32), and every image has more than one colour.
//!
//! One test loops over the pairs (a test per pair would be a build per pair on a small
//! machine); it names every pair that fails, not just the first.

use std::path::{Path, PathBuf};

use halfway::Source;
use halfway_run::crosscheck::{self, Request};
use halfway_run::feed::FeedFile;
use halfway_run::image::Image;
use halfway_run::scene::{Scene, Shape};
use halfway_run::smoke::Program;

/// Mesa's GL computes `mediump` in f16 (NOTES: up to 4 LSB on the canonical pair); halfway's
/// translation computes in f32.
const F16_BOUND_LSB: u32 = 4;

/// Pixels per side: small, so that fifty pairs drawn four ways stay quick.
const SIZE: u32 = 48;

fn pairs_dir() -> PathBuf {
    crate::tools::workspace_root().join("tests/pairs")
}

/// Every `NAME.vert` with its `NAME.frag` (and `NAME.toml`, the feed file, and
/// `NAME.scene.toml`, the scene, if any).
fn pairs() -> Vec<(String, PathBuf, PathBuf, Option<PathBuf>)> {
    let dir = pairs_dir();
    let mut out: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| {
            let path = e.ok()?.path();
            (path.extension()? == "vert").then_some(path)
        })
        .map(|vert| {
            let name = vert.file_stem().unwrap().to_string_lossy().into_owned();
            let frag = vert.with_extension("frag");
            let feed = Some(vert.with_extension("toml")).filter(|p| p.exists());
            (name, vert, frag, feed)
        })
        .collect();
    out.sort();
    out
}

fn colours(image: &Image<u8>) -> usize {
    let mut c = image.pixels.clone();
    c.sort_unstable();
    c.dedup();
    c.len()
}

fn read(path: &Path) -> Source {
    Source::new(path.to_string_lossy(), std::fs::read(path).unwrap())
}

/// One pair drawn by the cross-check and by smoke; `Err` says what failed.
fn check_pair(vert: &Path, frag: &Path, feed: Option<&Path>) -> Result<String, String> {
    let (v, f) = (read(vert), read(frag));
    let texts = format!("{}{}", v.text().unwrap(), f.text().unwrap());
    let reduced = texts.contains("mediump") || texts.contains("lowp");
    let points = v.text().unwrap().contains("gl_PointSize");
    let tolerance = if reduced { F16_BOUND_LSB } else { 1 };
    let file = match feed {
        Some(p) => FeedFile::from_toml(&p.to_string_lossy(), &std::fs::read_to_string(p).unwrap())
            .map_err(|d| format!("feed file: {}", d.message))?,
        None => FeedFile::default(),
    };
    let scene_file = vert.with_extension("scene.toml");
    let scene = match std::fs::read_to_string(&scene_file) {
        Ok(text) => Scene::from_toml(&scene_file.to_string_lossy(), &text)
            .map_err(|d| format!("scene: {}", d.message))?,
        Err(_) => Scene::default(),
    };
    let scene = Scene {
        width: SIZE,
        height: SIZE,
        ..scene
    };
    if points != (scene.geometry.shape == Shape::Points) {
        return Err("a pair that writes gl_PointSize is drawn on the points (NAME.scene.toml: [geometry] shape = \"points\"), and only such a pair".into());
    }
    let request = Request {
        vertex: Some(v),
        fragment: f,
        scene: scene.clone(),
        feed: file,
        points: false,
        tolerance_lsb: tolerance,
        device: None,
        validation: true,
    };
    let report = crosscheck::crosscheck(&request).map_err(|e| format!("crosscheck: {e}"))?;
    if !report.passed {
        return Err(format!("crosscheck:\n{}", report.summary()));
    }
    if colours(&report.gl_image) < 2 {
        return Err("GL drew one colour: nothing was compared".into());
    }
    let mut program = Program::from_files(vert, frag).map_err(|e| e.to_string())?;
    if let Some(p) = feed {
        program = program.feed(p).map_err(|e| e.to_string())?;
    }
    let rendered = program
        .scene(scene)
        .render()
        .map_err(|e| format!("smoke: {e}"))?;
    rendered
        .check_no_validation_messages()
        .and_then(|()| rendered.check_finite())
        .map_err(|e| format!("smoke: {e}"))?;
    if colours(rendered.image()) < 2 {
        return Err("smoke drew one colour".into());
    }
    // The same scene through the scene render and through the cross-check's draw: the one
    // feed gives both the same inputs, so the images are the same.
    let naga = &report.paths[0];
    if halfway_run::compare::max_lsb(rendered.image(), &naga.image) != 0 {
        return Err(format!(
            "smoke's image differs from the cross-check's lavapipe image by {} LSB",
            halfway_run::compare::max_lsb(rendered.image(), &naga.image)
        ));
    }
    Ok(format!(
        "{}, max {} LSB (bound {tolerance}), {} notes",
        if reduced { "mediump" } else { "highp" },
        report
            .paths
            .iter()
            .map(|p| p.metrics.max_lsb)
            .max()
            .unwrap_or(0),
        report.notes.len()
    ))
}

#[test]
fn every_pair_is_drawn_alike_by_gl_and_lavapipe_and_by_smoke() {
    let all = pairs();
    assert!(all.len() >= 40, "only {} pairs in tests/pairs", all.len());
    let mut failed = Vec::new();
    for (name, vert, frag, feed) in &all {
        match check_pair(vert, frag, feed.as_deref()) {
            Ok(line) => eprintln!("{name}: {line}"),
            Err(why) => failed.push(format!("{name}: {why}")),
        }
    }
    assert!(
        failed.is_empty(),
        "{} of {} pairs failed:\n{}",
        failed.len(),
        all.len(),
        failed.join("\n")
    );
}

/// The WebGL1 pair of the issue, cross-checked with the feed file `text`.
fn crosscheck_webgl1(
    vert: &str,
    text: &str,
) -> Result<crosscheck::CrosscheckReport, halfway_run::Error> {
    let dir = pairs_dir();
    let frag = read(&dir.join("webgl1_position_color_highp.frag"));
    let feed = FeedFile::from_toml("u.toml", text)?;
    let request = Request {
        vertex: Some(Source::new("a.vert", vert)),
        fragment: frag,
        scene: Scene {
            width: 16,
            height: 16,
            ..Scene::default()
        },
        feed,
        points: false,
        tolerance_lsb: 1,
        device: None,
        validation: true,
    };
    crosscheck::crosscheck(&request)
}

/// The one diagnostic of a located error.
fn located(
    result: Result<crosscheck::CrosscheckReport, halfway_run::Error>,
) -> halfway::Diagnostic {
    match result {
        Err(halfway_run::Error::Shader(d)) if d.0.len() == 1 => d.0[0].clone(),
        Err(e) => panic!("not one located error: {e:?}"),
        Ok(r) => panic!("drawn, not refused:\n{}", r.summary()),
    }
}

/// Bad feed input is an error located in the feed file (or, for a name the shader gives
/// and nothing feeds, at its declaration), never a panic or a silent default: an unknown
/// stream or role, a wrong component count, a role on a uniform of the wrong type, a role
/// for a uniform the program lacks; an attribute the feed names that the program lacks is a
/// warning, and the pair is still drawn.
#[test]
fn bad_feed_input_is_located() {
    let vert =
        std::fs::read_to_string(pairs_dir().join("webgl1_position_color_highp.vert")).unwrap();
    let cases: [(&str, (usize, usize), &str); 5] = [
        (
            "[attributes]\na_color = \"colour\"\n",
            (2, 1),
            "no stream is called `colour`",
        ),
        ("u_mvp = \"mvp\"\n", (1, 1), "no role is called `mvp`"),
        (
            "[attributes]\na_color = [1.0, 0.5]\n",
            (2, 1),
            "the constant has 2 numbers; the attribute takes 3",
        ),
        (
            "u_mvp = \"viewport_size\"\n",
            (1, 1),
            "the role `viewport_size` takes vec2",
        ),
        (
            "u_model = \"model\"\n",
            (1, 1),
            "the program has no uniform `u_model`",
        ),
    ];
    for (text, at, message) in cases {
        let d = located(crosscheck_webgl1(&vert, text));
        assert_eq!(
            (d.file.as_str(), d.line_col),
            ("u.toml", Some(at)),
            "{text}: {d:?}"
        );
        assert!(d.message.contains(message), "{text}: {}", d.message);
    }
    // A name nothing feeds: at its declaration in the shader, with the streams listed.
    let weighted = vert
        .replace(
            "attribute vec3 a_color;",
            "attribute vec3 a_color;\nattribute float a_weight;",
        )
        .replace("v_color = a_color;", "v_color = a_color * a_weight;");
    let d = located(crosscheck_webgl1(&weighted, ""));
    assert_eq!(
        (d.file.as_str(), d.line_col),
        ("a.vert", Some((3, 17))),
        "{d:?}"
    );
    assert!(
        d.message.contains("`a_weight`") && d.notes.iter().any(|n| n.contains("`color`")),
        "{d:?}"
    );
    // The same name given a stream is drawn.
    let report = crosscheck_webgl1(&weighted, "[attributes]\na_weight = 0.5\n").unwrap();
    assert!(report.passed, "{}", report.summary());
    // An attribute the program lacks: a warning at the key, and the pair is drawn.
    let report = crosscheck_webgl1(&vert, "[attributes]\na_uv = \"uv\"\n").unwrap();
    assert!(report.passed, "{}", report.summary());
    let warning = report
        .notes
        .iter()
        .find(|n| n.severity == halfway::Severity::Warning)
        .unwrap_or_else(|| panic!("no warning: {:?}", report.notes));
    assert_eq!(
        (warning.file.as_str(), warning.line_col),
        ("u.toml", Some((2, 1)))
    );
    assert!(
        warning.message.contains("no attribute `a_uv`"),
        "{}",
        warning.message
    );
    // What the names say was guessed, and each guess is a note at its declaration.
    let guessed: Vec<&str> = report.notes.iter().map(|n| n.message.as_str()).collect();
    for name in [
        "`a_color` is fed the `color` stream",
        "`u_mvp` is given the scene's `model_view_projection`",
    ] {
        assert!(
            guessed.iter().any(|m| m.contains(name)),
            "{name}: {guessed:?}"
        );
    }
}

/// A scene's mesh file that is missing, malformed or empty is an error at the scene's
/// `mesh` key that says which file and why; so is a mesh with another shape.
#[test]
fn bad_mesh_files_are_located() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("bad.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n",
    )
    .unwrap();
    std::fs::write(dir.path().join("empty.obj"), "# nothing\nv 0 0 0\n").unwrap();
    std::fs::write(
        dir.path().join("far.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
    )
    .unwrap();
    let scene_file = dir.path().join("s.toml").to_string_lossy().into_owned();
    let cases = [
        ("[geometry]\nmesh = \"missing.obj\"\n", "cannot read it"),
        ("[geometry]\nmesh = \"bad.obj\"\n", "not a valid OBJ file"),
        ("[geometry]\nmesh = \"empty.obj\"\n", "no faces"),
        ("[geometry]\nmesh = \"far.obj\"\n", "not a valid OBJ file"),
        (
            "[geometry]\nshape = \"quad\"\nmesh = \"bad.obj\"\n",
            "leave `shape` out",
        ),
    ];
    for (text, why) in cases {
        let d = Scene::from_toml(&scene_file, text).expect_err(text);
        let line = text.lines().position(|l| l.starts_with("mesh")).unwrap() + 1;
        assert_eq!(d.line_col, Some((line, 8)), "{text}: {}", d.message);
        assert!(d.message.contains(why), "{text}: {}", d.message);
    }
    // A scene built in code that names a mesh nobody read is refused, not drawn as the sphere.
    let mut unread = Scene::default();
    unread.geometry.mesh = Some(toml::Spanned::new(0..0, "x.obj".into()));
    assert!(unread.check("s").is_err());
}

/// `uniforms::set_value` (what `bench --feed` does with a value) is the inverse of
/// `uniforms::value` for every name the scene holds, and refuses the matrices.
#[test]
fn a_canonical_value_set_in_the_scene_reads_back() {
    use halfway_run::uniforms::{self, ClipDepth, Value};
    let cases: [(&str, &[f64]); 9] = [
        ("lightPos", &[2.0, -1.0, 0.5]),
        ("lightColor", &[0.5, 0.25, 1.0]),
        ("lightPower", &[7.0]),
        ("ambientColor", &[0.2, 0.1, 0.0]),
        ("diffuseColor", &[0.1, 0.6, 0.3]),
        ("specColor", &[0.9, 0.8, 0.7]),
        ("shininess", &[32.0]),
        ("screenGamma", &[1.8]),
        ("mode", &[1.0]),
    ];
    for (name, numbers) in cases {
        let mut scene = Scene::default();
        uniforms::set_value(&mut scene, name, numbers).unwrap_or_else(|e| panic!("{e}"));
        assert_ne!(scene, Scene::default(), "{name} changed nothing");
        let back = match uniforms::value(&scene, name, ClipDepth::MinusOneToOne) {
            Some(Value::Floats(f)) => f,
            Some(Value::Int(i)) => vec![i as f64],
            other => panic!("{name}: {other:?}"),
        };
        assert_eq!(back, numbers, "{name}");
    }
    let mut scene = Scene::default();
    assert!(uniforms::set_value(&mut scene, "projection", &[1.0; 16]).is_err());
    assert!(uniforms::set_value(&mut scene, "shininess", &[1.0, 2.0]).is_err());
    assert!(uniforms::set_value(&mut scene, "mode", &[2.0]).is_err());
}
