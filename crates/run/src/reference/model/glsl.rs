//! `blinn_phong.vert` and `blinn_phong.frag`: the vertex stage's transform and the
//! fragment stage's lighting, whose body `blinn_phong_gouraud.vert` shares.

use super::forms::{encode_gamma, specular_power, unit};
use super::guards::glsl_lighting_stable;
use super::io::{Shade, ShadingInputs, Uniforms};
use crate::reference::real::Real;
use crate::reference::vec3::{self, V3};
use crate::scene::math::Mat4;
use crate::scene::{Light, Material};
use halfway::variant::{Forms, Normalize};

/// The body shared by `blinn_phong.frag` (from `vec3 lightDir = ...` on) and
/// `blinn_phong_gouraud.vert` (from its `vec3 lightDir = ...` on): the two shaders carry the
/// same lines, so one transcription serves both. `normal` is already normalized. `forms` are
/// the variant's choices among the shaders' `HALFWAY_*` forms (`Forms::default()` is the
/// canonical code).
pub(super) fn glsl_lighting<R: Real>(
    normal: V3<R>,
    vert_pos: V3<R>,
    u: &Uniforms<R>,
    forms: &Forms,
) -> Shade {
    if forms.robustness.is_stable() {
        return glsl_lighting_stable(normal, vert_pos, u, forms);
    }
    let light_dir = vec3::sub(u.light_pos, vert_pos);
    let distance = vec3::dot(light_dir, light_dir);
    let light_dir = unit(light_dir, forms);

    let lambertian = vec3::dot(light_dir, normal).max(R::zero());
    let mut specular = R::zero();

    if lambertian > R::zero() {
        let view_dir = unit(vec3::neg(vert_pos), forms);
        if u.phong {
            let reflect_dir = vec3::reflect(vec3::neg(light_dir), normal);
            let spec_angle = vec3::dot(reflect_dir, view_dir).max(R::zero());
            specular = specular_power(spec_angle, u.shininess / R::from_f64(4.0), forms);
        } else {
            let half_dir = unit(vec3::add(light_dir, view_dir), forms);
            let spec_angle = vec3::dot(half_dir, normal).max(R::zero());
            specular = specular_power(spec_angle, u.shininess, forms);
        }
    }

    // ambientColor + diffuseColor * lambertian * lightColor * lightPower / distance
    //              + specColor * specular * lightColor * lightPower / distance
    let term = |color: V3<R>, factor: R| {
        let v = vec3::mul(vec3::scale(color, factor), u.light_color);
        vec3::div(vec3::scale(v, u.light_power), distance)
    };
    let linear = vec3::add(
        vec3::add(u.ambient, term(u.diffuse, lambertian)),
        term(u.specular, specular),
    );
    let color = encode_gamma(linear, u.screen_gamma, forms);
    Shade {
        lambertian: lambertian.to_f64(),
        specular: specular.to_f64(),
        linear: vec3::lower(linear),
        color: vec3::lower(color),
    }
}

/// `blinn_phong.frag`'s `main`, evaluated in `R`, with its intermediate terms.
pub fn shade_fragment_detail<R: Real>(
    inputs: &ShadingInputs,
    light: &Light,
    material: &Material,
) -> Shade {
    shade_fragment_with::<R>(inputs, light, material, &Forms::default())
}

/// `blinn_phong.frag`'s `main` as a variant's `HALFWAY_*` defines make it, in `R`.
pub fn shade_fragment_with<R: Real>(
    inputs: &ShadingInputs,
    light: &Light,
    material: &Material,
    forms: &Forms,
) -> Shade {
    let u = Uniforms::<R>::new(light, material);
    let normal_interp = vec3::lift::<R>(inputs.normal_interp);
    let normal = match forms.normalize {
        Normalize::NoRenormalize => normal_interp,
        _ => unit(normal_interp, forms),
    };
    glsl_lighting(normal, vec3::lift(inputs.vert_pos), &u, forms)
}

/// The gamma-corrected RGB `blinn_phong.frag` writes to `gl_FragColor` for these varyings,
/// computed in `R` and widened to `f64`. `shade_fragment::<f64>` is the truth;
/// `shade_fragment::<f32>` is what a GPU computing in 32-bit floats in source order gives.
pub fn shade_fragment<R: Real>(
    inputs: &ShadingInputs,
    light: &Light,
    material: &Material,
) -> [f64; 3] {
    shade_fragment_detail::<R>(inputs, light, material).color
}

/// The linear (pre-gamma) colour of `blinn_phong.frag`, `colorLinear`, computed in `R`.
pub fn shade_fragment_linear<R: Real>(
    inputs: &ShadingInputs,
    light: &Light,
    material: &Material,
) -> [f64; 3] {
    shade_fragment_detail::<R>(inputs, light, material).linear
}

/// `blinn_phong.vert`'s `main` (without `gl_Position`): the varyings it hands the fragment
/// stage for one vertex, computed in `R`. `modelview` and `normal_mat` are the uniforms the
/// runners upload (`Scene::view()` and `math::normal_matrix` of it: the scene's model matrix
/// is the identity).
pub fn vertex_stage<R: Real>(
    position_object: [f64; 3],
    normal_object: [f64; 3],
    modelview: &Mat4,
    normal_mat: &Mat4,
) -> ShadingInputs {
    let (vert_pos, normal) =
        transform_vertex::<R>(position_object, normal_object, modelview, normal_mat);
    ShadingInputs {
        normal_interp: vec3::lower(normal),
        vert_pos: vec3::lower(vert_pos),
    }
}

/// `vertPos = vec3(modelview * vec4(p, 1)) / w` and `vec3(normalMat * vec4(n, 0))`, shared by
/// both GLSL vertex shaders.
pub(super) fn transform_vertex<R: Real>(
    position: [f64; 3],
    normal: [f64; 3],
    modelview: &Mat4,
    normal_mat: &Mat4,
) -> (V3<R>, V3<R>) {
    let p: V3<R> = vec3::lift(position);
    let n: V3<R> = vec3::lift(normal);
    let p4 = vec3::transform(modelview, [p[0], p[1], p[2], R::one()]);
    let vert_pos = vec3::div([p4[0], p4[1], p4[2]], p4[3]);
    let n4 = vec3::transform(normal_mat, [n[0], n[1], n[2], R::zero()]);
    (vert_pos, [n4[0], n4[1], n4[2]])
}
