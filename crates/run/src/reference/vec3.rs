//! The GLSL built-ins on `vec3` the shaders use, over any [`Real`], each written as the
//! straightforward sequence of rounded operations (left to right, no fused multiply-add), so
//! that an `f32` evaluation rounds where a GPU's does.

use super::real::Real;
use crate::scene::math::Mat4;

pub(crate) type V3<R> = [R; 3];

pub(crate) fn lift<R: Real>(v: [f64; 3]) -> V3<R> {
    v.map(R::from_f64)
}

pub(crate) fn lower<R: Real>(v: V3<R>) -> [f64; 3] {
    v.map(R::to_f64)
}

pub(crate) fn add<R: Real>(a: V3<R>, b: V3<R>) -> V3<R> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub(crate) fn sub<R: Real>(a: V3<R>, b: V3<R>) -> V3<R> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Component-wise product (`vec3 * vec3`).
pub(crate) fn mul<R: Real>(a: V3<R>, b: V3<R>) -> V3<R> {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}

/// `vec3 * float`.
pub(crate) fn scale<R: Real>(a: V3<R>, s: R) -> V3<R> {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// `vec3 / float`.
pub(crate) fn div<R: Real>(a: V3<R>, s: R) -> V3<R> {
    [a[0] / s, a[1] / s, a[2] / s]
}

pub(crate) fn neg<R: Real>(a: V3<R>) -> V3<R> {
    [-a[0], -a[1], -a[2]]
}

/// `dot(a, b)` = (a.x·b.x + a.y·b.y) + a.z·b.z.
pub(crate) fn dot<R: Real>(a: V3<R>, b: V3<R>) -> R {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `cross(a, b)` = (a.y·b.z − a.z·b.y, a.z·b.x − a.x·b.z, a.x·b.y − a.y·b.x).
pub(crate) fn cross<R: Real>(a: V3<R>, b: V3<R>) -> V3<R> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `normalize(v)` = v · inversesqrt(dot(v, v)): the form GPU compilers lower it to (Mesa's
/// NIR, which lavapipe runs, emits exactly `fmul(v, frsq(fdot(v, v)))`), rather than v / |v|.
pub(crate) fn normalize<R: Real>(v: V3<R>) -> V3<R> {
    scale(v, dot(v, v).inverse_sqrt())
}

/// `reflect(i, n)` = i − 2·dot(n, i)·n, evaluated as GLSL's definition reads.
pub(crate) fn reflect<R: Real>(i: V3<R>, n: V3<R>) -> V3<R> {
    let k = R::from_f64(2.0) * dot(n, i);
    sub(i, scale(n, k))
}

/// `pow(v, vec3(e))`.
pub(crate) fn pow<R: Real>(v: V3<R>, e: R) -> V3<R> {
    v.map(|x| x.pow(e))
}

/// `mat4 * vec4` for a column-major matrix: for each row r,
/// ((m[0][r]·v.x + m[1][r]·v.y) + m[2][r]·v.z) + m[3][r]·v.w, the matrix itself rounded to R
/// (as the uniform upload does).
pub(crate) fn transform<R: Real>(m: &Mat4, v: [R; 4]) -> [R; 4] {
    let c = |col: usize, row: usize| R::from_f64(m[col][row]);
    let mut out = [R::zero(); 4];
    for (r, cell) in out.iter_mut().enumerate() {
        *cell = c(0, r) * v[0] + c(1, r) * v[1] + c(2, r) * v[2] + c(3, r) * v[3];
    }
    out
}
