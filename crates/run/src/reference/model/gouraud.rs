//! `blinn_phong_gouraud.vert`: the lighting per vertex, the body [`super::glsl`] transcribes
//! for the fragment stage, evaluated where the vertex shader evaluates it.

use super::forms::unit;
use super::glsl::{glsl_lighting, transform_vertex};
use super::io::Uniforms;
use crate::reference::real::Real;
use crate::scene::math::Mat4;
use crate::scene::{Light, Material};
use halfway::variant::Forms;

/// What `blinn_phong_gouraud.vert` writes to `color` for one vertex (object-space position
/// and normal), computed in `R`: the per-vertex colour the rasterizer then interpolates.
pub fn shade_vertex_gouraud<R: Real>(
    position_object: [f64; 3],
    normal_object: [f64; 3],
    modelview: &Mat4,
    normal_mat: &Mat4,
    light: &Light,
    material: &Material,
) -> [f64; 3] {
    shade_vertex_gouraud_with::<R>(
        position_object,
        normal_object,
        modelview,
        normal_mat,
        light,
        material,
        &Forms::default(),
    )
}

/// [`shade_vertex_gouraud`] as a variant's `HALFWAY_*` defines make the vertex shader.
pub fn shade_vertex_gouraud_with<R: Real>(
    position_object: [f64; 3],
    normal_object: [f64; 3],
    modelview: &Mat4,
    normal_mat: &Mat4,
    light: &Light,
    material: &Material,
    forms: &Forms,
) -> [f64; 3] {
    let u = Uniforms::<R>::new(light, material);
    let (vert_pos, normal) =
        transform_vertex::<R>(position_object, normal_object, modelview, normal_mat);
    glsl_lighting(unit(normal, forms), vert_pos, &u, forms).color
}
