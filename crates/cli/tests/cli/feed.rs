//! The feed from the command line: a user's own WebGL1 pair, with the names they chose, is
//! smoke-tested and cross-checked against GL with one command and no feed file; a feed file
//! with a mistake is an error located in it (exit 1) and nothing is written, on every command
//! that draws.

use predicates::prelude::*;

use crate::halfway;

/// The smallest WebGL1 pair there is (the issue's): a colour attribute and a
/// model-view-projection matrix whose names only their spelling explains.
const VERT: &str = "attribute vec3 a_position;\nattribute vec3 a_color;\nuniform mat4 u_mvp;\nvarying vec3 v_color;\nvoid main() { v_color = a_color; gl_Position = u_mvp * vec4(a_position, 1.0); }\n";
const FRAG: &str = "precision mediump float;\nvarying vec3 v_color;\nvoid main() { gl_FragColor = vec4(v_color, 1.0); }\n";

fn pair(dir: &std::path::Path) -> (std::path::PathBuf, std::path::PathBuf) {
    let (vert, frag) = (dir.join("a.vert"), dir.join("a.frag"));
    std::fs::write(&vert, VERT).unwrap();
    std::fs::write(&frag, FRAG).unwrap();
    (vert, frag)
}

#[test]
fn feed_a_users_webgl1_pair_is_smoke_tested_and_cross_checked_without_a_feed_file() {
    let dir = tempfile::tempdir().unwrap();
    let (vert, frag) = pair(dir.path());
    let size = dir.path().join("s.toml");
    std::fs::write(&size, "width = 48\nheight = 48\n").unwrap();
    halfway()
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .arg("smoke")
        .arg(&vert)
        .arg(&frag)
        .arg("--scene")
        .arg(&size)
        .assert()
        .success()
        .stdout(predicate::str::contains("ok: finite output"))
        .stderr(predicate::str::contains(
            "a.vert:2:16: note: attribute `a_color` is fed the `color` stream, guessed from its name",
        ));
    halfway()
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .arg("crosscheck")
        .arg(&vert)
        .arg(&frag)
        .arg("--scene")
        .arg(&size)
        .assert()
        .success()
        .stdout(predicate::str::contains("match (tolerance 1 LSB)"))
        .stderr(predicate::str::contains(
            "a.vert:3:14: note: uniform `u_mvp` is given the scene's `model_view_projection`",
        ));
}

#[test]
fn feed_a_mistake_in_the_feed_file_is_located_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let (vert, frag) = pair(dir.path());
    let feed = dir.path().join("f.toml");
    std::fs::write(
        &feed,
        "u_mvp = \"model_view_projection\"\n[attributes]\na_color = \"colour\"\n",
    )
    .unwrap();
    let png = dir.path().join("out.png");
    let located = format!(
        "{}:3:1: error: attribute `a_color`: no stream is called `colour`",
        feed.display()
    );
    let runs: [Vec<&std::ffi::OsStr>; 3] = [
        vec![
            "crosscheck".as_ref(),
            vert.as_os_str(),
            frag.as_os_str(),
            "-o".as_ref(),
            png.as_os_str(),
        ],
        vec!["smoke".as_ref(), vert.as_os_str(), frag.as_os_str()],
        vec![
            "render".as_ref(),
            "--vert".as_ref(),
            vert.as_os_str(),
            "--frag".as_ref(),
            frag.as_os_str(),
            "-o".as_ref(),
            png.as_os_str(),
        ],
    ];
    for args in runs {
        halfway()
            .env("XDG_RUNTIME_DIR", std::env::temp_dir())
            .args(&args)
            .arg("--feed")
            .arg(&feed)
            .assert()
            .code(1)
            .stderr(predicate::str::contains(located.as_str()))
            .stderr(predicate::str::contains("a_color = \"colour\""));
        assert!(!png.exists(), "{args:?} wrote its image");
    }
}

/// `bench --feed`: a canonical uniform's value goes into the scene, so the f64 reference
/// shades it too (the canonical row stays exact against it); a name the scene cannot hold is
/// located in the file.
#[test]
fn feed_bench_values_reach_the_scene_and_the_reference() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("g.toml");
    std::fs::write(&good, "shininess = 32.0\nlightColor = [1.0, 0.5, 0.5]\n").unwrap();
    let bad = dir.path().join("b.toml");
    std::fs::write(&bad, "shininess = 32.0\nnormalMat = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]\n").unwrap();
    let bench = |feed: &std::path::Path| {
        halfway()
            .env("XDG_RUNTIME_DIR", std::env::temp_dir())
            .args([
                "bench",
                "--quick",
                "--variants",
                "canonical",
                "--sizes",
                "32",
                "--frames",
                "1",
                "--warmup",
                "0",
                "--json",
                "--feed",
            ])
            .arg(feed)
            .assert()
    };
    let out = bench(&good).success().get_output().stdout.clone();
    let json: serde_json::Value = serde_json::from_slice(&out).unwrap();
    // Had the value reached the GPU and not the reference (or the other way round), the
    // canonical row would be off by about 117 LSB (shininess 32 against 16).
    let row = &json["rows"][0];
    assert_eq!(row["variant"], "canonical", "{json}");
    assert_eq!(row["own"]["max_lsb"], 0, "{json}");
    bench(&bad).code(1).stderr(predicate::str::contains(format!(
        "{}:2:1: error: `normalMat` is not a value the scene holds",
        bad.display()
    )));
    // Each value goes through the scene's own rules (which the interface map cannot know).
    std::fs::write(&bad, "mode = 2\n").unwrap();
    bench(&bad).code(1).stderr(predicate::str::contains(format!(
        "{}:1:1: error: `mode` is 0 (Blinn–Phong) or 1 (Phong), not 2",
        bad.display()
    )));
}
