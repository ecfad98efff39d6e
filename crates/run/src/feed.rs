//! What the names in a program mean, for runners that are told names rather than
//! locations: the GL runner (which asks GL for the active attributes and uniforms) and the
//! cross-check (which feeds halfway's translation the same values on Vulkan).
//!
//! Attributes are fed by what their name says: a name containing `normal` takes the mesh's
//! normals, `uv`/`texcoord`/`tex` its texture coordinates, `pos`/`vertex` its positions
//! (`inputPosition`, `position`, `a_position`, `aVertex`), case aside. Uniforms come from the
//! caller's values first (a `--uniforms` file), then from the scene where the name is a
//! canonical one (`uniforms::value`). Samplers sample the generated texture of their name
//! ([`Texture::generated`]), on both sides.

use std::collections::BTreeMap;

use crate::scene::mesh::Mesh;
use crate::scene::Scene;
use halfway::interface::Attribute;

use super::texture::{Texture, TextureKind};
use super::uniforms::{self, ClipDepth, Value, VertexStream};
use super::Error;

/// What the names in a program mean. GL reports the names; the feed answers with data.
pub trait Feed {
    /// Per-vertex data for attribute `name`, `components` f32 per vertex, or why there is
    /// none.
    fn attribute(&self, name: &str, components: u32) -> Result<Vec<f32>, String>;
    /// The value of uniform `name` as the source spells it (`lightPos`, `light.position`,
    /// `lights[1].color`; an array without its `[0]`).
    fn uniform(&self, name: &str) -> Option<Value>;
    /// The texture sampler uniform `name` of `kind` samples.
    fn texture(&self, name: &str, kind: TextureKind) -> Texture;
}

/// Per-vertex data by meaning.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Geometry {
    /// Positions, normals and triangle indices (none for points).
    pub mesh: Mesh,
    /// Texture coordinates: the position's x and y mapped from [−1, 1] to [0, 1] (a planar
    /// projection: no seam, and the full-screen quad gets the usual 0..1 square).
    pub uvs: Vec<[f32; 2]>,
}

impl Geometry {
    /// `mesh` with planar texture coordinates made from its positions.
    pub fn new(mesh: Mesh) -> Geometry {
        let uvs = mesh
            .positions
            .iter()
            .map(|p| [p[0] * 0.5 + 0.5, p[1] * 0.5 + 0.5])
            .collect();
        Geometry { mesh, uvs }
    }

    /// Two triangles covering clip space (z = 0), counter-clockwise.
    pub fn full_screen_quad() -> Geometry {
        Geometry::new(Mesh {
            positions: vec![
                [-1.0, -1.0, 0.0],
                [1.0, -1.0, 0.0],
                [1.0, 1.0, 0.0],
                [-1.0, 1.0, 0.0],
            ],
            normals: vec![[0.0, 0.0, 1.0]; 4],
            indices: vec![0, 1, 2, 0, 2, 3],
        })
    }

    /// A `side` × `side` grid of points in clip space (x, y in [−0.75, 0.75], z = 0), for
    /// point sprites; drawn without indices.
    pub fn point_grid(side: u32) -> Geometry {
        let step = |i: u32| -0.75 + 1.5 * i as f32 / (side.max(2) - 1) as f32;
        let positions = (0..side * side)
            .map(|k| [step(k % side), step(k / side), 0.0])
            .collect::<Vec<_>>();
        Geometry::new(Mesh {
            normals: vec![[0.0, 0.0, 1.0]; positions.len()],
            positions,
            indices: Vec::new(),
        })
    }

    /// The number of vertices, what a draw without indices draws.
    pub fn vertex_count(&self) -> u32 {
        self.mesh.positions.len() as u32
    }

    /// `components` numbers per vertex for an attribute called `name`: the stream its name
    /// means, cut to `components` or padded as `vec4(p, 1)`, `vec4(n, 0)`, `vec4(uv, 0, 1)`.
    pub fn stream(&self, name: &str, components: u32) -> Result<Vec<f32>, String> {
        let lower = name.to_ascii_lowercase();
        let (source, pad): (Vec<[f32; 4]>, _) = if lower.contains("normal") {
            (
                self.mesh
                    .normals
                    .iter()
                    .map(|n| [n[0], n[1], n[2], 0.0])
                    .collect(),
                "normal",
            )
        } else if lower.contains("uv")
            || lower.contains("texcoord")
            || (lower.contains("tex") && !lower.contains("vertex"))
        {
            (
                self.uvs.iter().map(|t| [t[0], t[1], 0.0, 1.0]).collect(),
                "uv",
            )
        } else if lower.contains("pos") || lower.contains("vertex") {
            (
                self.mesh
                    .positions
                    .iter()
                    .map(|p| [p[0], p[1], p[2], 1.0])
                    .collect(),
                "position",
            )
        } else {
            return Err(
                "its name means no mesh stream (expected one containing `pos`/`vertex`, `normal`, or `uv`/`texcoord`)"
                    .into(),
            );
        };
        if !(1..=4).contains(&components) {
            return Err(format!("a {pad} has 1 to 4 components, not {components}"));
        }
        Ok(source
            .iter()
            .flat_map(|v| v[..components as usize].to_vec())
            .collect())
    }
}

/// The scene's values and the caller's, by name.
#[derive(Clone, Debug)]
pub struct SceneFeed<'a> {
    /// Camera, light and material behind the canonical uniform names.
    pub scene: &'a Scene,
    /// The vertex streams attributes are fed from.
    pub geometry: &'a Geometry,
    /// The depth range the program's `projection` uniform must map to.
    pub clip: ClipDepth,
    /// The caller's uniform values by source name; they win over the scene's.
    pub values: &'a BTreeMap<String, Value>,
    /// Attribute names another writer gave the inputs (naga's GLSL calls location N
    /// `_p2vs_locationN`), mapped back to the source names the streams are chosen by.
    pub aliases: BTreeMap<String, String>,
}

impl SceneFeed<'_> {
    /// The value of a uniform named `name`.
    pub fn value(&self, name: &str) -> Option<Value> {
        self.values
            .get(name)
            .cloned()
            .or_else(|| uniforms::value(self.scene, name, self.clip))
    }

    /// The vertex streams of a translated stage's attributes (the Vulkan side of a
    /// cross-check: the locations are the interface map's, the data the same as GL's).
    pub fn vertex_streams(&self, attributes: &[Attribute]) -> Result<Vec<VertexStream>, Error> {
        attributes
            .iter()
            .map(|a| {
                let components = match a.ty.as_str() {
                    "float" => 1,
                    t if t.starts_with("vec") => t[3..].parse().unwrap_or(0),
                    other => {
                        return Err(Error::Interface(format!(
                            "attribute `{}` has type {other}; only float and vecN can be fed",
                            a.name
                        )))
                    }
                };
                let data = self.geometry.stream(&a.name, components).map_err(|why| {
                    Error::Interface(format!("cannot feed attribute `{}`: {why}", a.name))
                })?;
                Ok(VertexStream {
                    location: a.location,
                    components,
                    data,
                })
            })
            .collect()
    }

    /// Maps naga's GLSL input names to the source names of `attributes` by location.
    pub fn with_glsl_aliases(mut self, attributes: &[Attribute]) -> Self {
        for a in attributes {
            self.aliases
                .insert(format!("_p2vs_location{}", a.location), a.name.clone());
        }
        self
    }
}

impl Feed for SceneFeed<'_> {
    fn attribute(&self, name: &str, components: u32) -> Result<Vec<f32>, String> {
        let name = self.aliases.get(name).map_or(name, String::as_str);
        self.geometry.stream(name, components)
    }

    fn uniform(&self, name: &str) -> Option<Value> {
        self.value(name)
    }

    fn texture(&self, name: &str, kind: TextureKind) -> Texture {
        Texture::generated(kind, name)
    }
}
