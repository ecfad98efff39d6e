//! The canonical shaders' lighting, transcribed operation by operation.
//!
//! Each function below follows one shader's source line by line: the same built-ins
//! (`normalize`, `reflect`, `pow`, `max`, `saturate`), the same association of every `*`,
//! `/` and `+` (GLSL and HLSL evaluate left to right), the same branches. That is what makes
//! the generic parameter meaningful: evaluated in `f32` the functions round exactly where a
//! GPU that honours IEEE order rounds, in [`half::f16`] they show what `mediump` costs, and in
//! `f64` they are the truth the other two are measured against. Where a GPU compiler is
//! allowed to differ (reassociating the scalar factors of `diffuseColor * lambertian *
//! lightColor * lightPower / distance`, fusing multiply-adds, approximating `pow`), this code
//! keeps the written order; see [`super::real`] for the rounding rules.
//!
//! Inputs and outputs are `f64`: inputs are rounded into `R` where the shader receives them
//! (uniforms, varyings), results are widened back exactly.

use super::real::Real;
use super::vec3::{self, V3};
use crate::scene::math::Mat4;
use crate::scene::{Light, Material, Specular};
use halfway::variant::{Forms, Gamma, Guard, Normalize, SpecularPower};
use serde::{Deserialize, Serialize};

/// The fragment shader's varyings, in view space (the eye at the origin, looking down −Z):
/// exactly what `blinn_phong.vert` writes and `blinn_phong.frag` reads (`normalInterp`,
/// `vertPos`), and what `blinn_phong.hlsl`'s `VSMain` writes to `normal` and `viewPos`.
/// `normal_interp` need not be unit length: the fragment shader normalizes it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShadingInputs {
    /// The interpolated normal, as the fragment stage receives it (not renormalized).
    pub normal_interp: [f64; 3],
    /// The interpolated view-space position.
    pub vert_pos: [f64; 3],
}

/// One evaluation of the lighting, with its intermediate terms (widened to `f64`) so that a
/// mismatch can be traced to the term that caused it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Shade {
    /// `lambertian` (GLSL) / `diffuseIntensity` (HLSL): max(N·L, 0).
    pub lambertian: f64,
    /// `specular` (GLSL) / `specularIntensity` (HLSL): the highlight before colour and
    /// falloff; 0 where N·L ≤ 0.
    pub specular: f64,
    /// `colorLinear`: ambient + diffuse + specular, before gamma. May exceed 1.
    pub linear: [f64; 3],
    /// `colorGammaCorrected` / `color`: `pow(colorLinear, 1/screenGamma)`, the RGB the shader
    /// writes (its alpha is 1). Unclamped: an 8-bit attachment clamps it to [0, 1].
    pub color: [f64; 3],
}

/// The uniforms of `blinn_phong.frag` / `blinn_phong_gouraud.vert`, rounded into `R` once, as
/// uploading them to a `float` of that precision does.
struct Uniforms<R> {
    phong: bool,
    light_pos: V3<R>,
    light_color: V3<R>,
    light_power: R,
    /// HLSL only: `PointLight.specularPower`.
    specular_power: R,
    ambient: V3<R>,
    diffuse: V3<R>,
    specular: V3<R>,
    shininess: R,
    screen_gamma: R,
}

impl<R: Real> Uniforms<R> {
    fn new(light: &Light, material: &Material) -> Self {
        Uniforms {
            phong: material.specular_model == Specular::Phong,
            light_pos: vec3::lift(light.position),
            light_color: vec3::lift(light.color),
            light_power: R::from_f64(light.power),
            specular_power: R::from_f64(light.specular_power),
            ambient: vec3::lift(material.ambient),
            diffuse: vec3::lift(material.diffuse),
            specular: vec3::lift(material.specular),
            shininess: R::from_f64(material.shininess),
            screen_gamma: R::from_f64(material.screen_gamma),
        }
    }
}

/// The body shared by `blinn_phong.frag` (from `vec3 lightDir = ...` on) and
/// `blinn_phong_gouraud.vert` (from its `vec3 lightDir = ...` on): the two shaders carry the
/// same lines, so one transcription serves both. `normal` is already normalized. `forms` are
/// the variant's choices among the shaders' `HALFWAY_*` forms (`Forms::default()` is the
/// canonical code).
fn glsl_lighting<R: Real>(normal: V3<R>, vert_pos: V3<R>, u: &Uniforms<R>, forms: &Forms) -> Shade {
    if forms.guard.is_stable() {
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
    let color = match forms.gamma {
        Gamma::Pow => vec3::pow(linear, R::one() / u.screen_gamma),
        Gamma::Sqrt => linear.map(R::sqrt),
        // HALFWAY_GAMMA_LINEAR: the shader writes the linear colour; the sRGB attachment
        // encodes it (the comparison applies the encoding to this reference).
        Gamma::Srgb => linear,
    };
    Shade {
        lambertian: lambertian.to_f64(),
        specular: specular.to_f64(),
        linear: vec3::lower(linear),
        color: vec3::lower(color),
    }
}

/// The shaders' `SAFE_*` floors and bounds (`HALFWAY_STABLE`, sized for f16 with
/// `HALFWAY_FP16_SAFE`).
struct Safe<R> {
    tiny: R,
    half_floor: R,
    /// `SAFE_BOUND`, `SAFE_CLAMP`, `SAFE_PAIR`, `SAFE_FACTOR`: `None` where the code leaves
    /// the value (f32 bounds the colours' products, f16 the colours as well).
    color: Option<R>,
    clamp: Option<R>,
    pair: Option<R>,
    factor: Option<R>,
}

impl<R: Real> Safe<R> {
    fn new(guard: Guard) -> Safe<R> {
        let r = R::from_f64;
        if guard == Guard::Fp16Safe {
            let tiny = r(2f64.powi(-14));
            Safe {
                tiny,
                half_floor: tiny,
                color: Some(r(255.0)),
                clamp: Some(r(65504.0)),
                pair: Some(r(255.0)),
                factor: Some(r(85.0)),
            }
        } else {
            Safe {
                // `2.3509887e-38`, 2^-125, as the shader's literal rounds.
                tiny: r(f64::from(2.350_988_7e-38_f32)),
                half_floor: r(f64::from(1e-30_f32)),
                color: None,
                clamp: None,
                pair: Some(r(65504.0)),
                factor: None,
            }
        }
    }
}

/// `min(x, bound)` where the shader clamps, `x` where it does not.
fn bounded<R: Real>(x: R, bound: Option<R>) -> R {
    bound.map_or(x, |b| x.min(b))
}

/// The same body under `HALFWAY_STABLE`: the falloff from the largest component (at least
/// 0.01) without squaring the distance, the light vector normalised from its scaled form, the
/// power at most 65504 and the colours (f16) or their products (f32) bounded, the scalar factors multiplied
/// first, the guarded power, the linear colour clamped to [0, 65504]; with
/// `HALFWAY_FP16_SAFE` the f16-sized bounds and the highlight from |N × H|² / (1 + N·H).
fn glsl_lighting_stable<R: Real>(
    normal: V3<R>,
    vert_pos: V3<R>,
    u: &Uniforms<R>,
    forms: &Forms,
) -> Shade {
    let safe = Safe::<R>::new(forms.guard);
    let big = R::from_f64(65504.0);
    let light_dir = vec3::sub(u.light_pos, vert_pos);
    let reach = max_abs(light_dir).max(R::from_f64(0.01));
    let inverse_reach = R::one() / reach;
    let scaled = vec3::scale(light_dir, inverse_reach);
    let scaled2 = vec3::dot(scaled, scaled);
    // One inverse length for the light vector and the falloff's 1 / max(|scaled|², 1).
    let inverse_length = inverse_length(scaled2, forms.guard);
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
        } else if forms.guard == Guard::Fp16Safe {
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
    let color = match forms.gamma {
        Gamma::Pow => vec3::pow(linear, R::one() / u.screen_gamma),
        Gamma::Sqrt => linear.map(R::sqrt),
        Gamma::Srgb => linear,
    };
    Shade {
        lambertian: lambertian.to_f64(),
        specular: specular.to_f64(),
        linear: vec3::lower(linear),
        color: vec3::lower(color),
    }
}

/// The shaders' `GUARDED_POWER(x, s)`: x^0 is 1, the base at most 1; 0^s is 0 as pow,
/// Schlick's form and the squarings give it, and by a test of x only for exp2(s · log2 x).
fn guarded_power<R: Real>(x: R, s: R, forms: &Forms) -> R {
    if s > R::zero() {
        if x > R::zero() || !matches!(forms.specular_power, SpecularPower::Exp2) {
            specular_power(x.min(R::one()), s, forms)
        } else {
            R::zero()
        }
    } else {
        R::one()
    }
}

/// The GLSL shaders' `INVERSE_LENGTH(q)`, 1 / √q for a length² q: f32 floors q at 2^-126
/// (a zero vector stays zero without a comparison); `HALFWAY_FP16_SAFE` gives 0 at or below
/// the largest f32 subnormal, which f16 rounds to 0.
fn inverse_length<R: Real>(q: R, guard: Guard) -> R {
    if guard == Guard::Fp16Safe {
        if q > largest_subnormal() {
            q.inverse_sqrt()
        } else {
            R::zero()
        }
    } else {
        q.max(smallest_normal()).inverse_sqrt()
    }
}

/// `HALFWAY_FP16_SAFE`'s `halfLobe(n, h, s)`: (N·H)^s from t = 1 − N·H = |N × H|² / (1 + N·H)
/// (Filament's half-precision lobe), never forming N·H again; in the variant's specular form.
fn half_lobe<R: Real>(n: V3<R>, h: V3<R>, s: R, forms: &Forms) -> R {
    // `!(s > 0.0)`, `!(nh > 0.0)`: a NaN takes the guarded value, as in GUARDED_POWER.
    let positive = |x: R| x.partial_cmp(&R::zero()) == Some(std::cmp::Ordering::Greater);
    if !positive(s) {
        return R::one();
    }
    let nh = vec3::dot(n, h);
    if !positive(nh) {
        return R::zero();
    }
    let c = vec3::cross(n, h);
    let t = (vec3::dot(c, c) / (R::one() + nh)).min(R::one());
    let r = R::from_f64;
    match forms.specular_power {
        SpecularPower::Schlick => (R::one() - t) / (s * t + (R::one() - t)),
        SpecularPower::Squaring => {
            let k = s.to_f64().log2().round().max(0.0) as u32;
            R::one() - (0..k).fold(t, |u, _| u * (r(2.0) - u))
        }
        SpecularPower::Pow | SpecularPower::Exp2 => {
            if t < r(0.5) {
                // log(1 − t) = −2 atanh(u), u = t / (2 − t), by four terms of its series.
                let u = t / (r(2.0) - t);
                let u2 = u * u;
                let series = R::one()
                    + u2 * (r(f64::from(0.333_333_34_f32))
                        + u2 * (r(0.2) + u2 * r(f64::from(0.142_857_15_f32))));
                let lnx = r(-2.0) * u * series;
                (s * (lnx * r(f64::from(std::f32::consts::LOG2_E)))).exp2()
            } else {
                specular_power(R::one() - t, s, forms)
            }
        }
    }
}

/// The shaders' `1.1754942e-38`, the largest f32 subnormal: `x >` it means x is a normal f32
/// (in f16 it rounds to 0, and the test is x > 0).
fn largest_subnormal<R: Real>() -> R {
    R::from_f64(f64::from(f32::from_bits(0x007f_ffff)))
}

/// The shaders' `1.1754944e-38`, 2^-126, the smallest normal f32.
fn smallest_normal<R: Real>() -> R {
    R::from_f64(f64::from(f32::MIN_POSITIVE))
}

/// The largest absolute component.
fn max_abs<R: Real>(v: V3<R>) -> R {
    let a = |x: R| x.max(-x);
    a(v[0]).max(a(v[1])).max(a(v[2]))
}

/// `HALFWAY_STABLE`'s `safeUnit(v)`: scaled by 4 / the largest component; at or below
/// `SAFE_TINY` (2^-125, or f16's 2^-14 with `HALFWAY_FP16_SAFE`) it is the zero vector, and
/// zero stays zero.
fn safe_unit<R: Real>(v: V3<R>, guard: Guard) -> V3<R> {
    let m = max_abs(v);
    // Branch-free in the shaders: the scale is 0 for a small vector, and |w|² is floored at 1
    // (a scaled vector's is at least 16).
    let k = if m > Safe::<R>::new(guard).tiny {
        R::from_f64(4.0) / m
    } else {
        R::zero()
    };
    let w = vec3::scale(v, k);
    vec3::scale(w, vec3::dot(w, w).max(R::one()).inverse_sqrt())
}

/// The shaders' `unit(v)`: `normalize(v)`, or `v * inversesqrt(dot(v, v))` with
/// `HALFWAY_NORM_RSQRT`. (The two agree here: [`vec3::normalize`] already follows the
/// inverse-square-root form that Mesa lowers `normalize` to.)
fn unit<R: Real>(v: V3<R>, forms: &Forms) -> V3<R> {
    if forms.guard.is_stable() {
        return safe_unit(v, forms.guard);
    }
    match forms.normalize {
        Normalize::InverseSqrt => vec3::scale(v, vec3::dot(v, v).inverse_sqrt()),
        Normalize::Normalize | Normalize::NoRenormalize => vec3::normalize(v),
    }
}

/// The shaders' `specularPower(x, s)` in the variant's form.
fn specular_power<R: Real>(x: R, s: R, forms: &Forms) -> R {
    match forms.specular_power {
        SpecularPower::Pow => x.pow(s),
        SpecularPower::Exp2 => (s * x.log2()).exp2(),
        SpecularPower::Schlick => x / (s - s * x + x),
        SpecularPower::Squaring => {
            // The host defines HALFWAY_SPEC_SQUARINGS = log2(s) only where s is 2^k
            // (`halfway::variant::squarings`); the same k here.
            let k = s.to_f64().log2().round().max(0.0) as u32;
            (0..k).fold(x, |p, _| p * p)
        }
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
fn transform_vertex<R: Real>(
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
/// takes one form off the canonical code, `HALFWAY_STABLE` (`Guard::Stable`); the host
/// refuses every other variant for it (`Variant::apply`), so the other forms are not read.
pub fn shade_hlsl_with<R: Real>(
    inputs: &ShadingInputs,
    light: &Light,
    material: &Material,
    forms: &Forms,
) -> Shade {
    if forms.guard.is_stable() {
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
    let k = if m > Safe::<R>::new(Guard::Stable).tiny {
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

/// `blinn_phong.frag` in `f64` for every record: the truth for probe-mode comparisons, where
/// a runner feeds the shader chosen varyings and reads back its output per record.
pub fn shade_records(
    records: &[ShadingInputs],
    light: &Light,
    material: &Material,
) -> Vec<[f64; 3]> {
    records
        .iter()
        .map(|r| shade_fragment::<f64>(r, light, material))
        .collect()
}

/// `blinn_phong.hlsl`'s `PSMain` in `f64` for every record (see [`shade_records`]).
pub fn shade_records_hlsl(
    records: &[ShadingInputs],
    light: &Light,
    material: &Material,
) -> Vec<[f64; 3]> {
    records
        .iter()
        .map(|r| shade_hlsl::<f64>(r, light, material))
        .collect()
}

/// A float type chosen at run time (e.g. from a CLI flag), for callers that cannot name `R`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Precision {
    /// The truth.
    #[default]
    F64,
    /// `highp` / 32-bit IEEE.
    F32,
    /// `mediump` computed in 16 bits.
    F16,
}

impl Precision {
    /// Every precision, in reporting order.
    pub const ALL: [Precision; 3] = [Precision::F64, Precision::F32, Precision::F16];

    /// The precision's name in reports (`f64`, `f32`, `f16`).
    pub fn name(self) -> &'static str {
        match self {
            Precision::F64 => f64::NAME,
            Precision::F32 => f32::NAME,
            Precision::F16 => half::f16::NAME,
        }
    }

    /// [`shade_fragment`] in this precision.
    pub fn shade_fragment(
        self,
        inputs: &ShadingInputs,
        light: &Light,
        material: &Material,
    ) -> [f64; 3] {
        match self {
            Precision::F64 => shade_fragment::<f64>(inputs, light, material),
            Precision::F32 => shade_fragment::<f32>(inputs, light, material),
            Precision::F16 => shade_fragment::<half::f16>(inputs, light, material),
        }
    }

    /// [`shade_hlsl`] in this precision.
    pub fn shade_hlsl(
        self,
        inputs: &ShadingInputs,
        light: &Light,
        material: &Material,
    ) -> [f64; 3] {
        match self {
            Precision::F64 => shade_hlsl::<f64>(inputs, light, material),
            Precision::F32 => shade_hlsl::<f32>(inputs, light, material),
            Precision::F16 => shade_hlsl::<half::f16>(inputs, light, material),
        }
    }
}

impl std::fmt::Display for Precision {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
