//! A sampler's texture as GL binds it: every mip level (and cube face) uploaded into a
//! texture object on the sampler's own unit, sampled as the Vulkan runner samples it.

use glow::HasContext;

use super::objects::Objects;
use crate::texture::{Texture, TextureKind};
use crate::Error;

/// Uploads `texture` with its mip chain into a new texture object on `unit`: linear and
/// mipmapped, repeating for 2-D (GL's default) and clamped to the edge for a cube: the same
/// sampling the Vulkan runner sets up.
///
/// # Safety
/// `gl` is current on the calling thread and `o` holds objects of it only.
pub(super) unsafe fn bind_texture(
    gl: &glow::Context,
    o: &mut Objects<'_>,
    unit: u32,
    texture: &Texture,
) -> Result<(), Error> {
    texture.check().map_err(Error::Interface)?;
    let (target, wrap) = match texture.kind {
        TextureKind::TwoD => (glow::TEXTURE_2D, glow::REPEAT),
        TextureKind::Cube => (glow::TEXTURE_CUBE_MAP, glow::CLAMP_TO_EDGE),
    };
    // SAFETY: `gl` is current (the contract); the texture object is made here and recorded
    // in `o`. A unit past the context's count would be a GL error, reported below.
    unsafe {
        let object = gl.create_texture().map_err(Error::Gl)?;
        o.textures.push(object);
        gl.active_texture(glow::TEXTURE0 + unit);
        gl.bind_texture(target, Some(object));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
    }
    for (level, faces) in texture.levels.iter().enumerate() {
        let size = texture.level_size(level as u32) as i32;
        for (face, pixels) in faces.iter().enumerate() {
            let image = match texture.kind {
                TextureKind::TwoD => glow::TEXTURE_2D,
                TextureKind::Cube => glow::TEXTURE_CUBE_MAP_POSITIVE_X + face as u32,
            };
            // Unsized RGBA: what GL ES 2.0 accepts; ES 3 and desktop GL make it RGBA8.
            // SAFETY: GL reads size × size RGBA8 texels, tightly packed (unpack alignment 1),
            // from `pixels`, which holds exactly that many (`Texture::check` above); no
            // pixel-unpack buffer is bound (the runner binds none), so the slice is read as
            // memory, not as an offset.
            unsafe {
                gl.tex_image_2d(
                    image,
                    level as i32,
                    glow::RGBA as i32,
                    size,
                    size,
                    0,
                    glow::RGBA,
                    glow::UNSIGNED_BYTE,
                    glow::PixelUnpackData::Slice(Some(pixels)),
                )
            };
        }
    }
    let linear = glow::LINEAR as i32;
    // SAFETY: parameters of the texture bound above, on the current context.
    let error = unsafe {
        gl.tex_parameter_i32(
            target,
            glow::TEXTURE_MIN_FILTER,
            glow::LINEAR_MIPMAP_LINEAR as i32,
        );
        gl.tex_parameter_i32(target, glow::TEXTURE_MAG_FILTER, linear);
        gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_S, wrap as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_T, wrap as i32);
        gl.get_error()
    };
    if error != glow::NO_ERROR {
        return Err(Error::Gl(format!(
            "GL error {error:#x} uploading a {:?} texture",
            texture.kind
        )));
    }
    Ok(())
}
