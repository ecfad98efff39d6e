//! The scene's triangles: a UV sphere with analytic normals and a plane, in world space (or
//! the user's mesh, `obj.rs`, a square, a grid of points).

use super::{Scene, Shape};

/// Indexed triangles with per-vertex position and normal (world space, f32 as the GPU gets
/// them).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Object-space positions (the `inputPosition` attribute).
    pub positions: Vec<[f32; 3]>,
    /// Object-space unit normals (the `inputNormal` attribute).
    pub normals: Vec<[f32; 3]>,
    /// Counter-clockwise seen from outside.
    pub indices: Vec<u32>,
    /// Texture coordinates where the mesh has its own (an OBJ file's `vt`); empty, the feed
    /// projects them from the positions.
    pub uvs: Vec<[f32; 2]>,
}

/// The user's mesh of `scene` where it names one, else its sphere (and plane, when on), its
/// square, or its grid of points.
pub fn scene_mesh(scene: &Scene) -> Mesh {
    let g = &scene.geometry;
    if let Some(mesh) = &g.loaded {
        return mesh.clone();
    }
    match g.shape {
        Shape::Points => return point_grid(4),
        Shape::Quad => return quad(),
        Shape::Sphere => {}
    }
    let mut mesh = uv_sphere(g.sphere_radius, g.sphere_stacks, g.sphere_slices);
    if g.plane {
        append_plane(&mut mesh, g.plane_y, g.plane_half_size);
    }
    mesh
}

/// A UV sphere at the origin: `stacks` rings of `slices` quads, normals exact.
pub fn uv_sphere(radius: f64, stacks: u32, slices: u32) -> Mesh {
    let mut mesh = Mesh::default();
    for i in 0..=stacks {
        let theta = std::f64::consts::PI * i as f64 / stacks as f64; // from +Y down
        for j in 0..=slices {
            let phi = 2.0 * std::f64::consts::PI * j as f64 / slices as f64;
            let n = [
                theta.sin() * phi.sin(),
                theta.cos(),
                theta.sin() * phi.cos(),
            ];
            mesh.normals.push(n.map(|x| x as f32));
            mesh.positions.push(n.map(|x| (x * radius) as f32));
        }
    }
    let row = slices + 1;
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b) = (i * row + j, (i + 1) * row + j);
            if i != 0 {
                mesh.indices.extend([a, b, a + 1]);
            }
            if i != stacks - 1 {
                mesh.indices.extend([a + 1, b, b + 1]);
            }
        }
    }
    mesh
}

/// A horizontal square at height `y`, facing +Y.
fn append_plane(mesh: &mut Mesh, y: f64, half: f64) {
    let base = mesh.positions.len() as u32;
    for (x, z) in [(-half, -half), (-half, half), (half, half), (half, -half)] {
        mesh.positions.push([x as f32, y as f32, z as f32]);
        mesh.normals.push([0.0, 1.0, 0.0]);
    }
    mesh.indices
        .extend([base, base + 1, base + 2, base, base + 2, base + 3]);
}

/// A `side` × `side` grid of points in clip space (x, y in [−0.75, 0.75], z = 0), normals
/// along +z, no indices (drawn as points).
pub fn point_grid(side: u32) -> Mesh {
    let step = |i: u32| -0.75 + 1.5 * i as f32 / (side.max(2) - 1) as f32;
    let positions = (0..side * side)
        .map(|k| [step(k % side), step(k / side), 0.0])
        .collect::<Vec<_>>();
    Mesh {
        normals: vec![[0.0, 0.0, 1.0]; positions.len()],
        positions,
        indices: Vec::new(),
        uvs: Vec::new(),
    }
}

/// The square x, y in [−1, 1] at z = 0, facing +z, counter-clockwise: in world space the
/// scene's quad, in clip space the full-screen one.
pub fn quad() -> Mesh {
    Mesh {
        positions: vec![
            [-1.0, -1.0, 0.0],
            [1.0, -1.0, 0.0],
            [1.0, 1.0, 0.0],
            [-1.0, 1.0, 0.0],
        ],
        normals: vec![[0.0, 0.0, 1.0]; 4],
        indices: vec![0, 1, 2, 0, 2, 3],
        uvs: Vec::new(),
    }
}
