//! The textures the runners bind to a shader's samplers: generated, deterministic RGBA8
//! images, so that GL drawing the original and lavapipe drawing the translation sample the
//! same texels. Each mip level has its own colour (blue channel) on top of a checker and a
//! gradient, so that a wrong level of detail (a lost bias, a `Lod` read as 0) changes the
//! picture; each face of a cube its own tint, so that a wrong face does too; and the name of
//! the sampler shifts the pattern, so that two samplers swapped show.

/// A 2-D texture or a cube map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextureKind {
    /// A 2-D texture (`sampler2D`).
    TwoD,
    /// A cube map (`samplerCube`).
    Cube,
}

impl TextureKind {
    /// The kind a GLSL sampler type (`sampler2D`, `samplerCube`) binds, if any.
    pub fn from_glsl(ty: &str) -> Option<TextureKind> {
        match ty {
            "sampler2D" => Some(TextureKind::TwoD),
            "samplerCube" => Some(TextureKind::Cube),
            _ => None,
        }
    }

    /// Six layers for a cube (+X, −X, +Y, −Y, +Z, −Z: GL's face order is Vulkan's layer
    /// order), one otherwise.
    pub fn faces(self) -> u32 {
        match self {
            TextureKind::TwoD => 1,
            TextureKind::Cube => 6,
        }
    }
}

/// A square RGBA8 texture with its full mip chain.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Texture {
    /// 2-D or cube.
    pub kind: TextureKind,
    /// Width and height of level 0 (a power of two).
    pub size: u32,
    /// `levels[level][face]`: tightly packed rows, row 0 at t = 0 (GL's first row given to
    /// `glTexImage2D` and Vulkan's first row of a copied image are both at t = 0, so the
    /// same bytes mean the same texels on both sides).
    pub levels: Vec<Vec<Vec<u8>>>,
}

/// Level 0's size for 2-D textures and cube faces.
const SIZE: u32 = 32;

impl Texture {
    /// The texture a sampler called `name` of `kind` is drawn with, on every runner.
    pub fn generated(kind: TextureKind, name: &str) -> Texture {
        // FNV-1a of the name: a stable shift of the pattern per sampler.
        let seed = name.bytes().fold(0x811c_9dc5u32, |h, b| {
            (h ^ b as u32).wrapping_mul(0x0100_0193)
        });
        let levels = (0..mip_levels(SIZE))
            .map(|level| {
                let size = SIZE >> level;
                (0..kind.faces())
                    .map(|face| level_pixels(size, level, face, seed))
                    .collect()
            })
            .collect();
        Texture {
            kind,
            size: SIZE,
            levels,
        }
    }

    /// Mip levels, down to 1 × 1.
    pub fn level_count(&self) -> u32 {
        self.levels.len() as u32
    }

    /// Width and height of `level`.
    pub fn level_size(&self, level: u32) -> u32 {
        (self.size >> level).max(1)
    }

    /// Whether the levels hold what `kind` and `size` say: level 0 at least 1 × 1, at most
    /// the full chain down to 1 × 1, [`TextureKind::faces`] faces per level, each of
    /// [`Texture::level_size`]² RGBA8 texels. Both runners hand the driver these bytes with
    /// the sizes the texture states, so a texture that says otherwise is refused first.
    pub fn check(&self) -> Result<(), String> {
        if self.size == 0 || self.levels.is_empty() || self.level_count() > mip_levels(self.size) {
            return Err(format!(
                "a {:?} texture of {} × {} cannot have {} mip levels",
                self.kind,
                self.size,
                self.size,
                self.levels.len()
            ));
        }
        for (level, faces) in self.levels.iter().enumerate() {
            let side = self.level_size(level as u32) as usize;
            let faces_ok = faces.len() == self.kind.faces() as usize;
            if !faces_ok || faces.iter().any(|f| f.len() != side * side * 4) {
                return Err(format!(
                    "level {level} of a {:?} texture of {} × {} must hold {} faces of {side} × {side} RGBA8 texels",
                    self.kind,
                    self.size,
                    self.size,
                    self.kind.faces()
                ));
            }
        }
        Ok(())
    }
}

/// Levels of a full chain down to 1 × 1.
fn mip_levels(size: u32) -> u32 {
    32 - size.max(1).leading_zeros()
}

/// One level of one face: red a gradient in s, green in t, both halved on a checker of 4 × 4
/// cells (shifted in s by the seed), blue the level's own value, plus a per-face tint in red and green.
fn level_pixels(size: u32, level: u32, face: u32, seed: u32) -> Vec<u8> {
    let cells = (size / 4).max(1);
    let offset = seed % size;
    let blue = (40 * level + 20).min(255) as u8;
    let tint = 24 * face;
    let mut out = Vec::with_capacity((size * size * 4) as usize);
    for y in 0..size {
        for x in 0..size {
            let ramp = |i: u32| 32 + 191 * i / (size - 1).max(1);
            let dark = ((x + offset) / cells + y / cells) % 2 == 1;
            let shade = |v: u32| if dark { v / 2 } else { v };
            out.extend_from_slice(&[
                shade(ramp(x) + tint / 2).min(255) as u8,
                shade(ramp(y) + tint / 3).min(255) as u8,
                blue,
                255,
            ]);
        }
    }
    out
}
