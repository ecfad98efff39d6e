//! The fitted Phong-to-Blinn exponent: its coefficients re-derived, its error against the
//! optimum and against 4α, and its use in the Phong-comparison mode.

use halfway::exponent::{self, fitted, lobe_difference, optimal, phong_for_blinn, FIT_B, FIT_C};
use halfway_run::scene::SceneVariant;

/// Least squares on the optima gives the published coefficients back.
#[test]
fn fit_coefficients_are_rederived() {
    let (b, c) = exponent::fit(&exponent::log_spaced(31));
    assert!((b - FIT_B).abs() < 2e-3, "b = {b}");
    assert!((c - FIT_C).abs() < 2e-3, "c = {c}");
}

/// For α in 1 … 1000 the fitted exponent's lobe error is within 4% of the optimum's and
/// less than half of 4α's; `cargo test -p halfway-run --test run exponent_table -- --nocapture` prints the
/// README's table.
#[test]
fn exponent_table() {
    println!("| α | 4α: max lobe difference | fitted α' | fitted: max lobe difference | optimal α' | optimal: max lobe difference | fitted / 4α |");
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    for alpha in [1.0, 2.0, 4.0, 10.0, 16.0, 32.0, 100.0, 250.0, 1000.0] {
        let (f, o) = (fitted(alpha), optimal(alpha));
        let (e4, ef, eo) = (
            lobe_difference(alpha, 4.0 * alpha),
            lobe_difference(alpha, f),
            lobe_difference(alpha, o),
        );
        println!(
            "| {alpha} | {e4:.3e} | {f:.3} | {ef:.3e} | {o:.3} | {eo:.3e} | {:.2} |",
            ef / e4
        );
        assert!(
            ef <= eo * 1.04,
            "α {alpha}: fitted {ef} against optimal {eo}"
        );
        assert!(ef < 0.5 * e4, "α {alpha}: fitted {ef} against 4α {e4}");
    }
}

#[test]
fn phong_for_blinn_inverts_the_fit() {
    for alpha in exponent::log_spaced(13) {
        let back = phong_for_blinn(fitted(alpha)).unwrap();
        assert!((back - alpha).abs() < 1e-9 * alpha, "{alpha} -> {back}");
    }
    assert!(phong_for_blinn(2.0).is_err());
    assert!(phong_for_blinn(1e5).is_err());
}

/// Through the reference: `phong_fit`'s highlight is closer to the Blinn–Phong one than
/// `phong`'s (shininess/4), the view direction over the hemisphere at normal incidence.
#[test]
fn phong_fit_is_closer_to_blinn_phong_than_a_quarter() {
    use halfway::variant::Variant;
    use halfway_run::reference::{shade_fragment_with, ShadingInputs};
    use halfway_run::scene::{Light, Scene};

    for shininess in [8.0, 16.0, 64.0, 1000.0] {
        let mut base = Scene::default();
        base.material.shininess = shininess;
        // N = L = +Z and the view at angle t from N: R·V = cos t, N·H = cos(t/2).
        let lobe = |name: &str| {
            let v = Variant::parse(name).unwrap();
            let scene = v.apply(&base).unwrap();
            (0..=400)
                .map(|i| {
                    let t = std::f64::consts::FRAC_PI_2 * f64::from(i) / 400.0;
                    let vert_pos = [-2.0 * t.sin(), 0.0, -2.0 * t.cos()];
                    let inputs = ShadingInputs {
                        normal_interp: [0.0, 0.0, 1.0],
                        vert_pos,
                    };
                    let light = Light {
                        position: [vert_pos[0], 0.0, vert_pos[2] + 2.0],
                        ..base.light.clone()
                    };
                    shade_fragment_with::<f64>(&inputs, &light, &scene.material, &v.forms).specular
                })
                .collect::<Vec<f64>>()
        };
        let blinn = lobe("canonical");
        let diff = |other: &[f64]| {
            blinn
                .iter()
                .zip(other)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
        };
        let (quarter, fit) = (diff(&lobe("phong")), diff(&lobe("phong_fit")));
        assert!(
            fit < quarter,
            "shininess {shininess}: fitted {fit}, quarter {quarter}"
        );
    }
}

/// The README's plot is drawn (a PNG of the plot's size).
#[test]
fn exponent_plot_is_a_png() {
    let png = halfway_run::exponent_plot::png().unwrap();
    assert_eq!(&png[1..4], b"PNG");
    assert!(png.len() > 10_000);
}
