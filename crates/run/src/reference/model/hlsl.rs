//! `blinn_phong.hlsl`'s `PSMain` (with `GetPointLight` inlined), canonical and under
//! `HALFWAY_STABLE`, the one form the HLSL shader takes.

use super::forms::{max_abs, smallest_normal, Safe};
use super::io::{Shade, ShadingInputs, Uniforms};
use crate::reference::real::Real;
use crate::reference::vec3::{self, V3};
use crate::scene::{Light, Material};
use halfway::variant::{Forms, Robustness};

/// `blinn_phong.hlsl`'s `PSMain` (with `GetPointLight` inlined), evaluated in `R`, with its
/// intermediate terms. The host's mapping of the scene onto the HLSL constant buffer:
/// `light.diffuseColor` = `light.specularColor` = [`Light::color`], `diffusePower` =
/// [`Light::power`], `specularPower` = [`Light::specular_power`], `diffuseMaterial` =
/// [`Material::diffuse`], `specularMaterial` = [`Material::specular`], `specularHardness` =
/// [`Material::shininess`]. `inputs` are `VSMain`'s `normal` and `viewPos`.
pub fn shade_hlsl_detail<R: Real>(
    inputs: &ShadingInputs,
    light: &Light,
    material: &Material,
) -> Shade {
    shade_hlsl_with::<R>(inputs, light, material, &Forms::default())
}

/// `blinn_phong.hlsl`'s `PSMain` as a variant's defines make it, in `R`. The HLSL shader
/// takes one form off the canonical code, `HALFWAY_STABLE` (`Robustness::Stable`); the host
/// refuses every other variant for it (`Variant::apply`), so the other forms are not read.
pub fn shade_hlsl_with<R: Real>(
    inputs: &ShadingInputs,
    light: &Light,
    material: &Material,
    forms: &Forms,
) -> Shade {
    if forms.robustness.is_stable() {
        return shade_hlsl_stable::<R>(inputs, light, material);
    }
    let u = Uniforms::<R>::new(light, material);
    let pos: V3<R> = vec3::lift(inputs.vert_pos);
    let normal = vec3::normalize(vec3::lift::<R>(inputs.normal_interp));
    let view_dir = vec3::normalize(vec3::neg(pos));

    // GetPointLight(light, input.viewPos, viewDir, normal)
    let mut diffuse = [R::zero(); 3];
    let mut specular = [R::zero(); 3];
    let mut diffuse_intensity = R::zero();
    let mut specular_intensity = R::zero();
    if u.light_power > R::zero() {
        let light_dir = vec3::sub(u.light_pos, pos);
        let distance = vec3::dot(light_dir, light_dir).sqrt(); // length(lightDir)
        let light_dir = vec3::div(light_dir, distance);
        let distance = distance * distance;

        let n_dot_l = vec3::dot(normal, light_dir);
        diffuse_intensity = saturate(n_dot_l);
        diffuse = vec3::div(
            vec3::scale(vec3::scale(u.light_color, diffuse_intensity), u.light_power),
            distance,
        );

        if n_dot_l > R::zero() {
            specular_intensity = if u.phong {
                let r = vec3::reflect(vec3::neg(light_dir), normal);
                saturate(vec3::dot(r, view_dir)).pow(u.shininess / R::from_f64(4.0))
            } else {
                let h = vec3::normalize(vec3::add(light_dir, view_dir));
                saturate(vec3::dot(normal, h)).pow(u.shininess)
            };
            specular = vec3::div(
                vec3::scale(
                    vec3::scale(u.light_color, specular_intensity),
                    u.specular_power,
                ),
                distance,
            );
        }
    }

    let linear = vec3::add(
        vec3::add(u.ambient, vec3::mul(u.diffuse, diffuse)),
        vec3::mul(u.specular, specular),
    );
    let color = vec3::pow(linear, R::one() / u.screen_gamma);
    Shade {
        lambertian: diffuse_intensity.to_f64(),
        specular: specular_intensity.to_f64(),
        linear: vec3::lower(linear),
        color: vec3::lower(color),
    }
}

/// `blinn_phong.hlsl` under `HALFWAY_STABLE`: `SafeUnit` for the normal and the view, the
/// falloff 1 / reach² / |d / reach|² (reach at least 0.01) with the light vector normalised
/// from its scaled form, `GUARDED_POWER`, the powers and the light and material colours at
/// most 65504 with the scalar factors first, the linear colour clamped to [0, 65504] (which
/// bounds the ambient colour).
fn shade_hlsl_stable<R: Real>(inputs: &ShadingInputs, light: &Light, material: &Material) -> Shade {
    let u = Uniforms::<R>::new(light, material);
    let big = R::from_f64(65504.0);
    let bound = |c: V3<R>| c.map(|x| x.min(big));
    let pos: V3<R> = vec3::lift(inputs.vert_pos);
    let normal = hlsl_safe_unit(vec3::lift::<R>(inputs.normal_interp));
    let view_dir = hlsl_safe_unit(vec3::neg(pos));

    let mut diffuse = [R::zero(); 3];
    let mut specular = [R::zero(); 3];
    let mut diffuse_intensity = R::zero();
    let mut specular_intensity = R::zero();
    if u.light_power > R::zero() {
        let light_dir = vec3::sub(u.light_pos, pos);
        let reach = max_abs(light_dir).max(R::from_f64(0.01));
        let inverse_reach = R::one() / reach;
        let scaled = vec3::scale(light_dir, inverse_reach);
        let scaled2 = vec3::dot(scaled, scaled);
        let inverse_length = scaled2.max(smallest_normal()).inverse_sqrt();
        let falloff =
            inverse_reach * inverse_reach * (inverse_length * inverse_length).min(R::one());
        let light_dir = vec3::scale(scaled, inverse_length);

        let n_dot_l = vec3::dot(normal, light_dir);
        diffuse_intensity = saturate(n_dot_l);
        diffuse = vec3::scale(
            bound(u.light_color),
            diffuse_intensity * (u.light_power.min(big) * falloff),
        );
        if n_dot_l > R::zero() {
            specular_intensity = if u.phong {
                let r = vec3::reflect(vec3::neg(light_dir), normal);
                hlsl_guarded_power(
                    saturate(vec3::dot(r, view_dir)),
                    u.shininess / R::from_f64(4.0),
                )
            } else {
                let h = vec3::add(light_dir, view_dir);
                let floor = R::from_f64(f64::from(1e-30_f32));
                let h = vec3::scale(h, vec3::dot(h, h).max(floor).inverse_sqrt());
                hlsl_guarded_power(saturate(vec3::dot(normal, h)), u.shininess)
            };
            specular = vec3::scale(
                bound(u.light_color),
                specular_intensity * (u.specular_power.min(big) * falloff),
            );
        }
    }

    let linear = vec3::add(
        vec3::add(u.ambient, vec3::mul(bound(u.diffuse), diffuse)),
        vec3::mul(bound(u.specular), specular),
    )
    .map(|x| x.max(R::zero()).min(big));
    let color = vec3::pow(linear, R::one() / u.screen_gamma);
    Shade {
        lambertian: diffuse_intensity.to_f64(),
        specular: specular_intensity.to_f64(),
        linear: vec3::lower(linear),
        color: vec3::lower(color),
    }
}

/// `blinn_phong.hlsl`'s `SafeUnit(v)`: `safe_unit` with the scale 2^(2 − e) for the largest
/// component m = 1.f · 2^e (the shader makes it from m's bits, without a division), 0 at or
/// below 2^-125.
fn hlsl_safe_unit<R: Real>(v: V3<R>) -> V3<R> {
    let m = max_abs(v);
    let k = if m > Safe::<R>::new(Robustness::Stable).tiny {
        // m.to_f64() is exact; its binary exponent is the f32's.
        let e = ((m.to_f64().to_bits() >> 52) & 0x7ff) as i32 - 1023;
        R::from_f64(2f64.powi(2 - e))
    } else {
        R::zero()
    };
    let w = vec3::scale(v, k);
    vec3::scale(w, vec3::dot(w, w).max(R::one()).inverse_sqrt())
}

/// `blinn_phong.hlsl`'s `GUARDED_POWER(x, s)` for a saturated x: x^0 is 1, pow(0, s > 0) is 0.
fn hlsl_guarded_power<R: Real>(x: R, s: R) -> R {
    if s > R::zero() {
        x.pow(s)
    } else {
        R::one()
    }
}

/// The gamma-corrected RGB `blinn_phong.hlsl`'s `PSMain` returns, computed in `R`.
pub fn shade_hlsl<R: Real>(inputs: &ShadingInputs, light: &Light, material: &Material) -> [f64; 3] {
    shade_hlsl_detail::<R>(inputs, light, material).color
}

/// HLSL's `saturate`: clamp to [0, 1].
fn saturate<R: Real>(x: R) -> R {
    x.max(R::zero()).min(R::one())
}
