//! The canonical GLSL lighting under `HALFWAY_STABLE` (and `HALFWAY_FP16_SAFE`): the same
//! body as [`super::glsl`]'s, with every step that can overflow, divide by zero or take a
//! NaN replaced by its guarded form.

use super::forms::{
    bounded, encode_gamma, guarded_power, half_lobe, inverse_length, max_abs, unit, Safe,
};
use super::io::{Shade, Uniforms};
use crate::reference::real::Real;
use crate::reference::vec3::{self, V3};
use halfway::variant::{Forms, Robustness};

/// The same body under `HALFWAY_STABLE`: the falloff from the largest component (at least
/// 0.01) without squaring the distance, the light vector normalised from its scaled form, the
/// power at most 65504 and the colours (f16) or their products (f32) bounded, the scalar factors multiplied
/// first, the guarded power, the linear colour clamped to [0, 65504]; with
/// `HALFWAY_FP16_SAFE` the f16-sized bounds and the highlight from |N × H|² / (1 + N·H).
pub(super) fn glsl_lighting_stable<R: Real>(
    normal: V3<R>,
    vert_pos: V3<R>,
    u: &Uniforms<R>,
    forms: &Forms,
) -> Shade {
    let safe = Safe::<R>::new(forms.robustness);
    let big = R::from_f64(65504.0);
    let light_dir = vec3::sub(u.light_pos, vert_pos);
    let reach = max_abs(light_dir).max(R::from_f64(0.01));
    let inverse_reach = R::one() / reach;
    let scaled = vec3::scale(light_dir, inverse_reach);
    let scaled2 = vec3::dot(scaled, scaled);
    // One inverse length for the light vector and the falloff's 1 / max(|scaled|², 1).
    let inverse_length = inverse_length(scaled2, forms.robustness);
    let falloff = bounded(
        bounded(u.light_power.min(big) * inverse_reach, safe.clamp) * inverse_reach,
        safe.clamp,
    ) * (inverse_length * inverse_length).min(R::one());
    let light_dir = vec3::scale(scaled, inverse_length);

    let lambertian = vec3::dot(light_dir, normal).max(R::zero());
    let mut specular = R::zero();
    if lambertian > R::zero() {
        let view_dir = unit(vec3::neg(vert_pos), forms);
        specular = if u.phong {
            let reflect_dir = vec3::reflect(vec3::neg(light_dir), normal);
            let spec_angle = vec3::dot(reflect_dir, view_dir).max(R::zero());
            guarded_power(spec_angle, u.shininess / R::from_f64(4.0), forms)
        } else if forms.robustness == Robustness::Fp16Safe {
            // halfUnit: no half vector at or below the floor.
            let h = vec3::add(light_dir, view_dir);
            let h2 = vec3::dot(h, h);
            let half_dir = if h2 > safe.half_floor {
                vec3::scale(h, h2.inverse_sqrt())
            } else {
                [R::zero(); 3]
            };
            half_lobe(normal, half_dir, u.shininess, forms)
        } else {
            // HALF_UNIT: L + V is at most 2 long, only its zero is guarded.
            let h = vec3::add(light_dir, view_dir);
            let half_dir = vec3::scale(h, vec3::dot(h, h).max(safe.half_floor).inverse_sqrt());
            let spec_angle = vec3::dot(half_dir, normal).max(R::zero());
            guarded_power(spec_angle, u.shininess, forms)
        };
    }

    let bound = |c: V3<R>| c.map(|x| bounded(x, safe.color));
    let light_color = bound(u.light_color);
    let term = |color: V3<R>, factor: R| {
        let pair = vec3::mul(bound(color), light_color).map(|x| bounded(x, safe.pair));
        vec3::scale(pair, bounded(factor * falloff, safe.factor))
    };
    let linear = vec3::add(
        vec3::add(bound(u.ambient), term(u.diffuse, lambertian)),
        term(u.specular, specular),
    )
    .map(|x| x.max(R::zero()).min(big));
    let color = encode_gamma(linear, u.screen_gamma, forms);
    Shade {
        lambertian: lambertian.to_f64(),
        specular: specular.to_f64(),
        linear: vec3::lower(linear),
        color: vec3::lower(color),
    }
}
