//! The little linear algebra the scene needs, in f64, column-major like GLSL (`m[col][row]`).
//! Hand-written: four functions do not justify a math crate, and f64 throughout keeps the
//! reference free of a second precision.

/// Column-major 4×4 matrix: `m[c][r]` is column c, row r.
pub type Mat4 = [[f64; 4]; 4];

/// The 4 × 4 identity.
pub const IDENTITY: Mat4 = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// a − b.
pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// a · b.
pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// a × b.
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// a / |a|.
pub fn normalize(a: [f64; 3]) -> [f64; 3] {
    let len = dot(a, a).sqrt();
    [a[0] / len, a[1] / len, a[2] / len]
}

/// The matrix product a b (column-major, as GLSL).
pub fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut m = [[0.0; 4]; 4];
    for (c, col) in m.iter_mut().enumerate() {
        for (r, cell) in col.iter_mut().enumerate() {
            *cell = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    m
}

/// m v.
pub fn transform(m: &Mat4, v: [f64; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (r, cell) in out.iter_mut().enumerate() {
        *cell = (0..4).map(|c| m[c][r] * v[c]).sum();
    }
    out
}

/// The transpose.
pub fn transpose(m: &Mat4) -> Mat4 {
    let mut t = [[0.0; 4]; 4];
    for (c, col) in m.iter().enumerate() {
        for (r, &v) in col.iter().enumerate() {
            t[r][c] = v;
        }
    }
    t
}

/// Inverse of a rigid transform with uniform scale s (rotation·s + translation), which is all
/// the scene's model-view matrices are. Exact for them, and simple.
pub fn inverse_similarity(m: &Mat4) -> Mat4 {
    let s2 = m[0][0] * m[0][0] + m[0][1] * m[0][1] + m[0][2] * m[0][2];
    // The rotation part's inverse is its transpose over s²; the translation is undone by it.
    let mut inv = transpose(m).map(|col| col.map(|v| v / s2));
    for col in inv.iter_mut().take(3) {
        col[3] = 0.0;
    }
    let t = [m[3][0], m[3][1], m[3][2]];
    let moved = transform(&inv, [-t[0], -t[1], -t[2], 0.0]);
    inv[3] = [moved[0], moved[1], moved[2], 1.0];
    inv
}

/// The normal matrix: the inverse transpose of the model-view.
pub fn normal_matrix(modelview: &Mat4) -> Mat4 {
    let mut n = transpose(&inverse_similarity(modelview));
    n[0][3] = 0.0;
    n[1][3] = 0.0;
    n[2][3] = 0.0;
    n[3] = [0.0, 0.0, 0.0, 1.0];
    n
}

/// gluLookAt: world → view space.
pub fn look_at(eye: [f64; 3], target: [f64; 3], up: [f64; 3]) -> Mat4 {
    let f = normalize(sub(target, eye));
    let s = normalize(cross(f, up));
    let u = cross(s, f);
    [
        [s[0], u[0], -f[0], 0.0],
        [s[1], u[1], -f[1], 0.0],
        [s[2], u[2], -f[2], 0.0],
        [-dot(s, eye), -dot(u, eye), dot(f, eye), 1.0],
    ]
}

/// gluPerspective: view space → GL clip space (z in [−w, w], y up).
pub fn perspective_gl(fov_y: f64, aspect: f64, near: f64, far: f64) -> Mat4 {
    let f = 1.0 / (fov_y / 2.0).tan();
    [
        [f / aspect, 0.0, 0.0, 0.0],
        [0.0, f, 0.0, 0.0],
        [0.0, 0.0, (far + near) / (near - far), -1.0],
        [0.0, 0.0, 2.0 * far * near / (near - far), 0.0],
    ]
}

/// The inverse of any invertible matrix (Gauss–Jordan with partial pivoting, in f64): for
/// the projections, whose inverse [`inverse_similarity`] cannot give. A singular matrix
/// gives non-finite numbers.
pub fn inverse(m: &Mat4) -> Mat4 {
    // Rows of [m | I], m read row by row from its columns.
    let mut a = [[0.0f64; 8]; 4];
    for (r, row) in a.iter_mut().enumerate() {
        for c in 0..4 {
            row[c] = m[c][r];
        }
        row[4 + r] = 1.0;
    }
    for col in 0..4 {
        let pivot = (col..4)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap_or(col);
        a.swap(col, pivot);
        let p = a[col][col];
        for x in a[col].iter_mut() {
            *x /= p;
        }
        for r in 0..4 {
            if r != col {
                let f = a[r][col];
                let pivot_row = a[col];
                for (x, y) in a[r].iter_mut().zip(pivot_row) {
                    *x -= f * y;
                }
            }
        }
    }
    let mut out = [[0.0; 4]; 4];
    for (c, column) in out.iter_mut().enumerate() {
        for (r, x) in column.iter_mut().enumerate() {
            *x = a[r][4 + c];
        }
    }
    out
}
