//! `vendor/naga` (what every crate of the workspace and wgpu build as naga, through the root
//! `[patch.crates-io]`) must be naga as crates.io publishes it plus the patches in
//! `vendor/patches/naga/`, and nothing else: an edit made in place, without a patch that says
//! why, would reach every user of the translator unreviewed and be lost at the next bump.
//! Checked without the network: the patches are taken off again, newest first, and what is
//! left must have exactly the files and sha256s of `upstream.sha256`, which
//! `scripts/vendor-naga.sh` wrote from the `.crate` crates.io's checksum vouches for.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::tools;

/// Every file under `dir`, as paths relative to it, in byte order (`sort` in the C locale,
/// as the script lists them).
fn files(dir: &Path) -> Vec<String> {
    fn walk(dir: &Path, base: &Path, out: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, base, out);
            } else {
                let relative = path.strip_prefix(base).unwrap();
                out.push(relative.to_str().unwrap().to_owned());
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

fn copy_tree(from: &Path, to: &Path) {
    for relative in files(from) {
        let target = to.join(&relative);
        std::fs::create_dir_all(target.parent().unwrap()).unwrap();
        std::fs::copy(from.join(&relative), target).unwrap();
    }
}

fn patches(root: &Path) -> Vec<PathBuf> {
    let mut patches: Vec<PathBuf> = std::fs::read_dir(root.join("vendor/patches/naga"))
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.extension().is_some_and(|e| e == "diff"))
        .collect();
    patches.sort();
    patches
}

#[test]
fn vendored_naga_is_upstream_plus_the_patches() {
    let root = tools::workspace_root();
    let work = tempfile::tempdir().unwrap();
    let naga = work.path().join("naga");
    copy_tree(&root.join("vendor/naga"), &naga);
    let patches = patches(root);
    assert!(!patches.is_empty(), "no patch in vendor/patches/naga");
    for patch in patches.iter().rev() {
        // `--force`: a patch that does not come off as written fails here, instead of
        // `patch` guessing that it was meant the other way round.
        let out = Command::new("patch")
            .args(["-R", "-p1", "--force", "--no-backup-if-mismatch", "-i"])
            .arg(patch)
            .current_dir(&naga)
            .output()
            .expect("GNU patch (scripts/setup.sh installs it)");
        assert!(
            out.status.success(),
            "{} does not come off vendor/naga: {}{}",
            patch.display(),
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let hashes = Command::new("sha256sum")
        .args(files(&naga))
        .current_dir(&naga)
        .output()
        .unwrap();
    assert!(hashes.status.success());
    let recorded =
        std::fs::read_to_string(root.join("vendor/patches/naga/upstream.sha256")).unwrap();
    let actual = String::from_utf8(hashes.stdout).unwrap();
    let differing: Vec<&str> = actual
        .lines()
        .filter(|line| !recorded.lines().any(|r| r == *line))
        .chain(
            recorded
                .lines()
                .filter(|line| !actual.lines().any(|a| a == *line)),
        )
        .collect();
    assert!(
        differing.is_empty(),
        "vendor/naga less its patches is not naga as published (edit it only through a patch \
         and scripts/vendor-naga.sh); differing lines of upstream.sha256:\n{}",
        differing.join("\n")
    );
}
