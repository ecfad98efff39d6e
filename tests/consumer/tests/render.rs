//! The consumer's smoke test: the canonical pair drawn on lavapipe through `halfway_run::smoke`,
//! its uniform block filled from the generated `#[repr(C)]` struct alone. The picture must be
//! the one halfway draws from the same values by name, so a struct that put one value off
//! its offset would fail here. Needs lavapipe and the validation layer (fails without them).

use halfway_consumer::{blinn_phong, classic_uniforms, uniform_bytes};
use halfway_run::scene::{math, Scene};
use halfway_run::smoke::Program;
use halfway_run::uniforms::{projection, ClipDepth};

const VERT: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../shaders/blinn_phong.vert"
);
const FRAG: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../shaders/blinn_phong.frag"
);

/// The first `N` columns of a column-major f64 matrix, as the struct stores them (std140:
/// every column padded to 4 floats).
fn columns<const N: usize>(m: &math::Mat4) -> [[f32; 4]; N] {
    std::array::from_fn(|c| std::array::from_fn(|r| m[c][r] as f32))
}

fn small() -> Scene {
    Scene {
        width: 64,
        height: 64,
        ..Scene::default()
    }
}

#[test]
fn the_generated_struct_fills_the_uniform_block_of_a_smoke_test() {
    let scene = small();
    let mut u = classic_uniforms();
    let view = scene.view();
    u.projection = columns(&projection(&scene, ClipDepth::MinusOneToOne));
    u.modelview = columns(&view);
    u.normal_mat = columns(&math::normal_matrix(&view));
    let (set, binding) = (
        blinn_phong::HalfwayUniforms::SET,
        blinn_phong::HalfwayUniforms::BINDING,
    );
    let program = || Program::from_files(VERT, FRAG).unwrap().scene(small());
    let by_struct = program()
        .uniform_block(set, binding, uniform_bytes(&u))
        .render()
        .unwrap();
    by_struct
        .assert_no_validation_messages()
        .assert_finite()
        .assert_paths_agree();
    // The same scene's values by name (halfway's own layout of the block).
    let by_name = program().render().unwrap();
    assert_eq!(by_struct.image(), by_name.image());
    // A light elsewhere, through the struct only, is another picture.
    u.light_pos = [-1.0, 1.0, 1.0];
    let moved = program()
        .uniform_block(set, binding, uniform_bytes(&u))
        .render()
        .unwrap();
    assert!(halfway_run::compare::max_lsb(moved.image(), by_name.image()) > 8);
}
