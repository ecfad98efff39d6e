//! The `gamma_fit` form's fit and its error bound, derived again from nothing but the target
//! curve (`halfway::variant::gamma_fit`): the committed coefficients are what the fit gives,
//! and the bound holds on every real input in [0, 1], not only on an image.

use halfway::variant::gamma_fit::{self, COEFFICIENTS, GAMMA, MAX_ERROR};

/// The grid and iteration count the committed coefficients were made with.
const SAMPLES: usize = 4000;
const ITERATIONS: usize = 200;
/// Intervals of [0, 1] for the bound: 2^20, so the bound's own slack is about 2e-6.
const STEPS: usize = 1 << 20;

// The stated bound is what the docs quote: under 1/3 of a code, so the form's 8-bit result is
// the canonical one or its neighbour (f32's own rounding in the shader is about 1e-7, far
// inside the margin). Checked when the suite compiles.
const _: () = assert!(MAX_ERROR * 255.0 <= 1.0 / 3.0);

#[test]
fn gamma_fit_coefficients_are_what_the_fit_gives() {
    let fitted = gamma_fit::fit(GAMMA, SAMPLES, ITERATIONS);
    println!("fitted {fitted:?}");
    for (f, c) in fitted.iter().zip(COEFFICIENTS) {
        assert!(
            (f - c).abs() <= 1e-12,
            "fit {fitted:?} against the committed {COEFFICIENTS:?}"
        );
    }
}

#[test]
fn gamma_fit_is_within_a_third_of_an_8_bit_code_on_all_of_0_to_1() {
    let bound = gamma_fit::max_error(&COEFFICIENTS, GAMMA, STEPS)
        .expect("the fitted cubic increases on [0, 1]");
    println!("bound {bound:?} = {} LSB", bound * 255.0);
    assert!(
        bound <= MAX_ERROR,
        "bound {bound} above the stated {MAX_ERROR}"
    );
    // And it is the fit's real error, not a loose bound: sampled, the error comes within 1%.
    let sampled = (0..=STEPS)
        .map(|i| i as f64 / STEPS as f64)
        .map(|x| (gamma_fit::evaluate(x.powi(4)) - x.powf(4.0 / GAMMA)).abs())
        .fold(0.0, f64::max);
    assert!(
        sampled >= 0.99 * MAX_ERROR,
        "sampled {sampled}, stated {MAX_ERROR}"
    );
}

#[test]
fn gamma_fit_8_bit_codes_are_the_canonical_ones_or_their_neighbours() {
    // Every 8-bit code's neighbourhood: the inputs where pow's result crosses a rounding
    // boundary are where the form and pow can disagree.
    let mut differ = 0;
    for i in 0..=(1 << 16) {
        let c = i as f64 / (1 << 16) as f64;
        let exact = (c.powf(1.0 / GAMMA) * 255.0).round();
        let form = (gamma_fit::evaluate(c) * 255.0).round();
        assert!(
            (exact - form).abs() <= 1.0,
            "c = {c}: pow gives {exact}, the form {form}"
        );
        differ += (exact != form) as u32;
    }
    println!("{differ} of 65537 inputs one code off");
    // Above 1, both store 1.0 (the form clamps, the attachment clamps pow's result).
    assert_eq!((gamma_fit::evaluate(7.5) * 255.0).round(), 255.0);
}

#[test]
fn a_perturbed_gamma_fit_breaks_the_bound() {
    // The bound's check can fail: 2% off the linear term is more than a third of a code.
    let mut off = COEFFICIENTS;
    off[1] *= 1.02;
    let bound = gamma_fit::max_error(&off, GAMMA, STEPS).unwrap_or(f64::INFINITY);
    assert!(bound > MAX_ERROR, "bound {bound}");
}

#[test]
fn gamma_fit_form_file_holds_the_committed_coefficients() {
    // The shader's literals are the fit's: the form file and `COEFFICIENTS` are one fit
    // written twice (GLSL cannot import a Rust constant), held equal here.
    let text = std::fs::read_to_string(crate::tools::workspace_path(
        "shaders/variants/gamma/gamma_fit.glsl",
    ))
    .unwrap();
    let body = text
        .lines()
        .find(|l| l.trim_start().starts_with("return"))
        .unwrap();
    let literals: Vec<f64> = body
        .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
        .filter(|t| t.contains('.'))
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(literals, COEFFICIENTS, "{body}");
}
