//! The reference (`halfway_run::reference`) and the comparison tools (`halfway_run::compare`).
//!
//! Run alone with `cargo test -p halfway-run --test run reference`;
//! add `-- --nocapture` to see the precision figures `precision_on_canonical_scene` measures.

use halfway_run::compare::{self, Stored};
use halfway_run::image::Image;
use halfway_run::reference::{self, Real, ShadingInputs, Surface};
use halfway_run::scene::{math, Light, Material, Program, Scene, Specular};
use proptest::prelude::*;
use proptest::test_runner::{FileFailurePersistence, RngSeed};

fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= tol)
}

fn gamma(c: [f64; 3]) -> [f64; 3] {
    c.map(|x| x.powf(1.0 / 2.2))
}

const EYE_AXIS: [f64; 3] = [0.0, 0.0, -2.0];

// ---------------------------------------------------------------- the model, by hand

#[test]
fn facing_the_light_hand_computed() {
    // Surface at (0,0,-2) facing the eye, light 1 unit in front of it: L = V = H = N,
    // distance² = 1, so lambertian = specular = 1 and colorLinear = a + d·P + s·P.
    let light = Light {
        position: [0.0, 0.0, -1.0],
        power: 0.5,
        ..Light::default()
    };
    let material = Material::default();
    let inputs = ShadingInputs {
        normal_interp: [0.0, 0.0, 3.0],
        vert_pos: EYE_AXIS,
    };
    let shade = reference::shade_fragment_detail::<f64>(&inputs, &light, &material);
    assert_eq!(shade.lambertian, 1.0);
    assert_eq!(shade.specular, 1.0);
    let linear = [0.1 + 0.25 + 0.5, 0.5, 0.5];
    assert!(close(shade.linear, linear, 1e-15), "{:?}", shade.linear);
    assert!(
        close(shade.color, gamma(linear), 1e-15),
        "{:?}",
        shade.color
    );
    assert_eq!(
        reference::shade_fragment_linear::<f64>(&inputs, &light, &material),
        shade.linear
    );
}

#[test]
fn light_behind_the_surface_leaves_ambient_only() {
    let light = Light {
        position: [0.0, 0.0, -4.0],
        ..Light::default()
    };
    let inputs = ShadingInputs {
        normal_interp: [0.0, 0.0, 1.0],
        vert_pos: EYE_AXIS,
    };
    for model in [Specular::BlinnPhong, Specular::Phong] {
        let material = Material {
            specular_model: model,
            ..Material::default()
        };
        let shade = reference::shade_fragment_detail::<f64>(&inputs, &light, &material);
        assert_eq!((shade.lambertian, shade.specular), (0.0, 0.0));
        assert_eq!(shade.linear, [0.1, 0.0, 0.0]);
        assert_eq!(shade.color, [0.1f64.powf(1.0 / 2.2), 0.0, 0.0]);
        let hlsl = reference::shade_hlsl_detail::<f64>(&inputs, &light, &material);
        assert_eq!(hlsl.color, shade.color);
    }
}

/// Light at `degrees` from the normal N = +Z in the yz plane, 1 unit from the surface point
/// on the eye axis (so V = N and distance² = 1).
fn light_at(degrees: f64) -> Light {
    let a = degrees.to_radians();
    Light {
        position: [0.0, a.sin(), EYE_AXIS[2] + a.cos()],
        power: 1.0,
        ..Light::default()
    }
}

#[test]
fn blinn_phong_uses_h_and_phong_uses_r() {
    // L at 40° from N = V: H is at 20° from N, R is at 40° on the other side of N.
    let light = light_at(40.0);
    let inputs = ShadingInputs {
        normal_interp: [0.0, 0.0, 1.0],
        vert_pos: EYE_AXIS,
    };
    let blinn = reference::shade_fragment_detail::<f64>(&inputs, &light, &Material::default());
    let phong_m = Material {
        specular_model: Specular::Phong,
        ..Material::default()
    };
    let phong = reference::shade_fragment_detail::<f64>(&inputs, &light, &phong_m);
    let cos = |d: f64| d.to_radians().cos();
    assert!((blinn.lambertian - cos(40.0)).abs() < 1e-14);
    assert!(
        (blinn.specular - cos(20.0).powf(16.0)).abs() < 1e-13,
        "{}",
        blinn.specular
    );
    assert!(
        (phong.specular - cos(40.0).powf(4.0)).abs() < 1e-13,
        "{}",
        phong.specular
    );
    // The two highlights are about the same size (the shader's quarter exponent), not equal.
    assert!((blinn.specular - phong.specular).abs() > 0.02);
    // Green has no ambient or diffuse, so it is the specular term alone: (s·P/d²)^(1/2.2).
    assert!((blinn.color[1] - blinn.specular.powf(1.0 / 2.2)).abs() < 1e-13);
    assert!((phong.color[1] - phong.specular.powf(1.0 / 2.2)).abs() < 1e-13);
}

#[test]
fn grazing_light_phong_highlight_fades_faster_than_blinn() {
    // L at 85° from N = V: R is 85° the other way, so Phong gives cos(85°)^4 ≈ 6e-5, while
    // Blinn–Phong's H is at 42.5° and gives cos(42.5°)^16 ≈ 8e-3. At 95° (the light behind
    // the surface) both vanish.
    let inputs = ShadingInputs {
        normal_interp: [0.0, 0.0, 1.0],
        vert_pos: EYE_AXIS,
    };
    let cos = |d: f64| d.to_radians().cos();
    let blinn =
        reference::shade_fragment_detail::<f64>(&inputs, &light_at(85.0), &Material::default());
    assert!((blinn.lambertian - cos(85.0)).abs() < 1e-14);
    assert!((blinn.specular - cos(42.5).powf(16.0)).abs() < 1e-13);
    let phong_m = Material {
        specular_model: Specular::Phong,
        ..Material::default()
    };
    let phong = reference::shade_fragment_detail::<f64>(&inputs, &light_at(85.0), &phong_m);
    assert!((phong.specular - cos(85.0).powf(4.0)).abs() < 1e-13);
    assert!(phong.specular * 100.0 < blinn.specular);
    let behind =
        reference::shade_fragment_detail::<f64>(&inputs, &light_at(95.0), &Material::default());
    assert_eq!((behind.lambertian, behind.specular), (0.0, 0.0));
}

#[test]
fn hlsl_matches_glsl_when_powers_agree_and_drops_specular_without_power() {
    let scene = Scene::default();
    let material = Material::default();
    for (x, y) in [(128, 128), (150, 100), (100, 160), (128, 250)] {
        let (_, inputs) = reference::trace_pixel(&scene, x, y).expect("hits");
        let glsl = reference::shade_fragment::<f64>(&inputs, &scene.light, &material);
        let hlsl = reference::shade_hlsl::<f64>(&inputs, &scene.light, &material);
        assert!(close(glsl, hlsl, 1e-12), "{glsl:?} vs {hlsl:?}");
        let no_spec = Light {
            specular_power: 0.0,
            ..scene.light.clone()
        };
        let matte = Material {
            specular: [0.0; 3],
            ..material.clone()
        };
        let hlsl = reference::shade_hlsl::<f64>(&inputs, &no_spec, &material);
        let glsl = reference::shade_fragment::<f64>(&inputs, &scene.light, &matte);
        assert!(close(glsl, hlsl, 1e-12), "{glsl:?} vs {hlsl:?}");
    }
}

#[test]
fn gouraud_vertex_equals_fragment_at_the_vertex() {
    // Both GLSL programs share the lighting lines: at a vertex, the Gouraud colour must be
    // what the per-fragment shader computes from blinn_phong.vert's varyings there.
    let scene = Scene::default();
    let view = scene.view();
    let nm = math::normal_matrix(&view);
    let mesh = halfway_run::scene::mesh::uv_sphere(1.0, 8, 16);
    for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
        let (p, n) = (p.map(f64::from), n.map(f64::from));
        let g =
            reference::shade_vertex_gouraud::<f64>(p, n, &view, &nm, &scene.light, &scene.material);
        let inputs = reference::vertex_stage::<f64>(p, n, &view, &nm);
        assert_eq!(
            g,
            reference::shade_fragment::<f64>(&inputs, &scene.light, &scene.material)
        );
        let g32 =
            reference::shade_vertex_gouraud::<f32>(p, n, &view, &nm, &scene.light, &scene.material);
        assert!(close(g, g32, 1e-5), "{g:?} vs {g32:?}");
    }
}

// ---------------------------------------------------------------- precision

/// Maximum |R − f64| over covered pixels of the analytic render, and its share of pixels
/// whose 8-bit codes differ from the f64 truth's.
fn precision_error<R: Real>(scene: &Scene) -> (f64, f64) {
    let truth = reference::render_analytic(scene);
    let other = reference::render_analytic_with::<R>(scene);
    let mut max = 0.0f64;
    let mut differ = 0usize;
    let mut n = 0usize;
    for i in 0..truth.covered.len() {
        if !truth.covered[i] {
            continue;
        }
        n += 1;
        let (a, b) = (truth.image.pixels[i], other.image.pixels[i]);
        let mut code_differs = false;
        for c in 0..3 {
            max = max.max((a[c] - b[c]).abs());
            code_differs |= compare::unorm8(a[c]) != compare::unorm8(b[c]);
        }
        differ += code_differs as usize;
    }
    (max, differ as f64 / n as f64)
}

#[test]
fn precision_on_canonical_scene() {
    // The measured figures are printed (run with --nocapture) and bounded, so a change in the
    // model's operation order that costs precision fails here.
    for program in [Program::BlinnPhong, Program::Hlsl] {
        let scene = Scene {
            program,
            ..Scene::default()
        };
        let (e32, d32) = precision_error::<f32>(&scene);
        let (e16, d16) = precision_error::<half::f16>(&scene);
        println!(
            "{program:?}: f32 max abs {e32:.3e}, 8-bit codes differ {:.3} %",
            100.0 * d32
        );
        println!(
            "{program:?}: f16 max abs {e16:.3e}, 8-bit codes differ {:.3} %",
            100.0 * d16
        );
        assert!(e32 > 0.0 && e32 < 2e-6, "f32 error {e32}");
        assert!(
            e16 > 100.0 * e32,
            "f16 error {e16} should dwarf f32's {e32}"
        );
        assert!(e16 < 0.05, "f16 error {e16}");
    }
}

#[test]
fn f32_close_to_f64_on_ordinary_inputs() {
    let scene = Scene::default();
    let mut worst = 0.0f64;
    for y in (0..scene.height).step_by(7) {
        for x in (0..scene.width).step_by(7) {
            let Some((_, inputs)) = reference::trace_pixel(&scene, x, y) else {
                continue;
            };
            let a = reference::shade_fragment::<f64>(&inputs, &scene.light, &scene.material);
            let b = reference::shade_fragment::<f32>(&inputs, &scene.light, &scene.material);
            for c in 0..3 {
                worst = worst.max((a[c] - b[c]).abs() / a[c].abs().max(1e-3));
            }
        }
    }
    println!("f32 worst relative error (floor 1e-3) on a 7-pixel grid: {worst:.3e}");
    assert!(worst < 2e-6, "{worst}");
}

#[test]
fn precision_dispatch_matches_generic() {
    let inputs = ShadingInputs {
        normal_interp: [0.2, 0.3, 1.0],
        vert_pos: [0.1, -0.2, -2.5],
    };
    let (l, m) = (Light::default(), Material::default());
    assert_eq!(
        reference::FloatWidth::F16.shade_fragment(&inputs, &l, &m),
        reference::shade_fragment::<half::f16>(&inputs, &l, &m)
    );
    assert_eq!(
        reference::FloatWidth::F32.shade_hlsl(&inputs, &l, &m),
        reference::shade_hlsl::<f32>(&inputs, &l, &m)
    );
    assert_ne!(
        reference::FloatWidth::F16.shade_fragment(&inputs, &l, &m),
        reference::FloatWidth::F64.shade_fragment(&inputs, &l, &m)
    );
    let records = [
        inputs,
        ShadingInputs {
            vert_pos: [0.0, 0.0, -3.0],
            ..inputs
        },
    ];
    let shaded = reference::shade_records(&records, &l, &m);
    assert_eq!(
        shaded[1],
        reference::shade_fragment::<f64>(&records[1], &l, &m)
    );
    assert_eq!(
        reference::shade_records_hlsl(&records, &l, &m)[0],
        reference::shade_hlsl::<f64>(&inputs, &l, &m)
    );
}

// ---------------------------------------------------------------- the analytic render

fn index(scene: &Scene, x: u32, y: u32) -> usize {
    (y * scene.width + x) as usize
}

#[test]
fn analytic_default_scene_layout() {
    let scene = Scene::default();
    let r = reference::render_analytic(&scene);
    let (w, h) = (scene.width, scene.height);
    assert_eq!(r.surface[index(&scene, w / 2, h / 2)], Surface::Sphere);
    assert!(r.covered[index(&scene, w / 2, h / 2)]);
    // The plane is below the camera: the top corners see nothing, the bottom ones the plane.
    for x in [0, w - 1] {
        assert_eq!(r.surface[index(&scene, x, 0)], Surface::Background);
        assert!(!r.covered[index(&scene, x, 0)]);
        assert_eq!(r.image.get(x, 0), scene.background);
        assert_eq!(r.surface[index(&scene, x, h - 1)], Surface::Plane);
    }
    let no_plane = Scene {
        geometry: halfway_run::scene::Geometry {
            plane: false,
            ..Default::default()
        },
        ..Scene::default()
    };
    let r2 = reference::render_analytic(&no_plane);
    assert_eq!(r2.surface[index(&scene, 0, h - 1)], Surface::Background);
    assert_eq!(r2.surface[index(&scene, w / 2, h / 2)], Surface::Sphere);
    // The sphere's silhouette: radius 1 at distance 3 under a 45° field of view is
    // h/2 · tan(asin(1/3)) / tan(22.5°) ≈ 109.2 pixels from the centre.
    let radius_px = 128.0 * (1.0f64 / 3.0).asin().tan() / 22.5f64.to_radians().tan();
    let row = h / 2;
    let right_edge = (w / 2..w)
        .take_while(|&x| r2.covered[index(&scene, x, row)])
        .last()
        .unwrap();
    let measured = right_edge as f64 + 0.5 - 128.0;
    assert!(
        (measured - radius_px).abs() <= 1.0,
        "{measured} vs {radius_px}"
    );
    // Interior mask: excludes the silhouette, keeps the centre and far background.
    let interior = r.interior_mask(1);
    assert!(interior[index(&scene, w / 2, h / 2)]);
    assert!(interior[index(&scene, 0, 0)]);
    assert!(!interior[index(&scene, right_edge, row)]);
    assert!(!interior[index(&scene, right_edge + 1, row)]);
}

#[test]
fn analytic_is_mirror_symmetric_with_a_centred_light() {
    let scene = Scene {
        light: Light {
            position: [0.0, 0.0, 1.0],
            ..Light::default()
        },
        ..Scene::default()
    };
    let r = reference::render_analytic(&scene);
    let w = scene.width;
    for y in 0..scene.height {
        for x in 0..w / 2 {
            let (a, b) = (index(&scene, x, y), index(&scene, w - 1 - x, y));
            assert_eq!(r.surface[a], r.surface[b], "({x}, {y})");
            let (pa, pb) = (r.image.pixels[a], r.image.pixels[b]);
            assert!(
                pa.iter().zip(&pb).all(|(p, q)| (p - q).abs() < 1e-12),
                "({x}, {y}): {pa:?} {pb:?}"
            );
        }
    }
}

#[test]
fn analytic_lit_side_faces_the_light() {
    // The default light is at view-space (1, 1, 1): up and to the right.
    let scene = Scene::default();
    let r = reference::render_analytic(&scene);
    let red = |x: u32, y: u32| r.image.get(x, y)[0];
    let (c, d) = (128, 70);
    assert!(red(c + d, c) > red(c - d, c) + 0.1);
    assert!(red(c, c - d) > red(c, c + d) + 0.1);
    // The highlight (white: green channel > 0) is in the upper right quadrant.
    let brightest = (0..scene.height)
        .flat_map(|y| (0..scene.width).map(move |x| (x, y)))
        .filter(|&(x, y)| r.surface[index(&scene, x, y)] == Surface::Sphere)
        .max_by(|&(ax, ay), &(bx, by)| r.image.get(ax, ay)[1].total_cmp(&r.image.get(bx, by)[1]))
        .unwrap();
    assert!(brightest.0 > c && brightest.1 < c, "{brightest:?}");
    // Light moved to the left: the left side wins.
    let left = Scene {
        light: Light {
            position: [-1.0, 1.0, 1.0],
            ..Light::default()
        },
        ..Scene::default()
    };
    let r = reference::render_analytic(&left);
    assert!(r.image.get(c - d, c)[0] > r.image.get(c + d, c)[0] + 0.1);
}

#[test]
fn analytic_programs() {
    let base = Scene {
        width: 64,
        height: 64,
        ..Scene::default()
    };
    let glsl = reference::render_analytic(&base);
    let gouraud = reference::render_analytic(&Scene {
        program: Program::BlinnPhongGouraud,
        ..base.clone()
    });
    assert_eq!(glsl, gouraud);
    let hlsl = reference::render_analytic(&Scene {
        program: Program::Hlsl,
        ..base.clone()
    });
    let spec_off = Light {
        specular_power: 0.0,
        ..Light::default()
    };
    let hlsl_matte = reference::render_analytic(&Scene {
        program: Program::Hlsl,
        light: spec_off,
        ..base.clone()
    });
    assert_eq!(hlsl.covered, glsl.covered);
    let m = compare::compare_f32(&to_f32(&hlsl.image), &glsl.image, Some(&glsl.covered));
    assert!(m.max_abs < 1e-6, "{m}");
    assert!(hlsl_matte
        .image
        .pixels
        .iter()
        .zip(&hlsl.image.pixels)
        .any(|(a, b)| (a[1] - b[1]).abs() > 0.1));
}

// ---------------------------------------------------------------- metrics and heatmaps

fn to_f32(img: &Image<f64>) -> Image<f32> {
    Image {
        width: img.width,
        height: img.height,
        pixels: img.pixels.iter().map(|p| p.map(|v| v as f32)).collect(),
    }
}

/// A 16×16 reference whose values are exact 8-bit codes, and its 8-bit image.
fn exact_pair() -> (Image<f64>, Image<u8>) {
    let mut reference = Image::new(16, 16);
    let mut gpu = Image::new(16, 16);
    for y in 0..16u32 {
        for x in 0..16u32 {
            let code = [(x * 16 + y) as u8, (255 - x * 16) as u8, (y * 7) as u8, 255];
            gpu.set(x, y, code);
            reference.set(x, y, code.map(|c| c as f64 / 255.0));
        }
    }
    (reference, gpu)
}

#[test]
fn identical_images_are_exact() {
    let (reference, gpu) = exact_pair();
    let m = compare::compare_unorm8(&gpu, &reference, None);
    assert_eq!(m.pixels_compared, 256);
    assert_eq!(
        (m.max_lsb, m.share_exact, m.share_within_1_lsb),
        (0, 1.0, 1.0)
    );
    assert_eq!((m.max_abs, m.rmse), (0.0, 0.0));
    assert_eq!(m.psnr_db, f64::INFINITY);
    let json = serde_json::to_value(&m).unwrap();
    assert_eq!(json["psnr_db"], serde_json::Value::Null);
    assert_eq!(json["encoding"], "unorm8");
    assert_eq!(json["share_exact"], 1.0);
    let f = compare::compare_f32(&to_f32(&reference), &reference, None);
    assert_eq!((f.max_lsb, f.share_exact, f.nan_count), (0, 1.0, Some(0)));
    assert!(f.max_abs < 1e-7);
    assert!(m.to_string().contains("psnr"), "{m}");
}

#[test]
fn one_lsb_offset() {
    let (reference, mut gpu) = exact_pair();
    for p in &mut gpu.pixels {
        p[2] += 1; // blue is y·7 ≤ 105: every pixel is now exactly one code off in blue
    }
    let m = compare::compare_unorm8(&gpu, &reference, None);
    assert_eq!(m.max_lsb, 1);
    assert_eq!((m.share_exact, m.share_within_1_lsb), (0.0, 1.0));
    assert!((m.max_abs - 1.0 / 255.0).abs() < 1e-12);
    // One of three channels is off by 1/255 everywhere: rmse = (1/255)/√3.
    assert!((m.rmse - 1.0 / 255.0 / 3f64.sqrt()).abs() < 1e-12);
    assert!((m.psnr_db - (-20.0 * m.rmse.log10())).abs() < 1e-9 && m.psnr_db > 50.0);
    // Two codes off in one pixel: max 2, that pixel not within 1.
    gpu.pixels[5][0] = gpu.pixels[5][0].wrapping_add(2);
    let m = compare::compare_unorm8(&gpu, &reference, None);
    assert_eq!(m.max_lsb, 2);
    assert!((m.share_within_1_lsb - 255.0 / 256.0).abs() < 1e-12);
}

#[test]
fn correctly_rounded_means_nearest_code() {
    // Truth 0.5 LSB + ε above code 10 must be stored as 11; 0.5 − ε as 10; >1 clamps.
    let mut reference: Image<f64> = Image::new(3, 1);
    reference.pixels = vec![
        [10.5001 / 255.0, 10.4999 / 255.0, 1.7, 1.0],
        [-0.2, 0.0, 1.0, 1.0],
        [0.3, 0.3, 0.3, 0.0],
    ];
    let mut gpu = Image::new(3, 1);
    gpu.pixels = vec![[11, 10, 255, 0], [0, 0, 255, 7], [77, 77, 77, 200]];
    let m = compare::compare_unorm8(&gpu, &reference, None);
    // 0.3·255 = 76.5 + a hair (0.3 is above 0.3 in binary): 77; alpha is not compared.
    assert_eq!((m.max_lsb, m.share_exact), (0, 1.0), "{m}");
    assert_eq!(compare::unorm8(0.3), 77);
    gpu.pixels[0][0] = 10;
    assert_eq!(compare::compare_unorm8(&gpu, &reference, None).max_lsb, 1);
}

#[test]
fn srgb_compares_encoded_values() {
    let mut reference: Image<f64> = Image::new(4, 1);
    reference.pixels = vec![
        [0.0, 0.002, 0.2, 1.0],
        [0.5, 0.8, 1.0, 1.0],
        [0.01, 0.04, 0.9, 1.0],
        [1.3, -0.1, 0.3, 1.0],
    ];
    let gpu = Image {
        width: 4,
        height: 1,
        pixels: reference
            .pixels
            .iter()
            .map(|p| {
                [0, 1, 2, 3].map(|c| {
                    if c < 3 {
                        compare::unorm8(compare::encode_srgb(p[c].clamp(0.0, 1.0)))
                    } else {
                        255
                    }
                })
            })
            .collect(),
    };
    let m = compare::compare_srgb8(&gpu, &reference, None);
    assert_eq!((m.max_lsb, m.share_exact), (0, 1.0));
    assert_eq!(m.encoding, compare::Encoding::Srgb8);
    // The same bytes read as UNORM are far off: sRGB encoding brightens mid-tones.
    assert!(compare::compare_unorm8(&gpu, &reference, None).max_lsb > 40);
    assert_eq!(compare::unorm8(compare::encode_srgb(0.5)), 188);
}

#[test]
fn nan_and_inf_are_counted_not_averaged() {
    let (reference, _) = exact_pair();
    let mut gpu = to_f32(&reference);
    gpu.pixels[0][0] = f32::NAN;
    gpu.pixels[1][1] = f32::NAN;
    gpu.pixels[2][2] = f32::INFINITY;
    gpu.pixels[3][3] = f32::NAN; // alpha: not compared
    let m = compare::compare_f32(&gpu, &reference, None);
    assert_eq!((m.nan_count, m.inf_count), (Some(2), Some(1)));
    assert_eq!((m.non_finite(), m.nan_inf()), (Some(3), "2/1".to_owned()));
    assert!(m.max_abs.is_finite() && m.max_abs < 1e-7 && m.rmse.is_finite());
    assert_eq!(m.max_lsb, 0);
    assert!((m.share_exact - 253.0 / 256.0).abs() < 1e-12);
    assert!((m.share_within_1_lsb - 253.0 / 256.0).abs() < 1e-12);
    let mut bad_ref = reference.clone();
    bad_ref.pixels[9][0] = f64::NAN;
    let m = compare::compare_f32(&to_f32(&reference), &bad_ref, None);
    assert_eq!((m.reference_nonfinite, m.pixels_compared), (1, 255));
}

/// An 8-bit image cannot hold a NaN or an Inf, so its count is "n/a", never a 0 that
/// nothing counted: a check of finiteness must draw a float target.
#[test]
fn an_8_bit_image_reports_no_nan_count() {
    let (reference, gpu) = exact_pair();
    for m in [
        compare::compare_unorm8(&gpu, &reference, None),
        compare::compare_srgb8(&gpu, &reference, None),
    ] {
        assert_eq!(
            (m.nan_count, m.inf_count, m.non_finite()),
            (None, None, None)
        );
        assert_eq!(m.nan_inf(), "n/a");
        assert!(m.to_string().contains("NaN / Inf values     n/a"), "{m}");
        let json = serde_json::to_value(&m).unwrap();
        assert_eq!(json["nan_count"], serde_json::Value::Null);
    }
}

#[test]
fn mask_selects_pixels() {
    let (reference, mut gpu) = exact_pair();
    let mut mask = vec![true; 256];
    for (i, m) in mask.iter_mut().enumerate().take(128) {
        *m = false;
        gpu.pixels[i][1] -= 9; // green is 255 − 16x ≥ 15
    }
    let m = compare::compare_unorm8(&gpu, &reference, Some(&mask));
    assert_eq!((m.pixels_compared, m.max_lsb, m.share_exact), (128, 0, 1.0));
    let all = compare::compare_unorm8(&gpu, &reference, None);
    assert_eq!((all.pixels_compared, all.max_lsb), (256, 9));
    assert_eq!(all.share_exact, 0.5);
}

#[test]
#[should_panic(expected = "mask has 3 entries")]
fn wrong_mask_size_panics() {
    let (reference, gpu) = exact_pair();
    compare::compare_unorm8(&gpu, &reference, Some(&[true; 3]));
}

#[test]
fn heatmap_colours() {
    let (reference, mut gpu) = exact_pair();
    gpu.pixels[1][0] = gpu.pixels[1][0].wrapping_add(1);
    gpu.pixels[2][1] = gpu.pixels[2][1].wrapping_sub(4);
    gpu.pixels[3][2] = gpu.pixels[3][2].wrapping_add(20);
    let mut mask = vec![true; 256];
    mask[4] = false;
    let map = compare::heatmap(Stored::Unorm8(&gpu), &reference, Some(&mask), 4);
    assert_eq!(map.pixels[0], compare::heatmap::EXACT);
    assert_eq!(map.pixels[1], compare::error_colour(1, 4));
    assert_eq!(map.pixels[1], [0, 64, 255, 255]);
    assert_eq!(map.pixels[2], [255, 0, 0, 255]);
    assert_eq!(map.pixels[3], compare::heatmap::BEYOND);
    assert_eq!(map.pixels[4], compare::heatmap::MASKED);
    let mut f = to_f32(&reference);
    f.pixels[0][1] = f32::NAN;
    let map = compare::heatmap(Stored::Float32(&f), &reference, None, 4);
    assert_eq!(map.pixels[0], compare::heatmap::NON_FINITE);
    assert_eq!(map.pixels[1], compare::heatmap::EXACT);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("heat.png");
    map.save_png(&path).unwrap();
    assert!(std::fs::metadata(&path).unwrap().len() > 0);
}

#[test]
fn analytic_f16_render_against_truth_through_compare() {
    // The whole chain a runner uses: truth, a lower-precision picture, metrics, heatmap.
    let scene = Scene {
        width: 96,
        height: 96,
        ..Scene::default()
    };
    let truth = reference::render_analytic(&scene);
    let f16 = reference::render_analytic_with::<half::f16>(&scene);
    let gpu = Image {
        width: 96,
        height: 96,
        pixels: f16
            .image
            .pixels
            .iter()
            .map(|p| p.map(compare::unorm8))
            .collect(),
    };
    let m = compare::compare_unorm8(&gpu, &truth.image, Some(&truth.covered));
    assert!(m.share_exact < 1.0 && m.share_within_1_lsb > 0.9, "{m}");
    assert!(m.max_abs > 0.5 / 255.0, "{m}");
    let f32_img = reference::render_analytic_with::<f32>(&scene);
    let gpu32 = Image {
        width: 96,
        height: 96,
        pixels: f32_img
            .image
            .pixels
            .iter()
            .map(|p| p.map(compare::unorm8))
            .collect(),
    };
    let m32 = compare::compare_unorm8(&gpu32, &truth.image, Some(&truth.covered));
    println!("f16 analytic render stored as UNORM8, against the truth:\n{m}");
    println!("f32 analytic render stored as UNORM8, against the truth:\n{m32}");
    assert!(m32.share_exact > m.share_exact, "{m32}\n{m}");
}

// ---------------------------------------------------------------- properties

fn unit(theta: f64, phi: f64) -> [f64; 3] {
    [
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    ]
}

prop_compose! {
    /// A unit normal, and a view-space position in front of the eye, at least 0.2 from the
    /// eye and from the default light at (1, 1, 1).
    fn case()(theta in 0.0..std::f64::consts::PI, phi in 0.0..std::f64::consts::TAU,
              x in -3.0..3.0f64, y in -3.0..3.0f64, z in -8.0..-0.2f64,
              phong in any::<bool>()) -> (ShadingInputs, Material) {
        let material = Material { specular_model: if phong { Specular::Phong } else { Specular::BlinnPhong }, ..Material::default() };
        (ShadingInputs { normal_interp: unit(theta, phi), vert_pos: [x, y, z] }, material)
    }
}

proptest! {
    // A fixed seed: the suite must give the same verdict on every run; the cases that failed
    // once (the regression file) are replayed first.
    #![proptest_config(ProptestConfig {
        rng_seed: RngSeed::Fixed(0x04a1_f3a7),
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct("tests/proptest-regressions/reference.txt"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn shading_is_never_nan((inputs, material) in case()) {
        let light = Light::default();
        let c = inputs.vert_pos;
        prop_assume!(math::dot(math::sub(light.position, c), math::sub(light.position, c)) > 0.04);
        for color in [
            reference::shade_fragment::<f64>(&inputs, &light, &material),
            reference::shade_fragment::<f32>(&inputs, &light, &material),
            reference::shade_fragment::<half::f16>(&inputs, &light, &material),
            reference::shade_hlsl::<f64>(&inputs, &light, &material),
            reference::shade_hlsl::<f32>(&inputs, &light, &material),
            reference::shade_hlsl::<half::f16>(&inputs, &light, &material),
        ] {
            prop_assert!(color.iter().all(|v| v.is_finite() && *v >= 0.0), "{:?}", color);
        }
    }

    #[test]
    fn f32_tracks_f64((inputs, material) in case()) {
        let light = Light::default();
        // Away from the terminator: where N·L crosses 0 the specular term switches on or off
        // (the shader's `if (lambertian > 0.0)`), so one rounding can flip a whole highlight.
        let l = math::sub(light.position, inputs.vert_pos);
        prop_assume!(math::dot(math::normalize(l), inputs.normal_interp).abs() > 1e-4);
        let truth = reference::shade_fragment::<f64>(&inputs, &light, &material);
        let single = reference::shade_fragment::<f32>(&inputs, &light, &material);
        for (s, t) in single.iter().zip(&truth) {
            // Relative 2e-6, plus 1e-6 absolute for small specular-only channels, where
            // pow(N·H, 16) multiplies the rounding of a small N·H sixteenfold. Both are far
            // below an 8-bit step (3.9e-3).
            prop_assert!((s - t).abs() <= 2e-6 * t.abs() + 1e-6, "{:?} vs {:?}", single, truth);
        }
    }
}
