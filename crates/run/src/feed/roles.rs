//! Uniforms by role: the scene values a uniform may stand for whatever it is called, the
//! spellings a role is guessed from, and the types each role fits.

use super::streams::words;
use crate::scene::math::{self, Mat4};
use crate::scene::Scene;
use crate::uniforms::{projection, ClipDepth, Value};

/// A scene value a uniform can be bound to. The scene's model matrix is the identity (its
/// mesh is in world space), so `model_view` is the view matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// Object → world: the identity.
    Model,
    /// World → view (the camera).
    View,
    /// View → clip (GL's; with z remapped to [0, w] for a D3D-style program).
    Projection,
    /// Object → view.
    ModelView,
    /// Object → clip.
    ModelViewProjection,
    /// The inverse transpose of the model-view (mat3, or mat4 with the last row and column
    /// of the identity).
    NormalMatrix,
    /// The inverse of [`Role::Model`].
    InverseModel,
    /// The inverse of [`Role::View`] (view → world).
    InverseView,
    /// The inverse of [`Role::Projection`].
    InverseProjection,
    /// The inverse of [`Role::ModelView`].
    InverseModelView,
    /// The inverse of [`Role::ModelViewProjection`].
    InverseModelViewProjection,
    /// The camera's eye in world space (vec3, or vec4 with w = 1).
    CameraPosition,
    /// The light's position as the canonical shaders take it, in view space (vec3/vec4).
    LightPosition,
    /// The image's width and height in pixels (vec2).
    ViewportSize,
    /// Seconds: the frame is drawn at t = 1, so that `sin(time)` is not 0 (float).
    Time,
}

/// Every role with the name the feed file gives it.
const ROLES: [(&str, Role); 15] = [
    ("model", Role::Model),
    ("view", Role::View),
    ("projection", Role::Projection),
    ("model_view", Role::ModelView),
    ("model_view_projection", Role::ModelViewProjection),
    ("normal_matrix", Role::NormalMatrix),
    ("inverse_model", Role::InverseModel),
    ("inverse_view", Role::InverseView),
    ("inverse_projection", Role::InverseProjection),
    ("inverse_model_view", Role::InverseModelView),
    (
        "inverse_model_view_projection",
        Role::InverseModelViewProjection,
    ),
    ("camera_position", Role::CameraPosition),
    ("light_position", Role::LightPosition),
    ("viewport_size", Role::ViewportSize),
    ("time", Role::Time),
];

/// Spellings users give each role, as the words of the name joined (prefix words `u`, `a`
/// and `uniform` left out): `u_mvp`, `uMVPMatrix` and `modelViewProjectionMatrix` all say
/// `model_view_projection`.
const SPELLINGS: [(&str, Role); 44] = [
    ("mvp", Role::ModelViewProjection),
    ("mvpmatrix", Role::ModelViewProjection),
    ("modelviewprojection", Role::ModelViewProjection),
    ("modelviewprojectionmatrix", Role::ModelViewProjection),
    ("worldviewprojection", Role::ModelViewProjection),
    ("wvp", Role::ModelViewProjection),
    ("pmv", Role::ModelViewProjection),
    ("pmvmatrix", Role::ModelViewProjection),
    ("projectionmodelview", Role::ModelViewProjection),
    ("projectionmodelviewmatrix", Role::ModelViewProjection),
    ("mv", Role::ModelView),
    ("mvmatrix", Role::ModelView),
    ("modelview", Role::ModelView),
    ("modelviewmatrix", Role::ModelView),
    ("worldview", Role::ModelView),
    ("p", Role::Projection),
    ("pmatrix", Role::Projection),
    ("proj", Role::Projection),
    ("projmatrix", Role::Projection),
    ("projection", Role::Projection),
    ("projectionmatrix", Role::Projection),
    ("view", Role::View),
    ("viewmatrix", Role::View),
    ("vmatrix", Role::View),
    ("model", Role::Model),
    ("modelmatrix", Role::Model),
    ("mmatrix", Role::Model),
    ("world", Role::Model),
    ("worldmatrix", Role::Model),
    ("normalmatrix", Role::NormalMatrix),
    ("nmatrix", Role::NormalMatrix),
    ("normalmat", Role::NormalMatrix),
    ("camerapos", Role::CameraPosition),
    ("cameraposition", Role::CameraPosition),
    ("eye", Role::CameraPosition),
    ("eyepos", Role::CameraPosition),
    ("eyeposition", Role::CameraPosition),
    ("lightpos", Role::LightPosition),
    ("lightposition", Role::LightPosition),
    ("resolution", Role::ViewportSize),
    ("viewportsize", Role::ViewportSize),
    ("screensize", Role::ViewportSize),
    ("time", Role::Time),
    ("globaltime", Role::Time),
];

/// The role names the feed file takes, for messages.
pub fn names() -> String {
    ROLES
        .iter()
        .map(|(n, _)| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

impl Role {
    /// The role a feed file names (`"model_view_projection"`), if any.
    pub fn named(name: &str) -> Option<Role> {
        ROLES.iter().find(|(n, _)| *n == name).map(|(_, r)| *r)
    }

    /// The role a uniform's spelling says, if one does (the last component of
    /// `camera.position`-style names is not enough: the whole name is read).
    pub fn guess(name: &str) -> Option<Role> {
        let words = words(name);
        let skip = words
            .iter()
            .take_while(|w| matches!(w.as_str(), "u" | "a" | "uniform" | "i"))
            .count();
        let joined: String = words[skip.min(words.len())..].concat();
        SPELLINGS
            .iter()
            .find(|(s, _)| *s == joined)
            .map(|(_, r)| *r)
    }

    /// The feed file's name of the role.
    pub fn name(self) -> &'static str {
        ROLES
            .iter()
            .find(|(_, r)| *r == self)
            .map_or("?", |(n, _)| n)
    }

    /// The GLSL types a uniform of this role may have.
    pub fn types(self) -> &'static [&'static str] {
        match self {
            Role::NormalMatrix => &["mat3", "mat4"],
            Role::CameraPosition | Role::LightPosition => &["vec3", "vec4"],
            Role::ViewportSize => &["vec2"],
            Role::Time => &["float"],
            _ => &["mat4"],
        }
    }

    /// The role's value in `scene`, for a uniform of type `ty` (one of [`Role::types`]).
    pub fn value(self, scene: &Scene, clip: ClipDepth, ty: &str) -> Value {
        let identity: Mat4 = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let view = scene.view();
        let proj = projection(scene, clip);
        let mvp = math::mul(&proj, &view);
        let point = |p: [f64; 3]| {
            let mut v = p.to_vec();
            if ty == "vec4" {
                v.push(1.0);
            }
            Value::Floats(v)
        };
        let m = match self {
            Role::Model | Role::InverseModel => identity,
            Role::View | Role::ModelView => view,
            Role::Projection => proj,
            Role::ModelViewProjection => mvp,
            Role::NormalMatrix => math::normal_matrix(&view),
            Role::InverseView | Role::InverseModelView => math::inverse_similarity(&view),
            Role::InverseProjection => math::inverse(&proj),
            Role::InverseModelViewProjection => math::inverse(&mvp),
            Role::CameraPosition => return point(scene.camera.eye),
            Role::LightPosition => return point(scene.light.position),
            Role::ViewportSize => {
                return Value::Floats(vec![scene.width as f64, scene.height as f64])
            }
            Role::Time => return Value::Floats(vec![1.0]),
        };
        Value::Matrix(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn role_spellings_users_write_are_guessed() {
        let cases = [
            ("u_mvp", Some(Role::ModelViewProjection)),
            ("uMVPMatrix", Some(Role::ModelViewProjection)),
            ("u_modelViewProjection", Some(Role::ModelViewProjection)),
            ("modelViewMatrix", Some(Role::ModelView)),
            ("uPMatrix", Some(Role::Projection)),
            ("projectionMatrix", Some(Role::Projection)),
            ("normalMatrix", Some(Role::NormalMatrix)),
            ("u_resolution", Some(Role::ViewportSize)),
            ("iTime", Some(Role::Time)),
            ("cameraPosition", Some(Role::CameraPosition)),
            ("u_tint", None),
        ];
        for (name, want) in cases {
            assert_eq!(Role::guess(name), want, "{name}");
        }
        for (name, role) in ROLES {
            assert_eq!(Role::named(name), Some(role));
            assert_eq!(role.name(), name);
        }
    }

    #[test]
    fn inverse_roles_undo_their_matrix() {
        let scene = Scene::default();
        for (m, inv) in [
            (Role::Projection, Role::InverseProjection),
            (Role::ModelViewProjection, Role::InverseModelViewProjection),
            (Role::View, Role::InverseView),
        ] {
            let (Value::Matrix(a), Value::Matrix(b)) = (
                m.value(&scene, ClipDepth::MinusOneToOne, "mat4"),
                inv.value(&scene, ClipDepth::MinusOneToOne, "mat4"),
            ) else {
                panic!("matrices expected");
            };
            let p = math::mul(&a, &b);
            for (c, col) in p.iter().enumerate() {
                for (r, x) in col.iter().enumerate() {
                    let want = if c == r { 1.0 } else { 0.0 };
                    assert!((x - want).abs() < 1e-9, "{m:?}: {p:?}");
                }
            }
        }
    }
}
