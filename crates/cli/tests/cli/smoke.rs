//! `halfway_run::smoke`, the harness a user's own Vulkan smoke tests are written with, and
//! halfway's own smoke tests written with it: every canonical program against the f64
//! reference and across compile and draw paths, a user's pair against a golden PNG.
//! Like the render tests, these need lavapipe and the validation layer and fail without them.

use std::panic::{catch_unwind, AssertUnwindSafe};

use halfway_run::scene::{Program as Canonical, Scene};
use halfway_run::smoke::{self, Program};

fn scene(size: u32) -> Scene {
    Scene {
        width: size,
        height: size,
        ..Scene::default()
    }
}

/// A user's own pair: the canonical vertex stage and a half-Lambert fragment stage that has
/// no f64 model in halfway.
fn user_pair() -> (tempfile::TempDir, std::path::PathBuf, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let vert = dir.path().join("wrap.vert");
    let frag = dir.path().join("wrap.frag");
    std::fs::write(
        &vert,
        halfway::shaders::find("blinn_phong.vert").unwrap().text,
    )
    .unwrap();
    std::fs::write(
        &frag,
        "precision mediump float;\n\
         varying vec3 normalInterp;\nvarying vec3 vertPos;\n\
         uniform vec3 lightPos;\nuniform vec3 diffuseColor;\n\
         void main() {\n\
           vec3 l = normalize(lightPos - vertPos);\n\
           float wrap = dot(normalize(normalInterp), l) * 0.5 + 0.5;\n\
           gl_FragColor = vec4(diffuseColor * wrap * wrap, 1.0);\n\
         }\n",
    )
    .unwrap();
    (dir, vert, frag)
}

#[test]
fn smoke_canonical_programs_match_the_reference_and_every_path_agrees() {
    let programs = [
        Canonical::BlinnPhong,
        Canonical::BlinnPhongGouraud,
        Canonical::Hlsl,
    ];
    for program in programs {
        // Measured on lavapipe at 64×64: 0 LSB (Blinn–Phong, HLSL), 1 LSB (Gouraud).
        Program::canonical(program)
            .scene(scene(64))
            .render()
            .unwrap_or_else(|e| panic!("{program:?}: {e}"))
            .assert_no_validation_messages()
            .assert_finite()
            .assert_matches_reference(1)
            .assert_paths_agree();
    }
}

#[test]
fn smoke_a_users_pair_matches_its_golden_png() {
    let (_dir, vert, frag) = user_pair();
    let golden =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cli/golden/wrap_lighting.png");
    let rendered = Program::from_files(&vert, &frag)
        .unwrap()
        .scene(scene(64))
        .render()
        .unwrap_or_else(|e| panic!("{e}"));
    rendered
        .assert_no_validation_messages()
        .assert_finite()
        .assert_paths_agree()
        .assert_matches_png(&golden, 1);
    assert!(
        rendered.image().pixels.iter().any(|p| p[0] > 100),
        "the user's pair drew no lit pixel"
    );
}

#[test]
fn smoke_a_changed_picture_fails_against_the_golden_and_leaves_a_heatmap() {
    let (dir, vert, frag) = user_pair();
    let golden = dir.path().join("golden.png");
    let render = |scene: Scene| {
        Program::from_files(&vert, &frag)
            .unwrap()
            .scene(scene)
            .render()
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let first = render(scene(32));
    first.image().save_png(&golden).unwrap();
    first.assert_matches_png(&golden, 0);
    assert!(!smoke::diff_path(&golden).exists());
    let mut moved = scene(32);
    moved.light.position = [-1.0, 1.0, 1.0];
    let second = render(moved);
    let failure = catch_unwind(AssertUnwindSafe(|| {
        second.assert_matches_png(&golden, 1);
    }))
    .expect_err("a render with the light moved matched the golden");
    let message = failure
        .downcast_ref::<String>()
        .cloned()
        .unwrap_or_default();
    assert!(message.contains("LSB"), "{message}");
    assert!(
        smoke::diff_path(&golden).exists(),
        "no heatmap next to the golden: {message}"
    );
}

#[test]
fn smoke_a_missing_golden_says_how_to_bless_it() {
    let (dir, vert, frag) = user_pair();
    let rendered = Program::from_files(&vert, &frag)
        .unwrap()
        .scene(scene(16))
        .render()
        .unwrap_or_else(|e| panic!("{e}"));
    let failure = catch_unwind(AssertUnwindSafe(|| {
        rendered.assert_matches_png(dir.path().join("none.png"), 1);
    }))
    .expect_err("a missing golden passed");
    let message = failure
        .downcast_ref::<String>()
        .cloned()
        .unwrap_or_default();
    assert!(message.contains("HALFWAY_BLESS=1"), "{message}");
}

/// Blessing is a run of its own: with `HALFWAY_BLESS=1`, `halfway smoke --golden` writes the
/// golden and exits 1 saying it blessed (it compared nothing); the next run, without the
/// variable, compares with the file written and passes. In a child process, since the
/// variable would make this process's other golden checks bless too.
#[test]
fn smoke_blessing_writes_the_golden_and_fails_the_run() {
    let (dir, vert, frag) = user_pair();
    let golden = dir.path().join("new.png");
    let size = dir.path().join("small.toml");
    std::fs::write(&size, "width = 16\nheight = 16\n").unwrap();
    let run = |bless: bool| {
        let mut cmd = crate::halfway();
        cmd.env("XDG_RUNTIME_DIR", std::env::temp_dir())
            .env_remove(smoke::BLESS_VAR)
            .arg("smoke")
            .args([&vert, &frag])
            .arg("--scene")
            .arg(&size)
            .arg("--golden")
            .arg(&golden);
        if bless {
            cmd.env(smoke::BLESS_VAR, "1");
        }
        cmd.output().unwrap()
    };
    let blessed = run(true);
    let stderr = String::from_utf8_lossy(&blessed.stderr);
    assert_eq!(blessed.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("blessed: wrote the image as the golden"),
        "{stderr}"
    );
    assert!(golden.is_file(), "{stderr}");
    let checked = run(false);
    assert!(
        checked.status.success(),
        "{}",
        String::from_utf8_lossy(&checked.stderr)
    );
}

/// The image checks compare alpha as well as RGB: two images that differ in alpha alone
/// differ.
#[test]
fn smoke_max_lsb_sees_alpha() {
    let a = halfway_run::image::Image {
        width: 2,
        height: 1,
        pixels: vec![[10, 20, 30, 255], [40, 50, 60, 255]],
    };
    let mut b = a.clone();
    b.pixels[1][3] = 250;
    assert_eq!(halfway_run::compare::max_lsb(&a, &b), 5);
    assert_eq!(halfway_run::compare::max_lsb(&a, &a), 0);
}

#[test]
fn smoke_the_reference_is_for_canonical_programs_only() {
    let (_dir, vert, frag) = user_pair();
    let rendered = Program::from_files(&vert, &frag)
        .unwrap()
        .scene(scene(16))
        .render()
        .unwrap_or_else(|e| panic!("{e}"));
    let failure = catch_unwind(AssertUnwindSafe(|| {
        rendered.assert_matches_reference(1);
    }))
    .expect_err("a user's pair was compared with a model it does not have");
    let message = failure
        .downcast_ref::<String>()
        .cloned()
        .unwrap_or_default();
    assert!(message.contains("canonical"), "{message}");
}

/// A scene that shows nothing of the program (the far plane before the geometry) compares
/// no pixel with the reference: the check fails instead of passing on nothing.
#[test]
fn smoke_the_reference_check_fails_when_no_pixel_is_compared() {
    let mut empty = scene(16);
    empty.camera.far = 0.5;
    let rendered = Program::canonical(Canonical::BlinnPhong)
        .scene(empty)
        .render()
        .unwrap_or_else(|e| panic!("{e}"));
    let why = rendered
        .check_matches_reference(1)
        .expect_err("an empty comparison passed");
    assert!(why.contains("no pixel was compared"), "{why}");
}

#[test]
fn smoke_an_unreadable_file_is_a_located_error() {
    let err = Program::from_files("no/such.vert", "no/such.frag").expect_err("read nothing");
    assert!(err.to_string().starts_with("no/such.vert"), "{err}");
}

#[test]
fn smoke_cli_checks_a_users_pair_and_fails_with_the_reason() {
    let (dir, vert, frag) = user_pair();
    let size = dir.path().join("small.toml");
    std::fs::write(&size, "width = 32\nheight = 32\n").unwrap();
    let out = crate::halfway()
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .arg("smoke")
        .args([&vert, &frag])
        .arg("--scene")
        .arg(&size)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("ok: no validation messages"), "{stdout}");
    assert!(stdout.contains("ok: finite output"), "{stdout}");
    // A golden of another size fails the run, with the reason.
    let golden = dir.path().join("g.png");
    halfway_run::image::Image::<u8>::new(8, 8)
        .save_png(&golden)
        .unwrap();
    let out = crate::halfway()
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .arg("smoke")
        .args([&vert, &frag])
        .arg("--scene")
        .arg(&size)
        .arg("--golden")
        .arg(&golden)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("matches the golden PNG") && stderr.contains("8x8"),
        "{stderr}"
    );
    // A broken shader is a located error.
    std::fs::write(&frag, "void main() { gl_FragColor = vec4(nope); }\n").unwrap();
    let out = crate::halfway()
        .arg("smoke")
        .args([&vert, &frag])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    let located = format!("{}:1:", frag.display());
    assert!(
        stderr.contains(&located) && stderr.contains("nope"),
        "{stderr}"
    );
}

#[test]
fn render_cli_draws_a_users_pair_and_holds_it_to_a_golden() {
    let (dir, vert, frag) = user_pair();
    let size = dir.path().join("small.toml");
    std::fs::write(&size, "width = 32\nheight = 32\n").unwrap();
    let png = dir.path().join("out.png");
    let render = |extra: &[&std::ffi::OsStr]| {
        crate::halfway()
            .env("XDG_RUNTIME_DIR", std::env::temp_dir())
            .arg("render")
            .arg("--vert")
            .arg(&vert)
            .arg("--frag")
            .arg(&frag)
            .arg("--scene")
            .arg(&size)
            .args(extra)
            .output()
            .unwrap()
    };
    let out = render(&["-o".as_ref(), png.as_os_str()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let written = halfway_run::image::Image::load_png(&png).unwrap();
    assert_eq!((written.width, written.height), (32, 32));
    // The image it wrote is its own golden; a black one of the same size is not.
    let out = render(&["--golden".as_ref(), png.as_os_str()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let black = dir.path().join("black.png");
    halfway_run::image::Image::<u8>::new(32, 32)
        .save_png(&black)
        .unwrap();
    let out = render(&["--golden".as_ref(), black.as_os_str()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("LSB") && stderr.contains("diff.png"),
        "{stderr}"
    );
}

/// The GL check of a user's pair: GL draws the original, lavapipe the translation. The pair
/// written `highp` agrees within 1 LSB; its `mediump` original does not at 0 LSB, since Mesa's
/// GL ES honours `mediump` and halfway computes in f32 (README, "The GL oracle").
#[test]
fn smoke_user_pair_matches_gl() {
    let (dir, vert, frag) = user_pair();
    let text = std::fs::read_to_string(&frag).unwrap();
    let highp = dir.path().join("wrap_highp.frag");
    std::fs::write(&highp, text.replace("mediump", "highp")).unwrap();
    let rendered = Program::from_files(&vert, &highp)
        .unwrap()
        .scene(scene(64))
        .render()
        .unwrap();
    rendered.assert_matches_gl(1);
    let mediump = Program::from_files(&vert, &frag)
        .unwrap()
        .scene(scene(64))
        .render()
        .unwrap();
    let why = mediump.check_matches_gl(0).unwrap_err();
    assert!(why.contains("MISMATCH"), "{why}");
    let canonical = Program::canonical(Canonical::BlinnPhong)
        .scene(scene(32))
        .render()
        .unwrap();
    assert!(canonical.check_matches_gl(1).is_err());
}

/// `halfway smoke --gl`: the GL oracle from the CLI. The `highp` pair passes at the default
/// 1 LSB; the `mediump` original fails at 0 with the reason, exit status 1.
#[test]
fn smoke_cli_gl_holds_a_legacy_pair_to_gls_drawing() {
    let (dir, vert, frag) = user_pair();
    let size = dir.path().join("small.toml");
    std::fs::write(&size, "width = 64\nheight = 64\n").unwrap();
    let text = std::fs::read_to_string(&frag).unwrap();
    let highp = dir.path().join("wrap_highp.frag");
    std::fs::write(&highp, text.replace("mediump", "highp")).unwrap();
    let smoke = |frag: &std::path::Path, gl: &[&str]| {
        crate::halfway()
            .env("XDG_RUNTIME_DIR", std::env::temp_dir())
            .arg("smoke")
            .args([&vert, frag])
            .arg("--scene")
            .arg(&size)
            .arg("--gl")
            .args(gl)
            .output()
            .unwrap()
    };
    let out = smoke(&highp, &[]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("ok: GL draws the original sources alike"),
        "{stdout}"
    );
    let out = smoke(&frag, &["0"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("GL draws the original sources alike") && stderr.contains("MISMATCH"),
        "{stderr}"
    );
}

/// `Program::uniform_block`: the whole block as a host lays it out (here by hand, from std140's
/// rules; the runner's writer must give the same bytes) draws the picture the same values give by name; one value moved
/// in the bytes changes it; a block of the wrong size or place is refused with the reason.
#[test]
fn smoke_a_hosts_uniform_block_bytes_draw_like_the_same_values_by_name() {
    use halfway_run::uniforms::{self, ClipDepth};
    let dir = tempfile::tempdir().unwrap();
    let mut paths = Vec::new();
    let mut sources = Vec::new();
    for name in ["blinn_phong.vert", "blinn_phong.frag"] {
        let path = dir.path().join(name);
        let text = halfway::shaders::find(name).unwrap().text;
        std::fs::write(&path, text).unwrap();
        sources.push(halfway::Source::new(path.to_string_lossy(), text));
        paths.push(path);
    }
    let (v, f) =
        halfway::parse_pair(&sources[0], &sources[1], &halfway::FrontOptions::new()).unwrap();
    let blocks = uniforms::program_blocks(&[v.interface(), f.interface()]).unwrap();
    assert_eq!(blocks.len(), 1);
    let block = &blocks[0];
    let scene = scene(48);
    // The bytes a host lays out by hand from std140's rules (`BLINN_PHONG_STD140`), not with
    // the runner's writer, which must agree with them.
    let clip = ClipDepth::MinusOneToOne;
    let mut bytes = vec![0u8; crate::uniform_layout::BLINN_PHONG_BLOCK_SIZE];
    for &(name, offset) in crate::uniform_layout::BLINN_PHONG_STD140 {
        let value = uniforms::value(&scene, name, clip).unwrap();
        let laid = crate::uniform_layout::value_bytes(&value);
        bytes[offset as usize..offset as usize + laid.len()].copy_from_slice(&laid);
    }
    let written = &uniforms::uniform_buffers(&scene, &blocks, clip).unwrap()[0].bytes;
    assert_eq!(
        written, &bytes,
        "the runner's uniform bytes are not std140's"
    );
    let program = || {
        Program::from_files(&paths[0], &paths[1])
            .unwrap()
            .scene(scene.clone())
    };
    let by_name = program().render().unwrap();
    let by_bytes = program()
        .uniform_block(block.set, block.binding, bytes.clone())
        .render()
        .unwrap();
    by_bytes.assert_no_validation_messages().assert_finite();
    assert_eq!(by_bytes.image(), by_name.image());
    // The light moved to the other side, in the bytes only: another picture.
    let mut moved = bytes.clone();
    let at = 208; // lightPos.x in `BLINN_PHONG_STD140`
    moved[at..at + 4].copy_from_slice(&(-1.0f32).to_le_bytes());
    let by_moved = program()
        .uniform_block(block.set, block.binding, moved)
        .render()
        .unwrap();
    assert!(halfway_run::compare::max_lsb(by_moved.image(), by_name.image()) > 8);
    let short = program()
        .uniform_block(block.set, block.binding, bytes[..bytes.len() - 16].to_vec())
        .render()
        .unwrap_err()
        .to_string();
    assert!(short.contains("bytes were given"), "{short}");
    let elsewhere = program()
        .uniform_block(block.set, block.binding + 5, bytes.clone())
        .render()
        .unwrap_err()
        .to_string();
    assert!(
        elsewhere.contains("no uniform block at set 0, binding 5"),
        "{elsewhere}"
    );
}
