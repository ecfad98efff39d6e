//! The whole-pipeline truth: the scene ray-cast against its *analytic* surfaces (the exact
//! sphere and the exact plane, not their triangles), shaded per pixel centre.
//!
//! A GPU image differs from this for three reasons, and the comparison tools are meant to
//! separate them: tessellation (the mesh's flat triangles and interpolated normals against
//! the exact surface; largest along silhouettes), rasterization (which pixels a triangle
//! covers; see [`AnalyticRender::interior_mask`]) and arithmetic (what the rest of
//! `reference` measures directly, in probe mode).
//!
//! Conventions, the runners' own: the camera is [`Scene::view`] (world → view space, eye at
//! the origin looking down −Z) and [`Scene::projection`] (GL perspective, y up); pixel (x, y)
//! has its centre at NDC ((2x + 1 − w)/w, (h − 2y − 1)/h), so row 0 is the top of the image;
//! the scene's model matrix is the identity, so `modelview` = `view`. A hit only counts
//! between the near and far planes, as clipping does.

use super::model::{self, ShadingInputs};
use super::real::Real;
use crate::image::Image;
use crate::scene::math;
use crate::scene::{Program, Scene};
use halfway::variant::Forms;

/// What a pixel centre's ray hits first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Surface {
    /// Nothing: the clear colour.
    Background,
    /// The ray hits the sphere first.
    Sphere,
    /// The ray hits the plane first.
    Plane,
}

/// The truth for one scene: [`render_analytic`]'s result.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalyticRender {
    /// RGBA per pixel, row 0 at the top. Covered pixels hold what the scene's shader writes
    /// (gamma-corrected RGB, *unclamped*, alpha 1); the others hold `scene.background` as
    /// given (the clear colour, which the GPU stores without gamma).
    pub image: Image<f64>,
    /// Per pixel (row-major, like `image.pixels`): does the pixel centre see the sphere or the
    /// plane? Pass it as the `mask` of `compare::*` to ignore the background.
    pub covered: Vec<bool>,
    /// Per pixel: which surface the pixel centre sees.
    pub surface: Vec<Surface>,
}

impl AnalyticRender {
    /// Pixels at least `margin` pixels (Chebyshev distance) away from any change of
    /// [`Surface`]: where neither tessellation of the silhouette nor rasterization rules can
    /// change which surface a GPU draws, so a comparison there measures shading only. The
    /// UV sphere's silhouette lies within a fraction of a pixel of the true one at the
    /// canonical sizes, so a margin of 1 or 2 suffices. Includes background pixels.
    pub fn interior_mask(&self, margin: u32) -> Vec<bool> {
        let (w, h) = (self.image.width as i64, self.image.height as i64);
        let m = margin as i64;
        let at = |x: i64, y: i64| self.surface[(y * w + x) as usize];
        let mut mask = vec![false; self.surface.len()];
        for y in 0..h {
            for x in 0..w {
                let s = at(x, y);
                let mut same = true;
                'around: for yy in (y - m).max(0)..=(y + m).min(h - 1) {
                    for xx in (x - m).max(0)..=(x + m).min(w - 1) {
                        if at(xx, yy) != s {
                            same = false;
                            break 'around;
                        }
                    }
                }
                mask[(y * w + x) as usize] = same;
            }
        }
        mask
    }

    /// Combines two masks (e.g. `covered` and `interior_mask(1)`): true where both are.
    pub fn and(a: &[bool], b: &[bool]) -> Vec<bool> {
        assert_eq!(a.len(), b.len(), "masks of different sizes");
        a.iter().zip(b).map(|(&a, &b)| a && b).collect()
    }
}

/// The surface and the exact view-space varyings (position on the surface, its unit normal)
/// at the centre of pixel (x, y), or `None` for background. These are what the vertex stage
/// would hand the fragment shader if the mesh were infinitely fine, so they also serve as
/// probe-mode records for the same points.
pub fn trace_pixel(scene: &Scene, x: u32, y: u32) -> Option<(Surface, ShadingInputs)> {
    let view = scene.view();
    let proj = scene.projection();
    let (w, h) = (scene.width as f64, scene.height as f64);
    // Integer numerators keep pixel x and w−1−x exactly mirrored.
    let ndc_x = (2.0 * x as f64 + 1.0 - w) / w;
    let ndc_y = (h - 2.0 * y as f64 - 1.0) / h;
    // View-space direction through the pixel centre, scaled so that its z is −1: the ray
    // parameter t is then the view-space depth, which clipping tests against near/far.
    let dir_view = [ndc_x / proj[0][0], ndc_y / proj[1][1], -1.0];
    let inv_view = math::inverse_similarity(&view);
    let o4 = math::transform(&inv_view, [0.0, 0.0, 0.0, 1.0]);
    let d4 = math::transform(&inv_view, [dir_view[0], dir_view[1], dir_view[2], 0.0]);
    let origin = [o4[0], o4[1], o4[2]];
    let dir = [d4[0], d4[1], d4[2]];
    // look_at is a rigid motion, so world-space t equals view-space t.
    let (near, far) = (scene.camera.near, scene.camera.far);
    let in_range = |t: f64| t >= near && t <= far;

    let g = &scene.geometry;
    let mut best: Option<(f64, Surface)> = None;
    let mut consider = |t: f64, s: Surface| {
        if in_range(t) && best.is_none_or(|(bt, _)| t < bt) {
            best = Some((t, s));
        }
    };

    // Sphere at the origin: |o + t·d|² = r², i.e. a·t² + 2b·t + c = 0.
    let a = math::dot(dir, dir);
    let b = math::dot(origin, dir);
    let c = math::dot(origin, origin) - g.sphere_radius * g.sphere_radius;
    let disc = b * b - a * c;
    if disc >= 0.0 {
        let root = disc.sqrt();
        // The nearer root first; the farther one counts when the near one is clipped
        // (the camera inside the sphere, or the near plane cutting it).
        let t0 = (-b - root) / a;
        let t1 = (-b + root) / a;
        if in_range(t0) {
            consider(t0, Surface::Sphere);
        } else {
            consider(t1, Surface::Sphere);
        }
    }

    // The plane y = plane_y, |x|, |z| ≤ half size; its mesh normal is +Y from either side.
    if g.plane && dir[1] != 0.0 {
        let t = (g.plane_y - origin[1]) / dir[1];
        let px = origin[0] + t * dir[0];
        let pz = origin[2] + t * dir[2];
        if px.abs() <= g.plane_half_size && pz.abs() <= g.plane_half_size {
            consider(t, Surface::Plane);
        }
    }

    let (t, surface) = best?;
    let p = [
        origin[0] + t * dir[0],
        origin[1] + t * dir[1],
        origin[2] + t * dir[2],
    ];
    let n = match surface {
        Surface::Sphere => [
            p[0] / g.sphere_radius,
            p[1] / g.sphere_radius,
            p[2] / g.sphere_radius,
        ],
        _ => [0.0, 1.0, 0.0],
    };
    let normal_mat = math::normal_matrix(&view);
    let pv = math::transform(&view, [p[0], p[1], p[2], 1.0]);
    let nv = math::transform(&normal_mat, [n[0], n[1], n[2], 0.0]);
    let inputs = ShadingInputs {
        normal_interp: [nv[0], nv[1], nv[2]],
        vert_pos: [pv[0] / pv[3], pv[1] / pv[3], pv[2] / pv[3]],
    };
    Some((surface, inputs))
}

/// The truth for `scene`: every pixel centre ray-cast against the analytic sphere and plane
/// and shaded in `f64` with the scene's program.
///
/// - [`Program::BlinnPhong`]: `blinn_phong.frag` at the exact varyings.
/// - [`Program::BlinnPhongGouraud`]: also the per-fragment model at the exact surface point.
///   That is the limit of Gouraud shading under infinite tessellation (the per-vertex colours
///   then sample the surface densely), so the difference from a GPU's Gouraud image is the
///   interpolation error of the colour, which is the point of comparing Gouraud at all.
/// - [`Program::Hlsl`]: `blinn_phong.hlsl`'s `PSMain` at the exact varyings.
pub fn render_analytic(scene: &Scene) -> AnalyticRender {
    render_analytic_with::<f64>(scene)
}

/// [`render_analytic`] for a program built with a variant's arithmetic `forms`: the whole
/// pipeline truth of that variant, so that a variant or a pass that changes the vertex stage
/// or the interface (Gouraud, tessellation, specialisation dropping varyings) is checked
/// against the picture, which the identical-inputs comparison cannot do (it reads the
/// program's own varyings).
pub fn render_analytic_forms(scene: &Scene, forms: &Forms) -> AnalyticRender {
    render_analytic_in::<f64>(scene, forms)
}

/// [`render_analytic`] with the shading evaluated in `R` (the ray cast stays `f64`): the
/// picture a GPU computing in `R` would draw on the exact surface, for measuring what
/// precision alone costs over a whole image.
pub fn render_analytic_with<R: Real>(scene: &Scene) -> AnalyticRender {
    render_analytic_in::<R>(scene, &Forms::default())
}

fn render_analytic_in<R: Real>(scene: &Scene, forms: &Forms) -> AnalyticRender {
    let mut image = Image::new(scene.width, scene.height);
    let n = scene.width as usize * scene.height as usize;
    let mut covered = vec![false; n];
    let mut surfaces = vec![Surface::Background; n];
    for y in 0..scene.height {
        for x in 0..scene.width {
            let i = y as usize * scene.width as usize + x as usize;
            let pixel = match trace_pixel(scene, x, y) {
                None => scene.background,
                Some((surface, inputs)) => {
                    covered[i] = true;
                    surfaces[i] = surface;
                    let c = match scene.program {
                        Program::BlinnPhong | Program::BlinnPhongGouraud => {
                            let (light, material) = (&scene.light, &scene.material);
                            model::shade_fragment_with::<R>(&inputs, light, material, forms).color
                        }
                        Program::Hlsl => {
                            let (light, material) = (&scene.light, &scene.material);
                            model::shade_hlsl_with::<R>(&inputs, light, material, forms).color
                        }
                    };
                    [c[0], c[1], c[2], 1.0]
                }
            };
            image.set(x, y, pixel);
        }
    }
    AnalyticRender {
        image,
        covered,
        surface: surfaces,
    }
}
