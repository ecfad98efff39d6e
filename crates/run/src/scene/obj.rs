//! A user's mesh from a Wavefront OBJ file (through `tobj`): triangulated, one index per
//! vertex, every object of the file in one mesh; its normals and texture coordinates where
//! the file has them, else area-weighted vertex normals and (in the feed) planar
//! coordinates.

use std::path::Path;

use super::mesh::Mesh;

/// The vertices a mesh may have: the runners index them with u32, and a file this large is
/// more likely a mistake than a test scene.
const MAX_VERTICES: usize = 1 << 24;

/// Reads `path`; the error says why the file cannot be drawn (missing, malformed, empty).
pub fn load(path: &Path) -> Result<Mesh, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read it: {e}"))?;
    let options = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ..Default::default()
    };
    // Materials are not drawn: a `mtllib` the file names is not opened.
    let (models, _) = tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| format!("not a valid OBJ file: {e}"))?;
    let mut mesh = Mesh::default();
    let mut all_normals = true;
    let mut all_uvs = true;
    for model in &models {
        let m = &model.mesh;
        let base = mesh.positions.len() as u32;
        let count = m.positions.len() / 3;
        mesh.positions
            .extend(m.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]));
        all_normals &= m.normals.len() == 3 * count;
        all_uvs &= m.texcoords.len() == 2 * count;
        if all_normals {
            mesh.normals
                .extend(m.normals.chunks_exact(3).map(|n| [n[0], n[1], n[2]]));
        }
        if all_uvs {
            mesh.uvs
                .extend(m.texcoords.chunks_exact(2).map(|t| [t[0], t[1]]));
        }
        mesh.indices.extend(m.indices.iter().map(|i| base + i));
    }
    if let Some(i) = mesh
        .indices
        .iter()
        .find(|&&i| i as usize >= mesh.positions.len())
    {
        return Err(format!(
            "a face names vertex {i} of {}",
            mesh.positions.len()
        ));
    }
    if mesh.indices.is_empty() {
        return Err("the file has no faces".into());
    }
    if mesh.positions.len() > MAX_VERTICES {
        return Err(format!(
            "{} vertices; at most {MAX_VERTICES} are drawn",
            mesh.positions.len()
        ));
    }
    if !all_uvs {
        mesh.uvs.clear();
    }
    if !all_normals {
        mesh.normals = vertex_normals(&mesh.positions, &mesh.indices);
    }
    Ok(mesh)
}

/// Each vertex's normal: the sum of its faces' cross products (so larger faces weigh more),
/// normalised; (0, 0, 1) where the faces cancel.
fn vertex_normals(positions: &[[f32; 3]], indices: &[u32]) -> Vec<[f32; 3]> {
    let mut sum = vec![[0.0f64; 3]; positions.len()];
    for t in indices.chunks_exact(3) {
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| positions[i as usize].map(f64::from));
        let (u, v) = (
            [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
            [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
        );
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        for &i in t {
            for k in 0..3 {
                sum[i as usize][k] += n[k];
            }
        }
    }
    sum.iter()
        .map(|n| {
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            if len > 0.0 {
                n.map(|x| (x / len) as f32)
            } else {
                [0.0, 0.0, 1.0]
            }
        })
        .collect()
}
