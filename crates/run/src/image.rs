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

    /// The image as PNG bytes (RGBA8).
    pub fn encode_png(&self) -> Result<Vec<u8>, String> {
        let bytes: Vec<u8> = self.pixels.iter().flatten().copied().collect();
        encode_png(self.width, self.height, png::ColorType::Rgba, &bytes)
    }

    /// Writes a PNG (RGBA8).
    pub fn save_png(&self, path: &std::path::Path) -> Result<(), String> {
        let bytes = self.encode_png()?;
        std::fs::write(path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
    }

    /// Reads a PNG of any colour type and bit depth as RGBA8 (grey is spread to R, G and B;
    /// a missing alpha is opaque; 16-bit channels keep their high byte), as a golden image
    /// drawn by another tool may come.
    pub fn load_png(path: &std::path::Path) -> Result<Image<u8>, String> {
        let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
        let mut decoder = png::Decoder::new(std::io::BufReader::new(file));
        decoder.set_transformations(png::Transformations::normalize_to_color8());
        let mut reader = decoder.read_info().map_err(|e| e.to_string())?;
        let size = reader
            .output_buffer_size()
            .ok_or("the PNG is too large to decode")?;
        let mut buffer = vec![0; size];
        let frame = reader.next_frame(&mut buffer).map_err(|e| e.to_string())?;
        let bytes = &buffer[..frame.buffer_size()];
        let pixels = match frame.color_type {
            png::ColorType::Rgba => bytes
                .chunks_exact(4)
                .map(|p| [p[0], p[1], p[2], p[3]])
                .collect(),
            png::ColorType::Rgb => bytes
                .chunks_exact(3)
                .map(|p| [p[0], p[1], p[2], 255])
                .collect(),
            png::ColorType::GrayscaleAlpha => bytes
                .chunks_exact(2)
                .map(|p| [p[0], p[0], p[0], p[1]])
                .collect(),
            png::ColorType::Grayscale => bytes.iter().map(|&g| [g, g, g, 255]).collect(),
            png::ColorType::Indexed => return Err("an indexed PNG was not expanded".into()),
        };
        Ok(Image {
            width: frame.width,
            height: frame.height,
            pixels,
        })
    }
}

/// PNG bytes of `width` × `height` pixels of `color` (8 bits a channel), the one encoder of
/// every PNG halfway writes: renders, heatmaps, error maps and plots. The `png` crate rather
/// than `image`: halfway writes and reads only 8-bit PNGs, and `image` would add its colour
/// management and codecs to every build.
pub fn encode_png(
    width: u32,
    height: u32,
    color: png::ColorType,
    bytes: &[u8],
) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, width, height);
    encoder.set_color(color);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder
        .write_header()
        .map_err(|e| format!("cannot encode PNG: {e}"))?;
    writer
        .write_image_data(bytes)
        .map_err(|e| format!("cannot encode PNG: {e}"))?;
    writer
        .finish()
        .map_err(|e| format!("cannot encode PNG: {e}"))?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A golden from another tool may be RGB or grey: each reads back as the RGBA8 it shows,
    /// and RGBA8 comes back as written.
    #[test]
    fn png_of_every_8_bit_colour_type_reads_back_as_rgba8() {
        let dir = std::env::temp_dir().join(format!("halfway-png-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        type Case = (png::ColorType, &'static [u8], [[u8; 4]; 2]);
        let cases: [Case; 4] = [
            (
                png::ColorType::Rgba,
                &[1, 2, 3, 4, 5, 6, 7, 8],
                [[1, 2, 3, 4], [5, 6, 7, 8]],
            ),
            (
                png::ColorType::Rgb,
                &[1, 2, 3, 5, 6, 7],
                [[1, 2, 3, 255], [5, 6, 7, 255]],
            ),
            (
                png::ColorType::GrayscaleAlpha,
                &[9, 4, 10, 8],
                [[9, 9, 9, 4], [10, 10, 10, 8]],
            ),
            (
                png::ColorType::Grayscale,
                &[9, 10],
                [[9, 9, 9, 255], [10, 10, 10, 255]],
            ),
        ];
        for (i, (color, bytes, expected)) in cases.into_iter().enumerate() {
            let path = dir.join(format!("{i}.png"));
            std::fs::write(&path, encode_png(2, 1, color, bytes).unwrap()).unwrap();
            let image = Image::load_png(&path).unwrap();
            assert_eq!((image.width, image.height), (2, 1), "{color:?}");
            assert_eq!(image.pixels, expected.to_vec(), "{color:?}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
