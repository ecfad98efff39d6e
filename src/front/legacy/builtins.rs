//! Built-in functions of ESSL 1.00 / GLSL 1.20 that naga's GLSL front end lacks for some
//! argument types (ESSL 1.00 §8.4, §8.5): the `genType` functions on `float` (`dot`,
//! `normalize`, `reflect`, `refract`, `faceforward`: naga takes vectors only) and
//! `matrixCompMult`.
//!
//! The lowering has no types, so it cannot tell a `float` call from a vector one. It lowers
//! without stand-ins first (the output stays the plain built-in calls); only when naga rejects
//! that does the pipeline lower again with them: each call to one of these names becomes a
//! call to `halfway_NAME`, declared for every argument type the specification lists (the
//! `float` one from the specification's formula, the vector ones calling the built-in), and
//! naga's overload resolution picks. Only the names the shader calls are declared.
//!
//! The vector constructors `vecN` and `ivecN` with a single argument get stand-ins too: naga
//! converts a `bool` or `bvecN` argument without splatting or narrowing it (`vec3(true)` is
//! not a `vec3` there), where ESSL 1.00 §5.4.1 converts each component (true → 1, false → 0)
//! and §5.4.2 splats a scalar and drops the components a vector has beyond the constructor's
//! size. Calls with several arguments stay as written.

use pp_rs::token::Punct;

use super::tokens::{Kind, Tok};

/// Writes the declarations of one stand-in's overloads, in GLSL 4.50.
type Declare = fn() -> String;

/// The built-ins with stand-ins, and their declarations.
const STAND_INS: [(&str, Declare); 6] = [
    ("dot", dot),
    ("normalize", normalize),
    ("reflect", reflect),
    ("refract", refract),
    ("faceforward", faceforward),
    ("matrixCompMult", matrix_comp_mult),
];

const VECTORS: [&str; 3] = ["vec2", "vec3", "vec4"];

/// The constructors with a stand-in for their one-argument form: (name, component type, size).
const CONSTRUCTORS: [(&str, &str, usize); 6] = [
    ("vec2", "float", 2),
    ("vec3", "float", 3),
    ("vec4", "float", 4),
    ("ivec2", "int", 2),
    ("ivec3", "int", 3),
    ("ivec4", "int", 4),
];

/// The name the call at `toks[i]` is written with, if it has a stand-in.
pub fn replacement(toks: &[Tok], i: usize) -> Option<String> {
    let word = toks[i].text.as_str();
    let stand_in = STAND_INS.iter().any(|(name, _)| *name == word)
        || CONSTRUCTORS.iter().any(|(name, ..)| *name == word) && one_argument(toks, i + 1);
    stand_in.then(|| format!("halfway_{word}"))
}

/// Whether the parenthesis at `toks[open]` holds exactly one argument.
fn one_argument(toks: &[Tok], open: usize) -> bool {
    let mut depth = 0usize;
    for (k, t) in toks.iter().enumerate().skip(open) {
        match t.kind {
            Kind::Punct(Punct::LeftParen | Punct::LeftBracket | Punct::LeftBrace) => depth += 1,
            Kind::Punct(Punct::RightParen | Punct::RightBracket | Punct::RightBrace) => {
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    return k > open + 1;
                }
            }
            Kind::Punct(Punct::Comma) if depth == 1 => return false,
            _ => {}
        }
    }
    false
}

/// Whether `toks[i]` is a call of `name` (not a member access).
fn is_call(toks: &[Tok], i: usize, name: &str) -> bool {
    toks[i].kind == Kind::Ident
        && toks[i].text == name
        && toks.get(i + 1).is_some_and(|t| t.is(Punct::LeftParen))
        && (i == 0 || !toks[i - 1].is(Punct::Dot))
}

/// The declarations of the stand-ins the shader calls.
pub fn declarations(toks: &[Tok]) -> String {
    let functions = STAND_INS
        .iter()
        .filter(|(name, _)| (0..toks.len()).any(|i| is_call(toks, i, name)))
        .map(|(_, declare)| declare());
    let constructors = CONSTRUCTORS
        .iter()
        .filter(|(name, ..)| {
            (0..toks.len()).any(|i| is_call(toks, i, name) && one_argument(toks, i + 1))
        })
        .map(|&(name, scalar, size)| constructor(name, scalar, size));
    functions.chain(constructors).collect()
}

/// The one-argument overloads of constructor `name` (of `size` components of `scalar`): every
/// scalar, and every vector of at least `size` components (§5.4.2 allows no fewer).
fn constructor(name: &str, scalar: &str, size: usize) -> String {
    let f =
        |arg: &str, body: String| format!("{name} halfway_{name}({arg} x) {{ return {body}; }}\n");
    let mut text = f("float", format!("{name}(x)"));
    text.push_str(&f("int", format!("{name}(x)")));
    text.push_str(&f("bool", format!("{name}({scalar}(x))")));
    for m in size..=4 {
        text.push_str(&f(&format!("vec{m}"), format!("{name}(x)")));
        text.push_str(&f(&format!("ivec{m}"), format!("{name}(x)")));
        let components: Vec<String> = ["x", "y", "z", "w"][..size]
            .iter()
            .map(|c| format!("{scalar}(x.{c})"))
            .collect();
        text.push_str(&f(
            &format!("bvec{m}"),
            format!("{name}({})", components.join(", ")),
        ));
    }
    text
}

fn with_vectors(scalar: &str, vector: impl Fn(&str) -> String) -> String {
    let mut text = format!("{scalar}\n");
    for v in VECTORS {
        text.push_str(&vector(v));
        text.push('\n');
    }
    text
}

fn dot() -> String {
    with_vectors(
        "float halfway_dot(float x, float y) { return x * y; }",
        |v| format!("float halfway_dot({v} x, {v} y) {{ return dot(x, y); }}"),
    )
}

fn normalize() -> String {
    // x / |x|: ±1 (x = 0 is undefined by the specification; `sign` gives 0).
    with_vectors(
        "float halfway_normalize(float x) { return sign(x); }",
        |v| format!("{v} halfway_normalize({v} x) {{ return normalize(x); }}"),
    )
}

fn reflect() -> String {
    // I - 2 dot(N, I) N.
    with_vectors(
        "float halfway_reflect(float i, float n) { return i - 2.0 * n * i * n; }",
        |v| format!("{v} halfway_reflect({v} i, {v} n) {{ return reflect(i, n); }}"),
    )
}

fn refract() -> String {
    // k = 1 - eta² (1 - dot(N, I)²); 0 if k < 0, else eta I - (eta dot(N, I) + sqrt(k)) N.
    with_vectors(
        "float halfway_refract(float i, float n, float eta) { float k = 1.0 - eta * eta * (1.0 - n * i * n * i); return k < 0.0 ? 0.0 : eta * i - (eta * n * i + sqrt(k)) * n; }",
        |v| format!("{v} halfway_refract({v} i, {v} n, float eta) {{ return refract(i, n, eta); }}"),
    )
}

fn faceforward() -> String {
    // N if dot(Nref, I) < 0, else -N.
    with_vectors(
        "float halfway_faceforward(float n, float i, float nref) { return nref * i < 0.0 ? n : -n; }",
        |v| format!("{v} halfway_faceforward({v} n, {v} i, {v} nref) {{ return faceforward(n, i, nref); }}"),
    )
}

fn matrix_comp_mult() -> String {
    (2..=4)
        .map(|n| {
            let columns: Vec<String> = (0..n).map(|c| format!("x[{c}] * y[{c}]")).collect();
            format!(
                "mat{n} halfway_matrixCompMult(mat{n} x, mat{n} y) {{ return mat{n}({}); }}\n",
                columns.join(", ")
            )
        })
        .collect()
}
