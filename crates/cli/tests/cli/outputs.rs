//! What the binary leaves behind and prints around the translation itself: output files
//! written again into the same place (replaced, not truncated, yet a link still written
//! through) and each subcommand's `--help` summary (clap builds only the running
//! subcommand's arguments, `#[command(defer)]`).

use std::os::unix::fs::PermissionsExt;

fn emit_into(dir: &std::path::Path) {
    crate::halfway()
        .args(["emit", "--to", "wgsl", "-o"])
        .arg(dir)
        .assert()
        .success();
}

#[test]
fn emit_again_replaces_each_file_and_keeps_its_permissions() {
    let dir = tempfile::tempdir().unwrap();
    emit_into(dir.path());
    let file = dir.path().join("blinn_phong.frag.wgsl");
    let first = std::fs::read(&file).unwrap();
    // A stale, longer file with its own mode: the new run must leave no tail of it.
    std::fs::write(&file, vec![b'x'; first.len() * 2]).unwrap();
    std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o640)).unwrap();
    emit_into(dir.path());
    assert_eq!(std::fs::read(&file).unwrap(), first);
    let mode = std::fs::metadata(&file).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o640, "the replaced file lost its permissions");
}

#[test]
fn an_output_path_that_is_a_link_is_written_through() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("kept.msl");
    std::fs::write(&target, "old").unwrap();
    let link = dir.path().join("out.metal");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let hard = dir.path().join("hard.metal");
    std::fs::write(&hard, "old").unwrap();
    let other_name = dir.path().join("other_name.metal");
    std::fs::hard_link(&hard, &other_name).unwrap();
    for output in [&link, &hard] {
        crate::halfway()
            .args(["translate", "shaders/blinn_phong.frag", "-o"])
            .arg(output)
            .assert()
            .success();
    }
    let symlink_type = std::fs::symlink_metadata(&link).unwrap().file_type();
    assert!(symlink_type.is_symlink(), "the link was replaced by a file");
    let through = std::fs::read_to_string(&target).unwrap();
    assert!(through.contains("#include <metal_stdlib>"), "{through}");
    let shared = std::fs::read_to_string(&other_name).unwrap();
    assert!(
        shared.contains("#include <metal_stdlib>"),
        "the hard link's other name kept the old content: {shared}"
    );
}

#[test]
fn each_subcommand_help_starts_with_its_own_summary() {
    for (subcommand, summary) in [
        ("translate", "Translate one shader to another language"),
        ("validate", "Check shaders; exit 0 when all are valid"),
        ("specialize", "Specialise shaders to a scene"),
        ("emit", "Write every canonical shader"),
    ] {
        let out = crate::halfway()
            .args([subcommand, "--help"])
            .output()
            .unwrap();
        assert!(out.status.success(), "{subcommand} --help failed");
        let help = String::from_utf8_lossy(&out.stdout);
        assert!(
            help.starts_with(summary),
            "`{subcommand} --help` starts with another summary:\n{help}"
        );
    }
}
