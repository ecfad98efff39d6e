//! The canonical shaders, compiled by halfway in `build.rs`, and the host code that feeds
//! them through the generated structs (no offset written by hand).

use bytemuck::Zeroable;

include!(concat!(env!("OUT_DIR"), "/halfway_shaders.rs"));

/// The classic light and material of the canonical scene (the shaders' header comments).
pub fn classic_uniforms() -> blinn_phong::HalfwayUniforms {
    let mut u = blinn_phong::HalfwayUniforms::zeroed();
    u.mode = 0;
    u.light_pos = [1.0, 1.0, 1.0];
    u.light_color = [1.0, 1.0, 1.0];
    u.light_power = 40.0;
    u.ambient_color = [0.1, 0.0, 0.0];
    u.diffuse_color = [0.5, 0.0, 0.0];
    u.spec_color = [1.0, 1.0, 1.0];
    u.shininess = 16.0;
    u.screen_gamma = 2.2;
    u
}

/// The bytes to upload into the uniform buffer at set [`blinn_phong::HalfwayUniforms::SET`],
/// binding [`blinn_phong::HalfwayUniforms::BINDING`].
pub fn uniform_bytes(u: &blinn_phong::HalfwayUniforms) -> &[u8] {
    bytemuck::bytes_of(u)
}
