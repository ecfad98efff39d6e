//! The fitted Phong-to-Blinn exponent: which Blinn–Phong exponent α' makes (N·H)^α' the
//! closest match of Phong's (R·V)^α.
//!
//! The seed's rule is α' = 4α: at normal incidence (L = N) the angle between N and H is
//! half the angle θ between R and V, and for small angles cos(θ)^α ≈ exp(−αθ²/2) ≈
//! cos(θ/2)^(4α). The rule drops the higher-order terms, so the Phong lobe falls faster than
//! its Blinn–Phong twin. [`lobe_difference`] measures the largest difference of the two
//! lobes over the hemisphere of view directions at normal incidence (where both lobes depend
//! on θ alone), [`optimal`] finds the α' that minimises it, and [`fitted`] is the closed form
//! fitted to those optima for α in 1 … 1000:
//!
//! α' = 4α + [`FIT_B`] + [`FIT_C`] / α
//!
//! (least squares on α'_opt − 4α against 1/α at 31 log-spaced α; its lobe error stays within
//! 3.1% of the optimum's and is 0.44–0.50 times 4α's; the tests in `crates/run/tests/run/exponent.rs`
//! re-derive the coefficients and print the table). [`phong_for_blinn`] inverts it for the Phong-comparison mode: the
//! Phong exponent whose lobe best matches a Blinn–Phong shininess. `halfway_run::exponent_plot`
//! draws the errors (`cargo run -p halfway-run --example exponent_plot -- docs/figures/exponent.png`, which `scripts/figures.sh` runs).

/// The constant term of the fit.
pub const FIT_B: f64 = 1.3137;
/// The 1/α term of the fit.
pub const FIT_C: f64 = 1.0428;
/// The Phong exponents the fit was made for.
pub const FIT_RANGE: (f64, f64) = (1.0, 1000.0);

/// Samples of the view angle θ in [0, π/2] (the maximum moves by less than 1e-6 when doubled).
const SAMPLES: usize = 4000;

/// max over θ in [0, π/2] of |cos(θ)^alpha − cos(θ/2)^blinn|: Phong's lobe against
/// Blinn–Phong's at normal incidence, the view direction over the hemisphere.
pub fn lobe_difference(alpha: f64, blinn: f64) -> f64 {
    (0..=SAMPLES)
        .map(|i| {
            let theta = std::f64::consts::FRAC_PI_2 * i as f64 / SAMPLES as f64;
            (theta.cos().powf(alpha) - (theta / 2.0).cos().powf(blinn)).abs()
        })
        .fold(0.0, f64::max)
}

/// The α' minimising [`lobe_difference`] for Phong exponent `alpha` (ternary search over
/// [2α, 6α + 10], where the difference has one minimum).
pub fn optimal(alpha: f64) -> f64 {
    let (mut lo, mut hi) = (2.0 * alpha, 6.0 * alpha + 10.0);
    for _ in 0..80 {
        let a = lo + (hi - lo) / 3.0;
        let b = hi - (hi - lo) / 3.0;
        if lobe_difference(alpha, a) < lobe_difference(alpha, b) {
            hi = b;
        } else {
            lo = a;
        }
    }
    (lo + hi) / 2.0
}

/// The fitted Blinn–Phong exponent for Phong exponent `alpha`.
pub fn fitted(alpha: f64) -> f64 {
    4.0 * alpha + FIT_B + FIT_C / alpha
}

/// The Phong exponent α with [`fitted`]`(α) = blinn` (the larger root of 4α² + (B − s)α + C
/// = 0), for Blinn–Phong exponents the fit covers: `fitted(1)` … `fitted(1000)`.
pub fn phong_for_blinn(blinn: f64) -> Result<f64, String> {
    let (lo, hi) = (fitted(FIT_RANGE.0), fitted(FIT_RANGE.1));
    if !(lo..=hi).contains(&blinn) {
        return Err(format!(
            "the fitted Phong exponent covers Blinn–Phong shininess {lo:.3} … {hi:.1} (Phong exponents 1 … 1000); this one is {blinn}"
        ));
    }
    let p = blinn - FIT_B;
    Ok((p + (p * p - 16.0 * FIT_C).sqrt()) / 8.0)
}

/// The least-squares fit α'_opt − 4α = b + c/α over `alphas`: (b, c).
pub fn fit(alphas: &[f64]) -> (f64, f64) {
    let points: Vec<(f64, f64)> = alphas
        .iter()
        .map(|&a| (1.0 / a, optimal(a) - 4.0 * a))
        .collect();
    let n = points.len() as f64;
    let sx: f64 = points.iter().map(|p| p.0).sum();
    let sy: f64 = points.iter().map(|p| p.1).sum();
    let sxx: f64 = points.iter().map(|p| p.0 * p.0).sum();
    let sxy: f64 = points.iter().map(|p| p.0 * p.1).sum();
    let c = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    ((sy - c * sx) / n, c)
}

/// `count` log-spaced exponents over [`FIT_RANGE`], both ends included.
pub fn log_spaced(count: usize) -> Vec<f64> {
    let (lo, hi) = (FIT_RANGE.0.log10(), FIT_RANGE.1.log10());
    (0..count)
        .map(|i| 10f64.powf(lo + (hi - lo) * i as f64 / (count - 1) as f64))
        .collect()
}
