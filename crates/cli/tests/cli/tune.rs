//! `halfway tune` end to end on a small image: every candidate it keeps is within the budget
//! on the scene and on the stress domain, the winner is the fastest of them (or the canonical
//! program), and every file it writes is valid. The decisions themselves are tested on
//! constructed figures in halfway-run's suite (`tune.rs`).

use crate::{halfway, tools};
use halfway::Stage;

#[test]
fn tune_keeps_only_candidates_within_the_budget_and_writes_a_valid_winner() {
    let out = tempfile::tempdir().unwrap();
    let budget = 1;
    halfway()
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .args([
            "tune", "--budget", "1", "--size", "32", "--frames", "2", "-o",
        ])
        .arg(out.path())
        .assert()
        .success();
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("tune.json")).unwrap())
            .unwrap();
    assert_eq!(json["budget_lsb"], budget);
    let tried = json["tried"].as_array().unwrap();
    let mut survivors = Vec::new();
    for t in tried {
        let name = t["variant"].as_str().unwrap();
        if t["rejected"].is_null() {
            assert!(t["scene_max_lsb"].as_u64().unwrap() <= budget, "{t}");
            assert_eq!(t["scene_nonfinite"], 0, "{t}");
            assert!(t["stress"]["max_lsb"].as_u64().unwrap() <= budget, "{t}");
            assert_eq!(t["stress"]["new_nonfinite"], 0, "{t}");
            assert!(t["stress"]["in_range"].as_u64().unwrap() > 100, "{t}");
            survivors.push((name, t["ratio"].as_f64().unwrap()));
        } else {
            assert!(!t["rejected"].as_str().unwrap().is_empty(), "{t}");
        }
    }
    // Forms known to be over 1 LSB on the scene are out; the exact ones are in.
    let verdict =
        |name: &str| tried.iter().find(|t| t["variant"] == name).unwrap()["rejected"].clone();
    assert!(verdict("gamma_sqrt").is_string());
    assert!(verdict("schlick").is_string());
    assert!(verdict("squaring").is_null());
    assert!(verdict("gamma_fit").is_null());
    let winner = json["winner"].as_str().unwrap();
    let canonical = json["canonical_ratio"].as_f64().unwrap();
    let fastest = survivors
        .iter()
        .copied()
        .filter(|(_, r)| *r < canonical)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map_or("canonical", |(n, _)| n);
    assert_eq!(winner, fastest, "{survivors:?}, canonical {canonical}");

    let read = |name: &str| std::fs::read(out.path().join(name)).unwrap();
    for stage in ["vert", "frag"] {
        let spv = read(&format!("blinn_phong.{stage}.spv"));
        let words: Vec<u32> = spv
            .chunks(4)
            .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect();
        tools::spirv_val(&words);
        let text =
            |ext: &str| String::from_utf8(read(&format!("blinn_phong.{stage}.{ext}"))).unwrap();
        tools::wgsl_roundtrip(&text("wgsl"));
        let s = if stage == "vert" {
            Stage::Vertex
        } else {
            Stage::Fragment
        };
        tools::glslang_validator(&text("glsl"), s);
        tools::essl100_validator(&text("essl100"), s);
    }
    let md = String::from_utf8(read("tune.md")).unwrap();
    assert!(md.contains(&format!("**Winner: {winner}**")), "{md}");
}

#[test]
fn tune_refuses_zero_frames_and_writes_nothing() {
    let out = tempfile::tempdir().unwrap();
    let dir = out.path().join("tuned");
    halfway()
        .args(["tune", "--budget", "1", "--frames", "0", "-o"])
        .arg(&dir)
        .assert()
        .code(1)
        .stderr(predicates::str::contains("--frames must be at least 1"));
    assert!(!dir.exists());
}

/// The peer build (`scripts/peer-build.sh`: glslangValidator -V, spirv-opt -O) of the same
/// canonical source draws the canonical image exactly, and `bench --spv` times it beside the
/// variants without ever recommending it.
#[test]
fn bench_times_the_peer_build_beside_the_variants() {
    let dir = tempfile::tempdir().unwrap();
    let status = std::process::Command::new("bash")
        .arg(tools::workspace_path("scripts/peer-build.sh"))
        .arg(dir.path())
        .env("HALFWAY", assert_cmd::cargo::cargo_bin("halfway"))
        .current_dir(tools::workspace_root())
        .status()
        .unwrap();
    assert!(status.success());
    let spv = |stage: &str| dir.path().join(format!("blinn_phong.{stage}.spv"));
    let arg = format!("peer={},{}", spv("vert").display(), spv("frag").display());
    let out = halfway()
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .args([
            "bench",
            "--variants",
            "canonical",
            "--sizes",
            "48",
            "--frames",
            "2",
            "--json",
        ])
        .args(["--spv", &arg])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = json["rows"].as_array().unwrap();
    let peer = rows.iter().find(|r| r["variant"] == "peer").unwrap();
    assert_eq!(peer["external"], true);
    assert_eq!(peer["canonical"]["max_lsb"], 0, "{peer}");
    assert!(
        peer["canonical"]["pixels_compared"].as_u64().unwrap() > 500,
        "{peer}"
    );
    assert!(peer["timing"]["ratio"].as_f64().unwrap() > 0.0);
    for r in json["recommendations"].as_array().unwrap() {
        assert_ne!(r["variant"], "peer", "{r}");
    }

    // A malformed --spv and a file that is not SPIR-V are errors that name what is wrong.
    halfway()
        .args(["bench", "--spv", "peer"])
        .assert()
        .code(1)
        .stderr(predicates::str::contains("expected NAME=VERT.spv,FRAG.spv"));
    let junk = dir.path().join("junk.spv");
    std::fs::write(&junk, b"not spir-v").unwrap();
    halfway()
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .args([
            "bench",
            "--variants",
            "canonical",
            "--sizes",
            "48",
            "--frames",
            "1",
            "--spv",
        ])
        .arg(format!("bad={},{}", junk.display(), spv("frag").display()))
        .assert()
        .code(1)
        .stderr(predicates::str::contains("junk.spv"));
}
