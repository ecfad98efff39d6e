//! A texture as a draw binds it: its image with every mip level (and face), the staging
//! buffer it is copied from inside the draw's own command buffer, and its sampler.

use ash::vk;

use crate::texture::{Texture, TextureKind};
use crate::vulkan::buffers::Resources;
use crate::{vk_check, Error};

/// A texture's image and the staging buffer its levels are copied from.
pub(super) struct Upload {
    image: vk::Image,
    /// The view the descriptor set's sampled image is written with.
    pub view: vk::ImageView,
    staging: vk::Buffer,
    regions: Vec<vk::BufferImageCopy>,
    levels: u32,
    layers: u32,
}

/// Creates `texture`'s image and a staging buffer holding every level of every face, with
/// one copy region per face and level (the draw's `check_bounds` has passed the texture, so
/// the regions fit both).
pub(super) fn upload(r: &mut Resources<'_>, texture: &Texture) -> Result<Upload, Error> {
    let cube = texture.kind == TextureKind::Cube;
    let (image, view) = r.texture(texture.size, texture.level_count(), cube)?;
    let mut bytes = Vec::new();
    let mut regions = Vec::new();
    for (level, faces) in texture.levels.iter().enumerate() {
        let size = texture.level_size(level as u32);
        for (face, pixels) in faces.iter().enumerate() {
            regions.push(
                vk::BufferImageCopy::default()
                    .buffer_offset(bytes.len() as u64)
                    .image_subresource(
                        vk::ImageSubresourceLayers::default()
                            .aspect_mask(vk::ImageAspectFlags::COLOR)
                            .mip_level(level as u32)
                            .base_array_layer(face as u32)
                            .layer_count(1),
                    )
                    .image_extent(vk::Extent3D {
                        width: size,
                        height: size,
                        depth: 1,
                    }),
            );
            bytes.extend_from_slice(pixels);
        }
    }
    let staging = r.buffer_with(&bytes, vk::BufferUsageFlags::TRANSFER_SRC)?;
    Ok(Upload {
        image,
        view,
        staging,
        regions,
        levels: texture.level_count(),
        layers: texture.kind.faces(),
    })
}

/// A linear, mipmapped sampler wrapping as the GL runner's does for the texture's kind.
pub(super) fn sampler(r: &mut Resources<'_>, texture: &Texture) -> Result<vk::Sampler, Error> {
    let wrap = match texture.kind {
        TextureKind::TwoD => vk::SamplerAddressMode::REPEAT,
        TextureKind::Cube => vk::SamplerAddressMode::CLAMP_TO_EDGE,
    };
    let info = vk::SamplerCreateInfo::default()
        .mag_filter(vk::Filter::LINEAR)
        .min_filter(vk::Filter::LINEAR)
        .mipmap_mode(vk::SamplerMipmapMode::LINEAR)
        .address_mode_u(wrap)
        .address_mode_v(wrap)
        .address_mode_w(wrap)
        .min_lod(0.0)
        .max_lod(vk::LOD_CLAMP_NONE);
    // SAFETY: a valid sampler description (no anisotropy, no compare) on a live device.
    let sampler = vk_check("vkCreateSampler", unsafe {
        r.gpu.device.create_sampler(&info, None)
    })?;
    r.samplers.push(sampler);
    Ok(sampler)
}

/// Records the copy of an upload's staging buffer into its image, between the barriers that
/// make the image a transfer destination and then readable by both shader stages. Recorded
/// in the draw's own command buffer before the render pass: a batch's resubmit copies again,
/// which leaves the same texels.
///
/// # Safety
/// `cmd` was allocated on `device` and is recording, outside a render pass; the upload's
/// image and staging buffer were made on `device` and live as long as `cmd`.
pub(super) unsafe fn record_upload(device: &ash::Device, cmd: vk::CommandBuffer, u: &Upload) {
    let range = vk::ImageSubresourceRange::default()
        .aspect_mask(vk::ImageAspectFlags::COLOR)
        .level_count(u.levels)
        .layer_count(u.layers);
    let to_transfer = [vk::ImageMemoryBarrier::default()
        .src_access_mask(vk::AccessFlags::SHADER_READ)
        .dst_access_mask(vk::AccessFlags::TRANSFER_WRITE)
        .old_layout(vk::ImageLayout::UNDEFINED)
        .new_layout(vk::ImageLayout::TRANSFER_DST_OPTIMAL)
        .src_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .dst_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .image(u.image)
        .subresource_range(range)];
    let shaders = vk::PipelineStageFlags::VERTEX_SHADER | vk::PipelineStageFlags::FRAGMENT_SHADER;
    // SAFETY: `cmd` is recording outside a render pass (the contract); the barrier covers
    // every level and layer of the image. From UNDEFINED, since the copy overwrites them all
    // (a resubmit's SHADER_READ source scope orders it after the last draw's reads).
    unsafe {
        device.cmd_pipeline_barrier(
            cmd,
            shaders,
            vk::PipelineStageFlags::TRANSFER,
            vk::DependencyFlags::empty(),
            &[],
            &[],
            &to_transfer,
        )
    };
    // SAFETY: the image is in TRANSFER_DST_OPTIMAL (the barrier above); each region lies in
    // the staging buffer, which `upload` filled with exactly these levels and faces of a
    // texture `Texture::check` passed, and in the image, made with this texture's size,
    // levels and faces.
    unsafe {
        device.cmd_copy_buffer_to_image(
            cmd,
            u.staging,
            u.image,
            vk::ImageLayout::TRANSFER_DST_OPTIMAL,
            &u.regions,
        )
    };
    let to_shaders = [vk::ImageMemoryBarrier::default()
        .src_access_mask(vk::AccessFlags::TRANSFER_WRITE)
        .dst_access_mask(vk::AccessFlags::SHADER_READ)
        .old_layout(vk::ImageLayout::TRANSFER_DST_OPTIMAL)
        .new_layout(vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL)
        .src_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .dst_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .image(u.image)
        .subresource_range(range)];
    // SAFETY: as the first barrier; it makes the copy visible to both shader stages and
    // leaves the image in the layout its descriptor names (SHADER_READ_ONLY_OPTIMAL).
    unsafe {
        device.cmd_pipeline_barrier(
            cmd,
            vk::PipelineStageFlags::TRANSFER,
            shaders,
            vk::DependencyFlags::empty(),
            &[],
            &[],
            &to_shaders,
        )
    };
}
