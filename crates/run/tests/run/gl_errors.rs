//! What the GL oracle refuses, located: an attribute nothing can feed, a shader GL's
//! compiler rejects, a feed file's bad value (a module of `gl.rs`).

use super::*;

#[test]
fn attribute_that_means_no_stream_is_a_located_error() {
    let vert = "attribute vec3 inputPosition;\nattribute float weirdness;\nvarying float w;\nvoid main() { w = weirdness; gl_Position = vec4(inputPosition, 1.0); }\n";
    let frag =
        "precision highp float;\nvarying float w;\nvoid main() { gl_FragColor = vec4(w); }\n";
    let request = Request {
        vertex: Some(Source::new("test.vert", vert)),
        fragment: Source::new("test.frag", frag),
        scene: small_scene(16, 16),
        feed: Default::default(),
        points: false,
        tolerance_lsb: 1,
        device: None,
        validation: true,
    };
    match crosscheck::crosscheck_on(&mut gpu(), &request) {
        Err(halfway_run::Error::Shader(d)) => {
            let d = &d.0[0];
            assert_eq!(d.file, "test.vert");
            assert_eq!(d.line_col(vert), Some((2, 17)), "{}", d.message);
            assert!(d.message.contains("weirdness"), "{}", d.message);
        }
        other => panic!("expected a located error, got {other:?}"),
    }
}

#[test]
fn gl_compile_errors_are_located_in_the_source() {
    let frag =
        "precision highp float;\nvoid main() {\n  gl_FragColor = vec4(undefined_thing);\n}\n";
    let request = Request {
        vertex: None,
        fragment: Source::new("bad.frag", frag),
        scene: small_scene(16, 16),
        feed: Default::default(),
        points: false,
        tolerance_lsb: 1,
        device: None,
        validation: true,
    };
    // halfway's own front end rejects it first (when the quad's vertex shader is made),
    // located in the same file; either way the error points into bad.frag.
    match crosscheck::crosscheck_on(&mut gpu(), &request) {
        Err(halfway_run::Error::Shader(d)) => {
            assert_eq!(d.0[0].file, "bad.frag");
            assert_eq!(d.0[0].line_col(frag).map(|(l, _)| l), Some(3));
        }
        other => panic!("expected a located error, got {other:?}"),
    }
}

/// A shader halfway never sees: GL's own compile log, located in the file GL compiled.
#[test]
fn gl_compile_log_is_located() {
    use halfway_run::feed::{Geometry, SceneFeed};
    use halfway_run::gl::{self, GlShader};
    let vert = "attribute vec2 quad_position;\nvoid main() { gl_Position = vec4(quad_position, 0.0, 1.0); }\n";
    let frag =
        "precision highp float;\nvoid main() {\n  gl_FragColor = vec4(undefined_thing);\n}\n";
    let scene = small_scene(8, 8);
    let geometry = Geometry::full_screen_quad();
    let feed =
        SceneFeed::new(&scene, halfway_run::ClipDepth::MinusOneToOne).with_geometry(&geometry);
    let result = gl::render(
        GlShader {
            file: "q.vert",
            text: vert,
        },
        GlShader {
            file: "bad.frag",
            text: frag,
        },
        &feed,
        false,
        &geometry,
        &scene,
    );
    match result {
        Err(halfway_run::Error::Shader(d)) => {
            assert_eq!(d.0[0].file, "bad.frag");
            assert_eq!(
                d.0[0].line_col(frag).map(|(l, _)| l),
                Some(3),
                "{}",
                d.0[0].message
            );
            assert!(
                d.0[0].message.contains("undefined_thing"),
                "{}",
                d.0[0].message
            );
        }
        Err(e) => panic!("expected GL's located error, got {e}"),
        Ok(_) => panic!("GL compiled an undefined name"),
    }
}

/// The feed file's values: structs flatten to `s.member`, arrays of tables to
/// `a[i].member`, nested lists flatten in order, and a string that names no role is located.
#[test]
fn uniforms_file_names_and_errors() {
    use halfway_run::uniforms::Value;
    let text = "m = [[1, 2], [3, 4]]\nb = true\n[light]\ncolor = [0.5, 0.25, 1.0]\n[[lamps]]\npower = 2.0\n[[lamps]]\npower = 3.0\n";
    let v = FeedFile::from_toml("u.toml", text).unwrap().uniforms.values;
    assert_eq!(v["m"], Value::Floats(vec![1.0, 2.0, 3.0, 4.0]));
    assert_eq!(v["b"], Value::Floats(vec![1.0]));
    assert_eq!(v["light.color"], Value::Floats(vec![0.5, 0.25, 1.0]));
    assert_eq!(v["lamps[1].power"], Value::Floats(vec![3.0]));
    let bad = "tint = [1.0, 0.5]\nname = \"red\"\n";
    let d = FeedFile::from_toml("u.toml", bad).unwrap_err();
    assert_eq!(d.line_col(bad), Some((2, 1)), "{}", d.message);
    assert!(d.message.contains("`name`"), "{}", d.message);
}
