//! Images as the runners read them back and the reference produces them. Row 0 is the top
//! row, as in PNG files and Vulkan framebuffers (the translated shaders draw GL's picture the
//! right way up; see `back::spv`).

/// An RGBA image with `T` per channel: `u8` for UNORM/SRGB attachments, `f32` for RGBA32F
/// attachments and probe records, `f64` for the reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Image<T> {
    /// Pixels per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Row-major, top row first, `width * height` pixels.
    pub pixels: Vec<[T; 4]>,
}

impl<T: Copy + Default> Image<T> {
    /// An image of `T::default()` pixels, to be filled.
    pub fn new(width: u32, height: u32) -> Self {
        Image {
            width,
            height,
            pixels: vec![[T::default(); 4]; width as usize * height as usize],
        }
    }

    /// The RGBA value at column `x`, row `y` (row 0 at the top).
    pub fn get(&self, x: u32, y: u32) -> [T; 4] {
        self.pixels[y as usize * self.width as usize + x as usize]
    }

    /// Sets the RGBA value at column `x`, row `y`.
    pub fn set(&mut self, x: u32, y: u32, value: [T; 4]) {
        let w = self.width as usize;
        self.pixels[y as usize * w + x as usize] = value;
    }
}

impl Image<u8> {
    /// The codes as values in [0, 1] (code / 255): an 8-bit image as the reference side of a
    /// comparison, where the correctly rounded code of each value is the code itself.
    pub fn to_unit(&self) -> Image<f64> {
        Image {
            width: self.width,
            height: self.height,
            pixels: self
                .pixels
                .iter()
                .map(|p| p.map(|c| c as f64 / 255.0))
                .collect(),
        }
    }

    /// Writes a PNG (RGBA8).
    pub fn save_png(&self, path: &std::path::Path) -> Result<(), String> {
        let bytes: Vec<u8> = self.pixels.iter().flatten().copied().collect();
        image::save_buffer(
            path,
            &bytes,
            self.width,
            self.height,
            image::ExtendedColorType::Rgba8,
        )
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}
