//! The scene the runners draw and the reference shades: camera, light, material, geometry
//! and image size. A TOML file (`halfway render --scene FILE`) sets any part of it; every
//! field has the canonical default, so an empty file is the canonical scene.

pub mod math;
pub mod mesh;
pub mod obj;
mod variant;

pub use variant::SceneVariant;

use serde::{Deserialize, Serialize};

/// Which canonical program shades the scene.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Program {
    /// `blinn_phong.vert` + `blinn_phong.frag`: lit per fragment.
    #[default]
    BlinnPhong,
    /// `blinn_phong_gouraud.vert` + `.frag`: lit per vertex, colour interpolated.
    BlinnPhongGouraud,
    /// `blinn_phong.hlsl`, `VSMain` + `PSMain`.
    Hlsl,
}

/// The specular model: the `mode` uniform.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Specular {
    /// `mode` 0: (N·H)^shininess with the halfway vector H.
    #[default]
    BlinnPhong,
    /// `mode` 1: (R·V)^(shininess/4).
    Phong,
}

impl Specular {
    /// The `mode` uniform's value for this model.
    pub fn mode(self) -> i32 {
        match self {
            Specular::BlinnPhong => 0,
            Specular::Phong => 1,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
/// The camera: the view and projection matrices the vertex stage gets.
pub struct Camera {
    /// World-space eye position.
    pub eye: [f64; 3],
    /// The point it looks at.
    pub target: [f64; 3],
    /// The world's up direction.
    pub up: [f64; 3],
    /// Vertical field of view in degrees.
    pub fov_y_degrees: f64,
    /// Near clipping distance.
    pub near: f64,
    /// Far clipping distance.
    pub far: f64,
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            eye: [0.0, 0.0, 3.0],
            target: [0.0, 0.0, 0.0],
            up: [0.0, 1.0, 0.0],
            fov_y_degrees: 45.0,
            near: 0.1,
            far: 100.0,
        }
    }
}

/// The point light. Its position is in view space, as the canonical shaders expect it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Light {
    /// View-space position.
    pub position: [f64; 3],
    /// Linear RGB colour.
    pub color: [f64; 3],
    /// Power for the diffuse term (and the specular term in the GLSL shaders).
    pub power: f64,
    /// Power for the specular term in the HLSL shader (`PointLight.specularPower`).
    pub specular_power: f64,
}

impl Default for Light {
    fn default() -> Self {
        Light {
            position: [1.0, 1.0, 1.0],
            color: [1.0, 1.0, 1.0],
            power: 40.0,
            specular_power: 40.0,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
/// The material: the canonical shaders' colour and specular uniforms.
pub struct Material {
    /// Ambient colour (`ambientColor`), linear RGB.
    pub ambient: [f64; 3],
    /// Diffuse colour (`diffuseColor`), linear RGB.
    pub diffuse: [f64; 3],
    /// Specular colour (`specColor`), linear RGB.
    pub specular: [f64; 3],
    /// Specular exponent (`shininess`).
    pub shininess: f64,
    /// Blinn–Phong or Phong (the `mode` uniform).
    pub specular_model: Specular,
    /// Display gamma (`screenGamma`).
    pub screen_gamma: f64,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: [0.1, 0.0, 0.0],
            diffuse: [0.5, 0.0, 0.0],
            specular: [1.0, 1.0, 1.0],
            shininess: 16.0,
            specular_model: Specular::BlinnPhong,
            screen_gamma: 2.2,
        }
    }
}

/// What the scene draws.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    /// The sphere (and the plane, when on), as triangles.
    #[default]
    Sphere,
    /// A square of side 2 at z = 0 facing the camera (+z), as two triangles: a surface
    /// without silhouettes, where a texture's level of detail is well conditioned.
    Quad,
    /// A 4 × 4 grid of points in clip space (x, y in [−0.75, 0.75], z = 0), for point
    /// sprites: the vertex shader writes `gl_PointSize`.
    Points,
}

/// The geometry: a UV sphere at the world origin, and a plane under it for grazing angles;
/// or a grid of points.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Geometry {
    /// The sphere and plane, a square (`shape = "quad"`) or points (`shape = "points"`).
    pub shape: Shape,
    /// A Wavefront OBJ file drawn instead of the sphere and plane (`mesh = "model.obj"`, a
    /// path relative to the scene file), with its normals and texture coordinates where it
    /// has them. [`Scene::from_toml`] reads it into [`Geometry::loaded`].
    pub mesh: Option<toml::Spanned<String>>,
    /// The triangles of [`Geometry::mesh`], once read; a host that builds a scene in code
    /// sets it itself ([`obj::load`]).
    #[serde(skip)]
    pub loaded: Option<mesh::Mesh>,
    /// Sphere radius.
    pub sphere_radius: f64,
    /// Rings from pole to pole.
    pub sphere_stacks: u32,
    /// Segments around the axis.
    pub sphere_slices: u32,
    /// Whether the plane is drawn.
    pub plane: bool,
    /// World-space height of the plane (y).
    pub plane_y: f64,
    /// Half the plane's side length.
    pub plane_half_size: f64,
}

impl Default for Geometry {
    fn default() -> Self {
        Geometry {
            shape: Shape::Sphere,
            mesh: None,
            loaded: None,
            sphere_radius: 1.0,
            sphere_stacks: 32,
            sphere_slices: 64,
            plane: true,
            plane_y: -1.0,
            plane_half_size: 4.0,
        }
    }
}

/// How the colour attachment stores the shader's output.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Encoding {
    /// UNORM8: the shader's own gamma `pow` encodes the colour.
    #[default]
    Unorm,
    /// SRGB8: the attachment encodes it, so the shader specialised to the scene leaves its
    /// gamma `pow` out (screenGamma fixed to 1). sRGB's curve is not `pow(c, 1/2.2)`: the
    /// image changes, measured in the specialisation tests.
    Srgb,
}

/// Everything one render needs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scene {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The canonical program that shades it.
    pub program: Program,
    /// The camera.
    pub camera: Camera,
    /// The light.
    pub light: Light,
    /// The material.
    pub material: Material,
    /// The sphere and the plane.
    pub geometry: Geometry,
    /// Clear colour, linear RGBA.
    pub background: [f64; 4],
    /// Uniforms that stay uniforms when the shaders are specialised to this scene (`halfway
    /// specialize`, `halfway render --specialize`); every other uniform the scene sets is
    /// folded into the code. Spans locate errors in the scene file.
    pub dynamic: Vec<toml::Spanned<String>>,
    /// Values for uniforms or `override`s / spec constants the scene has no field for, by
    /// name: `[constants]` then `NAME = 1.5`, `NAME = [1.0, 0.0, 0.0]`, `NAME = true`.
    pub constants: std::collections::BTreeMap<String, toml::Spanned<toml::Value>>,
    /// The colour attachment's encoding, for the specialised pair (`render --specialize`).
    pub encoding: Encoding,
    /// Values a host laid out itself, by source name (`light.position`, `lamps[1].color`),
    /// components in order; they win over the scene's own. Never read from a scene file:
    /// `halfway_run::smoke` fills it from a host's uniform block bytes
    /// (`smoke::Program::uniform_block`).
    #[serde(skip)]
    pub uniforms: std::collections::BTreeMap<String, Vec<f64>>,
    /// The user's feed file (`--feed`): uniform values and roles, attribute streams, and
    /// whether a uniform left unfed is an error. Never read from a scene file: every runner
    /// that draws the scene feeds the program through it ([`crate::feed`]).
    #[serde(skip)]
    pub feed: crate::feed::FeedFile,
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            width: 256,
            height: 256,
            program: Program::default(),
            camera: Camera::default(),
            light: Light::default(),
            material: Material::default(),
            geometry: Geometry::default(),
            background: [0.0, 0.0, 0.0, 1.0],
            dynamic: Vec::new(),
            constants: std::collections::BTreeMap::new(),
            encoding: Encoding::Unorm,
            uniforms: std::collections::BTreeMap::new(),
            feed: crate::feed::FeedFile::default(),
        }
    }
}

impl Scene {
    /// Reads a scene from TOML; absent fields keep their defaults.
    pub fn from_toml(file: &str, text: &str) -> Result<Scene, halfway::Diagnostic> {
        let scene: Scene = toml::from_str(text).map_err(|e| {
            let diag = halfway::Diagnostic::error(file, format!("invalid scene: {}", e.message()));
            match e.span() {
                Some(span) => diag.with_span(span),
                None => diag,
            }
        })?;
        let mut scene = scene;
        if let Some(name) = &scene.geometry.mesh {
            let span = name.span();
            let at = |message: String| {
                let mut d = halfway::Diagnostic::error(file, message).with_span(span.clone());
                d.line_col = d.line_col(text);
                d
            };
            if scene.geometry.shape != Shape::Sphere {
                return Err(at(
                    "a mesh is drawn instead of the sphere: leave `shape` out".into(),
                ));
            }
            let path = std::path::Path::new(file)
                .parent()
                .unwrap_or(std::path::Path::new(""))
                .join(name.get_ref());
            scene.geometry.loaded = Some(
                obj::load(&path).map_err(|why| at(format!("mesh `{}`: {why}", path.display())))?,
            );
        }
        scene.check(file)?;
        Ok(scene)
    }

    /// Rejects scenes no runner can draw, with a message that says which field.
    pub fn check(&self, file: &str) -> Result<(), halfway::Diagnostic> {
        let err = |m: String| Err(halfway::Diagnostic::error(file, m));
        if !(1..=8192).contains(&self.width) || !(1..=8192).contains(&self.height) {
            return err(format!(
                "image size {}x{} is outside 1..=8192",
                self.width, self.height
            ));
        }
        if self.geometry.sphere_stacks < 2
            || self.geometry.sphere_slices < 3
            || self.geometry.sphere_stacks > 4096
            || self.geometry.sphere_slices > 4096
        {
            return err("sphere_stacks must be in 2..=4096 and sphere_slices in 3..=4096".into());
        }
        if self.geometry.mesh.is_some() && self.geometry.loaded.is_none() {
            return err("the scene names a mesh that was not read: `Scene::from_toml` reads it, a host sets `geometry.loaded`".into());
        }
        let c = &self.camera;
        if !(c.near > 0.0 && c.far > c.near && c.fov_y_degrees > 0.0 && c.fov_y_degrees < 180.0) {
            return err("camera needs 0 < near < far and 0 < fov_y_degrees < 180".into());
        }
        Ok(())
    }

    /// The view matrix (world → view space, the camera at the origin looking down −Z).
    pub fn view(&self) -> math::Mat4 {
        math::look_at(self.camera.eye, self.camera.target, self.camera.up)
    }

    /// GL's perspective projection (view space → clip space with z in [−w, w]), as the legacy
    /// shaders expect it; the lowering remaps z for Vulkan.
    pub fn projection(&self) -> math::Mat4 {
        let aspect = self.width as f64 / self.height as f64;
        math::perspective_gl(
            self.camera.fov_y_degrees.to_radians(),
            aspect,
            self.camera.near,
            self.camera.far,
        )
    }
}
