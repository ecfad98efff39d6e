//! The texture lookups the lowering rewrites, drawn by GL and by lavapipe on the generated
//! textures (a module of `gl.rs`).

use super::*;
use halfway_run::texture::{Texture, TextureKind};

/// The generated texture has its full chain (32 down to 1), each level its own blue (what
/// `assert_mip_levels_seen` counts), each cube face its own texels.
#[test]
fn generated_texture_has_distinct_levels_and_faces() {
    let t = Texture::generated(TextureKind::Cube, "env");
    assert_eq!(t.level_count(), 6);
    for (level, faces) in t.levels.iter().enumerate() {
        let s = t.level_size(level as u32) as usize;
        assert_eq!(s, 32 >> level);
        assert_eq!(faces.len(), 6);
        assert!(faces.iter().all(|f| f.len() == s * s * 4));
        for (i, a) in faces.iter().enumerate() {
            for b in &faces[i + 1..] {
                assert_ne!(a, b, "two faces of level {level} are equal");
            }
        }
    }
    let blues: Vec<u8> = t.levels.iter().map(|l| l[0][2]).collect();
    assert_eq!(blues, [20, 60, 100, 140, 180, 220]);
}

/// The pattern depends on the sampler's name (two samplers swapped would show) and on
/// nothing else (both runners generate the same bytes).
#[test]
fn generated_texture_depends_on_the_name_only() {
    let a = Texture::generated(TextureKind::TwoD, "a");
    assert_ne!(
        a.levels[0],
        Texture::generated(TextureKind::TwoD, "b").levels[0]
    );
    assert_eq!(a, Texture::generated(TextureKind::TwoD, "a"));
}

/// An array of samplers is refused by the GL runner, located at its declaration: never a
/// silent black texture.
#[test]
fn sampler_array_is_a_located_refusal() {
    let frag = "precision highp float;\nvarying vec2 uv;\nuniform sampler2D tex[2];\nvoid main() { gl_FragColor = texture2D(tex[0], uv) + texture2D(tex[1], uv); }\n";
    // The GL runner alone (halfway's lowering refuses sampler arrays too, first, in a
    // cross-check; that is the lowering's test): this is the GL runner's refusal.
    use halfway_run::feed::{Geometry, SceneFeed};
    use halfway_run::gl::GlShader;
    let vert = "attribute vec3 position;\nvarying vec2 uv;\nvoid main() { uv = position.xy; gl_Position = vec4(position, 1.0); }\n";
    let scene = small_scene(16, 16);
    let geometry = Geometry::full_screen_quad();
    let feed =
        SceneFeed::new(&scene, halfway_run::ClipDepth::MinusOneToOne).with_geometry(&geometry);
    let drawn = halfway_run::gl::render(
        GlShader {
            file: "tex.vert",
            text: vert,
        },
        GlShader {
            file: "tex.frag",
            text: frag,
        },
        &feed,
        false,
        &geometry,
        &scene,
    );
    match drawn {
        Err(halfway_run::Error::Shader(d)) => {
            assert_eq!(d.0[0].line_col(frag), Some((3, 19)), "{}", d.0[0].message);
            assert!(
                d.0[0].message.contains("no arrays of samplers"),
                "{}",
                d.0[0].message
            );
        }
        other => panic!("expected a located refusal, got {other:?}"),
    }
}

/// The generated textures code each mip level in blue, `40·level + 20`, which nothing else in
/// a texel changes: a pixel whose blue lies between two levels' blues blended those two. So
/// the lowest and the highest blue of GL's image bound the levels it sampled, and they must
/// span at least `levels` of them, or a lost bias or `Lod` could not show in the comparison.
/// (Counting distinct blues cannot say this: two levels blended at varying weights already
/// give dozens.) The background, the clear colour, is left out.
fn assert_mip_levels_seen(report: &CrosscheckReport, levels: u32) {
    let blue = |level: u32| 40 * level + 20;
    let background = Scene::default()
        .background
        .map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8);
    let blues: Vec<u32> = report
        .gl_image
        .pixels
        .iter()
        .filter(|p| **p != background)
        .map(|p| p[2] as u32)
        .collect();
    let (low, high) = (*blues.iter().min().unwrap(), *blues.iter().max().unwrap());
    // A level took part where a blue is more than one code past its neighbour's (a blend's
    // rounding moves a level's own blue by at most one).
    let lowest = (0..6).find(|&l| l == 5 || low + 1 < blue(l + 1)).unwrap();
    let highest = (0..6)
        .rev()
        .find(|&l| l == 0 || high > blue(l - 1) + 1)
        .unwrap();
    assert!(
        highest + 1 >= lowest + levels,
        "GL's image shows blues {low}..{high}: levels {lowest} to {highest}, fewer than {levels} mip levels sampled"
    );
}

const TEXTURED_QUAD: &str = "precision highp float;\nvarying vec2 uv;\nuniform sampler2D tex;\n";

/// `texture2D` on the full-screen quad, the coordinates scaled past 1 (GL's repeat wrap)
/// so that the 32-texel texture is minified: every pixel blends level 1 into level 0.
#[test]
fn texture_2d() {
    let frag = format!(
        "{TEXTURED_QUAD}void main() {{ gl_FragColor = texture2D(tex, uv * 2.5 - 0.25); }}\n"
    );
    let report = check(None, &frag, "", small_scene(64, 64));
    assert_match(
        "`texture2D` (repeat wrap, minified across levels 0–1)",
        &report,
    );
    let level_0_blue = 20;
    assert!(
        report.gl_image.pixels.iter().all(|p| p[2] > level_0_blue),
        "GL sampled level 0 alone: no mipmapping was compared"
    );
}

/// `texture2D` with a bias growing across the image to 1.5: levels 0 to 2 blended.
#[test]
fn texture_2d_bias() {
    let frag = format!(
        "{TEXTURED_QUAD}void main() {{ gl_FragColor = texture2D(tex, uv * 2.0, 1.5 * uv.x); }}\n"
    );
    let report = check(None, &frag, "", small_scene(64, 64));
    assert_match("`texture2D` with bias (0 to 1.5 across the image)", &report);
    assert_mip_levels_seen(&report, 3);
}

/// The coordinates of the projective tests: s and t over a q that varies across the image.
const PROJ_VEC3: &str = "vec3(uv * 3.0, 1.0 + uv.y)";
const PROJ_VEC4: &str = "vec4(uv * 3.0, 7.0, 1.0 + uv.x)";

/// A perspective division feeding texture coordinates is where GL's and lavapipe's
/// drawings of the same shader differ by up to 2 LSB on 2 % of the pixels: the same 2 LSB
/// appear with the division written out (`texture2D(tex, p.xy / p.z)`), which the
/// `texture_2d_proj_is_the_division_on_both_sides` test shows draws exactly what
/// `texture2DProj` draws, on each side. So the bound of the two projective tests is 2 LSB,
/// and what is proven about the lowering is that exact equality.
const PROJ_TOLERANCE_LSB: u32 = 2;

/// `texture2DProj` with a `vec3`: s and t divided by the third component.
#[test]
fn texture_2d_proj_vec3() {
    let frag = format!(
        "{TEXTURED_QUAD}void main() {{ gl_FragColor = texture2DProj(tex, {PROJ_VEC3}); }}\n"
    );
    let report = check_within(
        None,
        &frag,
        "",
        small_scene(64, 64),
        false,
        PROJ_TOLERANCE_LSB,
    );
    assert_match("`texture2DProj`, `vec3` (q varies)", &report);
    assert_mip_levels_seen(&report, 2);
}

/// `texture2DProj` with a `vec4` and a bias: divided by the fourth component, the third
/// ignored (a lowering that divided by z would sample elsewhere).
#[test]
fn texture_2d_proj_vec4() {
    let frag = format!(
        "{TEXTURED_QUAD}void main() {{ gl_FragColor = texture2DProj(tex, {PROJ_VEC4}, 0.5); }}\n"
    );
    let report = check_within(
        None,
        &frag,
        "",
        small_scene(64, 64),
        false,
        PROJ_TOLERANCE_LSB,
    );
    assert_match("`texture2DProj`, `vec4`, with bias", &report);
    assert_mip_levels_seen(&report, 2);
}

/// `texture2DProj(tex, p)` is `texture2D(tex, p.xy / p.z)` (vec3) and
/// `texture2D(tex, p.xy / p.w, bias)` (vec4) by ESSL 1.00 §8.7: GL's drawing of each Proj
/// form equals GL's drawing of the division written out, and halfway's translation of it
/// drawn on lavapipe equals the translation of the division, pixel for pixel.
#[test]
fn texture_2d_proj_is_the_division_on_both_sides() {
    for (proj, division) in [
        (
            format!("texture2DProj(tex, {PROJ_VEC3})"),
            format!("texture2D(tex, {PROJ_VEC3}.xy / {PROJ_VEC3}.z)"),
        ),
        (
            format!("texture2DProj(tex, {PROJ_VEC4}, 0.5)"),
            format!("texture2D(tex, {PROJ_VEC4}.xy / {PROJ_VEC4}.w, 0.5)"),
        ),
    ] {
        let draw = |call: &str| {
            let frag = format!("{TEXTURED_QUAD}void main() {{ gl_FragColor = {call}; }}\n");
            check_within(
                None,
                &frag,
                "",
                small_scene(64, 64),
                false,
                PROJ_TOLERANCE_LSB,
            )
        };
        let (p, d) = (draw(&proj), draw(&division));
        assert_eq!(
            max_lsb(&p.gl_image, &d.gl_image),
            0,
            "GL: {proj} vs {division}"
        );
        for (pp, dp) in p.paths.iter().zip(&d.paths) {
            assert_eq!(
                max_lsb(&pp.image, &dp.image),
                0,
                "lavapipe via {}: {proj} vs {division}",
                pp.via
            );
        }
    }
}

/// `texture2DLod` in the vertex shader (vertex texture fetch: no derivatives there), the
/// level varying over the sphere from 0 to 4, the colour interpolated to the fragments.
#[test]
fn texture_2d_lod_in_the_vertex_shader() {
    let vert = "attribute vec3 position;\nuniform mat4 projection, modelview;\nuniform sampler2D tex;\nvarying vec4 c;\nvoid main() {\n  c = texture2DLod(tex, position.xy * 0.5 + 0.5, 2.0 + 2.0 * position.y);\n  gl_Position = projection * modelview * vec4(position, 1.0);\n}\n";
    let frag = "precision highp float;\nvarying vec4 c;\nvoid main() { gl_FragColor = c; }\n";
    let report = check_within(Some(vert), frag, "", small_scene(64, 64), false, 1);
    assert_match(
        "`texture2DLod` in the vertex shader (level 0 to 4 over the sphere)",
        &report,
    );
    assert_mip_levels_seen(&report, 3);
}

const CUBE_VERT: &str = "attribute vec3 position;\nattribute vec3 normal;\nuniform mat4 projection, modelview;\nvarying vec3 n;\nvoid main() { n = normal; gl_Position = projection * modelview * vec4(position, 1.0); }\n";

/// `textureCube` by the sphere's normals: the faces the sphere shows, each tinted its own.
#[test]
fn texture_cube() {
    let frag = "precision highp float;\nvarying vec3 n;\nuniform samplerCube env;\nvoid main() { gl_FragColor = textureCube(env, n); }\n";
    let report = check_within(Some(CUBE_VERT), frag, "", small_scene(64, 64), false, 1);
    assert_match("`textureCube` (sphere normals)", &report);
}

/// `textureCube` with a bias of 2: levels 2 and 3 of each face.
#[test]
fn texture_cube_bias() {
    let frag = "precision highp float;\nvarying vec3 n;\nuniform samplerCube env;\nvoid main() { gl_FragColor = textureCube(env, n, 2.0); }\n";
    let report = check_within(Some(CUBE_VERT), frag, "", small_scene(64, 64), false, 1);
    assert_match("`textureCube` with bias 2", &report);
    assert_mip_levels_seen(&report, 2);
}

/// Two samplers at once, one in each stage's list: each name gets its own texture on both
/// sides (swapped bindings would show).
#[test]
fn two_samplers() {
    let frag = "precision highp float;\nvarying vec2 uv;\nuniform sampler2D a;\nuniform sampler2D b;\nvoid main() { gl_FragColor = vec4(texture2D(a, uv).rg, texture2D(b, uv * 2.0).rb); }\n";
    assert_match(
        "two `sampler2D`s (each name its own texture)",
        &check(None, frag, "", small_scene(64, 64)),
    );
}
