//! Vertex attributes by meaning: the streams a geometry offers, the spellings a name is
//! guessed from, and the numbers an attribute of `components` floats gets.

use crate::scene::mesh::Mesh;

/// What an attribute is fed from.
#[derive(Clone, Debug, PartialEq)]
pub enum Stream {
    /// The mesh's positions (w = 1 for a vec4 attribute).
    Position,
    /// The mesh's unit normals (w = 0).
    Normal,
    /// Planar texture coordinates: x and y of the position mapped from [−1, 1] to [0, 1]
    /// (z = 0, w = 1 beyond them).
    Uv,
    /// A smooth colour field, different on each vertex of the built-in geometries so that
    /// two varyings swapped show: with (x̂, ŷ, ẑ) the position over the largest coordinate
    /// of the mesh, colour = (0.5 + 0.5ŷ, 0.5 + 0.5ẑ, 0.5 − 0.5x̂, 1).
    Color,
    /// A unit tangent across the normal, around the y axis: normalize(n.z, 0, −n.x), or
    /// (1, 0, 0) where the normal is along y (w = 1, the handedness).
    Tangent,
    /// The vertex number, 0, 1, 2, … (as a float).
    Index,
    /// The same 1 to 4 numbers on every vertex.
    Constant(Vec<f64>),
    /// One list of numbers per vertex, given in the feed file.
    PerVertex(Vec<Vec<f64>>),
}

/// The stream names the feed file's `[attributes]` table takes, for messages.
pub const NAMES: &str = "`position`, `normal`, `uv`, `color`, `tangent`, `index`, a constant list of 1 to 4 numbers, or a list of per-vertex lists";

impl Stream {
    /// The stream a feed file names (`"color"`), if any.
    pub fn named(name: &str) -> Option<Stream> {
        Some(match name {
            "position" => Stream::Position,
            "normal" => Stream::Normal,
            "uv" => Stream::Uv,
            "color" => Stream::Color,
            "tangent" => Stream::Tangent,
            "index" => Stream::Index,
            _ => return None,
        })
    }

    /// The stream a name's spelling says, if one does: the name is cut into words (snake
    /// case, camel case, digits: `aVertexColor` is `a vertex color`) and the first match
    /// wins in this order, so that `aVertexNormal` is a normal, not a position: normal,
    /// tangent, colour (`color`, `colour`, `col`, `rgb`, `rgba`), texture coordinates
    /// (`uv`, `texcoord`, `st`, `tex` + `coord`, `texture`), position (`position`, `pos`,
    /// `vertex`, `vert`, `xyz`).
    pub fn guess(name: &str) -> Option<Stream> {
        let words = words(name.rsplit('.').next().unwrap_or(name));
        let has = |set: &[&str]| words.iter().any(|w| set.contains(&w.as_str()));
        if has(&["normal", "normals", "norm", "nrm"]) {
            Some(Stream::Normal)
        } else if has(&["tangent", "tangents"]) {
            Some(Stream::Tangent)
        } else if has(&["color", "colour", "colors", "colours", "col", "rgb", "rgba"]) {
            Some(Stream::Color)
        } else if has(&[
            "uv",
            "uvs",
            "texcoord",
            "texcoords",
            "st",
            "coord",
            "coords",
        ]) || (has(&["tex", "texture"]) && !has(&["id", "index", "unit"]))
        {
            Some(Stream::Uv)
        } else if has(&["position", "positions", "pos", "vertex", "vert", "xyz"]) {
            Some(Stream::Position)
        } else {
            None
        }
    }

    /// How notes and errors name the stream.
    pub fn describe(&self) -> String {
        match self {
            Stream::Position => "position".into(),
            Stream::Normal => "normal".into(),
            Stream::Uv => "uv".into(),
            Stream::Color => "color".into(),
            Stream::Tangent => "tangent".into(),
            Stream::Index => "index".into(),
            Stream::Constant(c) => format!("the constant {c:?}"),
            Stream::PerVertex(v) => format!("{} per-vertex values", v.len()),
        }
    }
}

/// A name cut into lowercase words at `_`, `.`, digits and lower-to-upper case changes;
/// a run of capitals stays one word (`uMVPMatrix` → `u mvp matrix`).
pub(super) fn words(name: &str) -> Vec<String> {
    let chars: Vec<char> = name.chars().collect();
    let mut out: Vec<String> = Vec::new();
    let mut current = String::new();
    for (i, &c) in chars.iter().enumerate() {
        if !c.is_ascii_alphabetic() {
            if !current.is_empty() {
                out.push(std::mem::take(&mut current));
            }
            continue;
        }
        let prev = i.checked_sub(1).map(|j| chars[j]);
        let next = chars.get(i + 1);
        let boundary = c.is_ascii_uppercase()
            && prev.is_some_and(|p| {
                p.is_ascii_lowercase()
                    || (p.is_ascii_uppercase() && next.is_some_and(|n| n.is_ascii_lowercase()))
            });
        if boundary && !current.is_empty() {
            out.push(std::mem::take(&mut current));
        }
        current.push(c.to_ascii_lowercase());
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

/// Per-vertex data by meaning.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Geometry {
    /// Positions, normals and triangle indices (none for points).
    pub mesh: Mesh,
    /// Texture coordinates: the mesh's own (an OBJ file's), else the position's x and y
    /// mapped from [−1, 1] to [0, 1] (a planar projection: no seam, and the full-screen quad
    /// gets the usual 0..1 square).
    pub uvs: Vec<[f32; 2]>,
}

impl Geometry {
    /// `mesh` with its own texture coordinates, or planar ones made from its positions.
    pub fn new(mesh: Mesh) -> Geometry {
        if mesh.uvs.len() == mesh.positions.len() && !mesh.uvs.is_empty() {
            return Geometry {
                uvs: mesh.uvs.clone(),
                mesh,
            };
        }
        let uvs = mesh
            .positions
            .iter()
            .map(|p| [p[0] * 0.5 + 0.5, p[1] * 0.5 + 0.5])
            .collect();
        Geometry { mesh, uvs }
    }

    /// Two triangles covering clip space (z = 0), counter-clockwise.
    pub fn full_screen_quad() -> Geometry {
        Geometry::new(crate::scene::mesh::quad())
    }

    /// A `side` × `side` grid of points in clip space ([`crate::scene::mesh::point_grid`]).
    pub fn point_grid(side: u32) -> Geometry {
        Geometry::new(crate::scene::mesh::point_grid(side))
    }

    /// The number of vertices, what a draw without indices draws.
    pub fn vertex_count(&self) -> u32 {
        self.mesh.positions.len() as u32
    }

    /// `components` numbers per vertex of `stream`: cut to `components` or padded as
    /// `vec4(p, 1)`, `vec4(n, 0)`, `vec4(uv, 0, 1)`. A constant or per-vertex list must
    /// have exactly `components` numbers (the caller checks, where it can say where).
    pub fn data(&self, stream: &Stream, components: u32) -> Result<Vec<f32>, String> {
        if !(1..=4).contains(&components) {
            return Err(format!(
                "an attribute has 1 to 4 components, not {components}"
            ));
        }
        let n = components as usize;
        let cut = |v: [f32; 4]| v[..n].to_vec();
        let m = &self.mesh;
        let data: Vec<f32> = match stream {
            Stream::Position => m
                .positions
                .iter()
                .flat_map(|p| cut([p[0], p[1], p[2], 1.0]))
                .collect(),
            Stream::Normal => m
                .normals
                .iter()
                .flat_map(|v| cut([v[0], v[1], v[2], 0.0]))
                .collect(),
            Stream::Uv => self
                .uvs
                .iter()
                .flat_map(|t| cut([t[0], t[1], 0.0, 1.0]))
                .collect(),
            Stream::Color => {
                let scale = m
                    .positions
                    .iter()
                    .flatten()
                    .fold(0.0f32, |a, x| a.max(x.abs()))
                    .max(f32::MIN_POSITIVE);
                m.positions
                    .iter()
                    .flat_map(|p| {
                        let [x, y, z] = p.map(|c| c / scale);
                        cut([0.5 + 0.5 * y, 0.5 + 0.5 * z, 0.5 - 0.5 * x, 1.0])
                    })
                    .collect()
            }
            Stream::Tangent => m
                .normals
                .iter()
                .flat_map(|v| {
                    let len = (v[2] * v[2] + v[0] * v[0]).sqrt();
                    let t = if len > 1e-6 {
                        [v[2] / len, 0.0, -v[0] / len]
                    } else {
                        [1.0, 0.0, 0.0]
                    };
                    cut([t[0], t[1], t[2], 1.0])
                })
                .collect(),
            Stream::Index => (0..m.positions.len())
                .flat_map(|i| cut([i as f32, 0.0, 0.0, 1.0]))
                .collect(),
            Stream::Constant(c) => {
                if c.len() != n {
                    return Err(format!(
                        "the constant has {} numbers; the attribute takes {n}",
                        c.len()
                    ));
                }
                let one: Vec<f32> = c.iter().map(|x| *x as f32).collect();
                one.repeat(m.positions.len())
            }
            Stream::PerVertex(lists) => {
                if lists.len() != m.positions.len() {
                    return Err(format!(
                        "{} per-vertex values are given; the mesh has {} vertices",
                        lists.len(),
                        m.positions.len()
                    ));
                }
                if let Some((i, l)) = lists.iter().enumerate().find(|(_, l)| l.len() != n) {
                    return Err(format!(
                        "vertex {i} has {} numbers; the attribute takes {n}",
                        l.len()
                    ));
                }
                lists.iter().flatten().map(|x| *x as f32).collect()
            }
        };
        Ok(data)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spellings_users_write_are_guessed() {
        let cases = [
            ("inputPosition", Some(Stream::Position)),
            ("aVertexPosition", Some(Stream::Position)),
            ("a_position", Some(Stream::Position)),
            ("vertex", Some(Stream::Position)),
            ("aPos", Some(Stream::Position)),
            ("inputNormal", Some(Stream::Normal)),
            ("aVertexNormal", Some(Stream::Normal)),
            ("aVertexColor", Some(Stream::Color)),
            ("a_colour", Some(Stream::Color)),
            ("color", Some(Stream::Color)),
            ("aTextureCoord", Some(Stream::Uv)),
            ("a_texCoord0", Some(Stream::Uv)),
            ("uv", Some(Stream::Uv)),
            ("in_st", Some(Stream::Uv)),
            ("tangent", Some(Stream::Tangent)),
            ("a_weight", None),
            ("quad_position", Some(Stream::Position)),
        ];
        for (name, want) in cases {
            assert_eq!(Stream::guess(name), want, "{name}");
        }
        assert_eq!(words("uMVPMatrix"), ["u", "mvp", "matrix"]);
    }
}
