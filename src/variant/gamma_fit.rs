//! `gamma_fit`: the display gamma's `pow(c, 1/2.2)` as a cubic in the fourth root of `c`.
//!
//! `pow` costs a `log2`, a multiply and an `exp2` per channel, and a software rasteriser such
//! as llvmpipe expands each transcendental into a polynomial of its own; a `sqrt` is one
//! instruction. So the form computes `x = sqrt(sqrt(c))` and a cubic `p(x)` with no constant
//! term, fitted to `x^(4/2.2)` (which is `c^(1/2.2)`) within 0.314 of an 8-bit code. The fourth root is what makes a cubic
//! enough: `c^(1/2.2)` has an infinite slope at 0, which no polynomial in `c` follows (a
//! cubic in `sqrt(c)` is still 1.06 LSB off), while `x^1.82` starts flat.
//!
//! The form clamps `c` to [0, 1] first: a UNORM attachment clamps the stored value anyway,
//! and the cubic only holds on [0, 1] (it turns down past its maximum near `c` = 520).
//!
//! [`COEFFICIENTS`] were made by [`fit`] and [`MAX_ERROR`] by [`max_error`];
//! `tests/core/gamma_fit.rs` runs both again, and proves the bound on the whole of [0, 1].

/// The display gamma the fit is for: the canonical scene's `screenGamma`. A scene with
/// another gamma cannot use the form (`halfway_run`'s `SceneVariant` refuses it).
pub const GAMMA: f64 = 2.2;

/// `a1, a2, a3` of `p(x) = a1·x + a2·x² + a3·x³`, the near-minimax fit on [0, 1] that
/// [`fit`] returns for [`GAMMA`].
pub const COEFFICIENTS: [f64; 3] = [0.05495555598947743, 1.0978292012251072, -0.1540115826907699];

/// An upper bound of `|p(x) - x^(4/γ)|` over all of [0, 1], from [`max_error`]: 0.314 of an
/// 8-bit code, so the form's 8-bit result is the canonical one or its neighbour.
pub const MAX_ERROR: f64 = 0.00123;

/// The fitted cubic at `c` (in f64: the reference's form, and the proof's).
pub fn evaluate(c: f64) -> f64 {
    horner(&COEFFICIENTS, c.clamp(0.0, 1.0).sqrt().sqrt())
}

fn horner(a: &[f64; 3], x: f64) -> f64 {
    x * (a[0] + x * (a[1] + x * a[2]))
}

/// The cubic with no constant term closest to `x^(4/gamma)` in the largest error over `samples`
/// points of [0, 1]: Lawson's algorithm (weighted least squares whose weights grow where the
/// error is largest, which converges to the minimax fit on the grid).
pub fn fit(gamma: f64, samples: usize, iterations: usize) -> [f64; 3] {
    let e = 4.0 / gamma;
    let xs: Vec<f64> = (0..samples)
        .map(|i| (i as f64 + 0.5) / samples as f64)
        .chain([1.0])
        .collect();
    let mut weights = vec![1.0; xs.len()];
    let mut a = [0.0; 3];
    for _ in 0..iterations {
        let mut normal = [[0.0; 3]; 3];
        let mut rhs = [0.0; 3];
        for (&x, &w) in xs.iter().zip(&weights) {
            let basis = [x, x * x, x * x * x];
            let target = x.powf(e);
            for i in 0..3 {
                rhs[i] += w * basis[i] * target;
                for j in 0..3 {
                    normal[i][j] += w * basis[i] * basis[j];
                }
            }
        }
        a = solve3(normal, rhs);
        let errors: Vec<f64> = xs
            .iter()
            .map(|&x| (horner(&a, x) - x.powf(e)).abs())
            .collect();
        let total: f64 = weights.iter().zip(&errors).map(|(w, r)| w * r).sum();
        for (w, r) in weights.iter_mut().zip(&errors) {
            *w = (*w * r / total).max(1e-300);
        }
    }
    a
}

/// Gaussian elimination with partial pivoting of a 3×3 system.
fn solve3(mut m: [[f64; 3]; 3], mut b: [f64; 3]) -> [f64; 3] {
    for col in 0..3 {
        let pivot = (col..3)
            .max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))
            .unwrap_or(col);
        m.swap(col, pivot);
        b.swap(col, pivot);
        let pivot_row = m[col];
        for row in (0..3).filter(|&row| row != col) {
            let f = m[row][col] / pivot_row[col];
            for (x, p) in m[row].iter_mut().zip(pivot_row).skip(col) {
                *x -= f * p;
            }
            b[row] -= f * b[col];
        }
    }
    [b[0] / m[0][0], b[1] / m[1][1], b[2] / m[2][2]]
}

/// An upper bound of `|p(x) - x^(4/gamma)|` over every real `x` in [0, 1], not only at
/// sample points: where `p` and the target both increase (checked here: `None` if `p` does
/// not), on each of `steps` intervals `[x0, x1]` the difference lies between
/// `p(x0) - f(x1)` and `p(x1) - f(x0)`.
pub fn max_error(a: &[f64; 3], gamma: f64, steps: usize) -> Option<f64> {
    let e = 4.0 / gamma;
    let slope = |x: f64| a[0] + x * (2.0 * a[1] + x * 3.0 * a[2]);
    let mut bound: f64 = 0.0;
    let mut x0 = 0.0;
    for i in 1..=steps {
        let x1 = i as f64 / steps as f64;
        // A quadratic slope is smallest at an end of the interval or at its vertex.
        let vertex = -a[1] / (3.0 * a[2]);
        let mut lows = vec![slope(x0), slope(x1)];
        if a[2] != 0.0 && (x0..=x1).contains(&vertex) {
            lows.push(slope(vertex));
        }
        if lows.into_iter().any(|s| s < 0.0) {
            return None;
        }
        let (p0, p1) = (horner(a, x0), horner(a, x1));
        let (f0, f1) = (x0.powf(e), x1.powf(e));
        bound = bound.max(p1 - f0).max(f1 - p0);
        x0 = x1;
    }
    Some(bound)
}
