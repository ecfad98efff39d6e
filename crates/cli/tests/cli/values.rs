//! One value reader for every place a user gives an input a value (`halfway::value`):
//! `specialize --constant`, a scene's `[constants]` and a `--uniforms` file take and refuse
//! the same values with the same words. `--constant k=2147483648` for an `int` was clamped
//! to i32::MAX where `--uniforms` refused it, and `shininess = true` for a float was 1.0.

use std::path::Path;

use crate::robustness::halfway_cli;

/// The canonical vertex stage and a fragment stage with an `int k` and a `float shininess`.
fn pair(dir: &Path) -> (String, String) {
    let vert = dir.join("p.vert");
    let frag = dir.join("p.frag");
    std::fs::write(
        &vert,
        halfway::shaders::find("blinn_phong.vert").unwrap().text,
    )
    .unwrap();
    std::fs::write(
        &frag,
        "precision mediump float;\nvarying vec3 normalInterp;\nvarying vec3 vertPos;\nuniform int k;\nuniform float shininess;\nvoid main() { gl_FragColor = vec4(float(k) * shininess); }\n",
    )
    .unwrap();
    let s = |p: &Path| p.to_str().unwrap().to_owned();
    (s(&vert), s(&frag))
}

/// The first line of what `halfway ARGS` prints when it exits 1.
fn refusal(args: &[&str]) -> String {
    let out = halfway_cli().args(args).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
    assert!(!stderr.contains("internal error"), "{args:?}: {stderr}");
    stderr.lines().next().unwrap_or("").to_owned()
}

#[test]
fn one_value_reader_refuses_the_same_values_everywhere() {
    let dir = tempfile::tempdir().unwrap();
    let (vert, frag) = pair(dir.path());
    let cases = [
        (
            "k",
            "2147483648",
            "an int takes a whole number from -2147483648 to 2147483647, not 2147483648",
        ),
        ("k", "1.5", "an int takes a whole number, not 1.5"),
        ("k", "true", "an int takes a number, not true"),
        ("shininess", "true", "a float takes a number, not true"),
    ];
    for (name, value, message) in cases {
        let constant = format!("{name}={value}");
        let first = refusal(&[
            "specialize",
            "--constant",
            &constant,
            &frag,
            "-o",
            "-",
            "--to",
            "wgsl",
        ]);
        assert!(
            first.contains(&format!("--constant: error: `{name}`: {message}")),
            "--constant {constant}: {first}"
        );
        // A scene's [constants]: located at the value.
        let scene = dir.path().join("s.toml");
        std::fs::write(&scene, format!("[constants]\n{name} = {value}\n")).unwrap();
        let scene = scene.to_str().unwrap();
        let first = refusal(&[
            "specialize",
            "--scene",
            scene,
            &frag,
            "-o",
            "-",
            "--to",
            "wgsl",
        ]);
        let at = format!("{scene}:2:{}: error: `{name}`: {message}", name.len() + 4);
        assert!(first.contains(&at), "[constants] {constant}: {first}");
        // A --uniforms file: located at the key.
        let uniforms = dir.path().join("u.toml");
        let other = if name == "k" {
            "shininess = 2.0"
        } else {
            "k = 1"
        };
        std::fs::write(&uniforms, format!("{other}\n{name} = {value}\n")).unwrap();
        let uniforms = uniforms.to_str().unwrap();
        let png = dir.path().join("o.png");
        let first = refusal(&[
            "render",
            "--vert",
            &vert,
            "--frag",
            &frag,
            "--uniforms",
            uniforms,
            "--size",
            "8x8",
            "-o",
            png.to_str().unwrap(),
        ]);
        assert!(
            first.contains(&format!("{uniforms}:2:1: error:")),
            "--uniforms {constant}: {first}"
        );
        assert!(first.contains(message), "--uniforms {constant}: {first}");
    }
    // The stored input (tests/robustness), as the README's command gives it.
    let stored = format!("{}/silent_clamp_int_uniform.frag", crate::robustness::DIR);
    let first = refusal(&[
        "specialize",
        "--constant",
        "k=2147483648",
        &stored,
        "-o",
        "-",
        "--to",
        "wgsl",
    ]);
    assert!(first.contains("--constant: error: `k`: an int takes a whole number from -2147483648 to 2147483647, not 2147483648"), "{first}");
    // In range, each takes the value: the extremes of the int range, a float written as an
    // integer.
    for constant in ["k=2147483647", "k=-2147483648", "shininess=2"] {
        let out = halfway_cli()
            .args([
                "specialize",
                "--constant",
                constant,
                &frag,
                "-o",
                "-",
                "--to",
                "wgsl",
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{constant}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}
