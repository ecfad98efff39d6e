//! What a draw binds: one descriptor set layout per set number, the pipeline layout, and the
//! sets with the uniform buffers, sampled images and samplers written at their bindings.

use ash::vk;

use super::textures::{sampler, upload, Upload};
use super::Draw;
use crate::vulkan::buffers::Resources;
use crate::{vk_check, Error};

/// The draw's bindings, made.
pub(super) struct Bindings {
    /// The pipeline layout over every set layout.
    pub layout: vk::PipelineLayout,
    /// One set per set number 0..=max, in order; empty when the draw binds nothing.
    pub sets: Vec<vk::DescriptorSet>,
    /// The textures' images, to be filled in the command buffer before the render pass.
    pub uploads: Vec<Upload>,
}

/// Descriptor sets: one layout per set number 0..=max, uniform buffers, textures and
/// samplers at their bindings; then the pipeline layout and, where anything is bound, the
/// sets written.
pub(super) fn bindings(r: &mut Resources<'_>, d: &Draw<'_>) -> Result<Bindings, Error> {
    let set_count = d
        .uniforms
        .iter()
        .map(|u| u.set + 1)
        .chain(d.textures.iter().map(|t| t.set + 1))
        .max()
        .unwrap_or(0);
    set_layouts(r, d, set_count)?;
    let device = &r.gpu.device;
    let layout_info = vk::PipelineLayoutCreateInfo::default().set_layouts(&r.set_layouts);
    // SAFETY: the set layouts were just created on this device and are tracked by `r`, which
    // destroys them after the pipeline layout.
    let layout = vk_check("vkCreatePipelineLayout", unsafe {
        device.create_pipeline_layout(&layout_info, None)
    })?;
    r.layouts.push(layout);
    if set_count == 0 {
        return Ok(Bindings {
            layout,
            sets: Vec::new(),
            uploads: Vec::new(),
        });
    }
    let sets = allocate_sets(r, d, set_count)?;
    let uploads = write_sets(r, d, &sets)?;
    Ok(Bindings {
        layout,
        sets,
        uploads,
    })
}

/// One set layout per set number below `set_count`, pushed to `r.set_layouts` in order
/// (a set number nothing uses gets an empty layout, as Vulkan needs every number bound).
fn set_layouts(r: &mut Resources<'_>, d: &Draw<'_>, set_count: u32) -> Result<(), Error> {
    let stages = vk::ShaderStageFlags::VERTEX | vk::ShaderStageFlags::FRAGMENT;
    let binding = |n: u32, ty: vk::DescriptorType| {
        vk::DescriptorSetLayoutBinding::default()
            .binding(n)
            .descriptor_type(ty)
            .descriptor_count(1)
            .stage_flags(stages)
    };
    for set in 0..set_count {
        let mut bindings: Vec<vk::DescriptorSetLayoutBinding> = d
            .uniforms
            .iter()
            .filter(|u| u.set == set)
            .map(|u| binding(u.binding, vk::DescriptorType::UNIFORM_BUFFER))
            .collect();
        for t in d.textures.iter().filter(|t| t.set == set) {
            bindings.push(binding(
                t.texture_binding,
                vk::DescriptorType::SAMPLED_IMAGE,
            ));
            bindings.push(binding(t.sampler_binding, vk::DescriptorType::SAMPLER));
        }
        let info = vk::DescriptorSetLayoutCreateInfo::default().bindings(&bindings);
        // SAFETY: `bindings` outlives the call; binding numbers are unique per set (the
        // interface map keys blocks and samplers by set and binding).
        let layout = vk_check("vkCreateDescriptorSetLayout", unsafe {
            r.gpu.device.create_descriptor_set_layout(&info, None)
        })?;
        r.set_layouts.push(layout);
    }
    Ok(())
}

/// A pool sized for exactly the draw's descriptors, and one set per layout from it.
fn allocate_sets(
    r: &mut Resources<'_>,
    d: &Draw<'_>,
    set_count: u32,
) -> Result<Vec<vk::DescriptorSet>, Error> {
    let device = &r.gpu.device;
    let sizes: Vec<vk::DescriptorPoolSize> = [
        (vk::DescriptorType::UNIFORM_BUFFER, d.uniforms.len()),
        (vk::DescriptorType::SAMPLED_IMAGE, d.textures.len()),
        (vk::DescriptorType::SAMPLER, d.textures.len()),
    ]
    .into_iter()
    .filter(|(_, n)| *n > 0)
    .map(|(ty, n)| {
        vk::DescriptorPoolSize::default()
            .ty(ty)
            .descriptor_count(n as u32)
    })
    .collect();
    let info = vk::DescriptorPoolCreateInfo::default()
        .max_sets(set_count)
        .pool_sizes(&sizes);
    // SAFETY: `sizes` outlives the call; every count is positive (zeros are filtered out).
    let pool = vk_check("vkCreateDescriptorPool", unsafe {
        device.create_descriptor_pool(&info, None)
    })?;
    r.pools.push(pool);
    let alloc = vk::DescriptorSetAllocateInfo::default()
        .descriptor_pool(pool)
        .set_layouts(&r.set_layouts);
    // SAFETY: the pool was sized from the same uniforms and textures the layouts hold, with
    // `max_sets` the number of layouts; the pool is used by this thread only.
    vk_check("vkAllocateDescriptorSets", unsafe {
        device.allocate_descriptor_sets(&alloc)
    })
}

/// Creates the uniform buffers and the textures' images and samplers, and writes them into
/// `sets` at their bindings; returns the uploads still to be recorded.
fn write_sets(
    r: &mut Resources<'_>,
    d: &Draw<'_>,
    sets: &[vk::DescriptorSet],
) -> Result<Vec<Upload>, Error> {
    let mut buffers = Vec::new();
    for u in d.uniforms {
        buffers.push((
            u,
            r.buffer_with(&u.bytes, vk::BufferUsageFlags::UNIFORM_BUFFER)?,
        ));
    }
    let infos: Vec<[vk::DescriptorBufferInfo; 1]> = buffers
        .iter()
        .map(|(_, b)| {
            [vk::DescriptorBufferInfo::default()
                .buffer(*b)
                .offset(0)
                .range(vk::WHOLE_SIZE)]
        })
        .collect();
    let mut uploads = Vec::new();
    let mut image_infos = Vec::new();
    for t in d.textures {
        let upload = upload(r, t.texture)?;
        image_infos.push((
            t,
            [vk::DescriptorImageInfo::default()
                .image_view(upload.view)
                .image_layout(vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL)],
            [vk::DescriptorImageInfo::default().sampler(sampler(r, t.texture)?)],
        ));
        uploads.push(upload);
    }
    let mut writes: Vec<vk::WriteDescriptorSet> = buffers
        .iter()
        .zip(&infos)
        .map(|((u, _), info)| {
            vk::WriteDescriptorSet::default()
                .dst_set(sets[u.set as usize])
                .dst_binding(u.binding)
                .descriptor_type(vk::DescriptorType::UNIFORM_BUFFER)
                .buffer_info(info)
        })
        .collect();
    for (t, image, sampler) in &image_infos {
        writes.push(
            vk::WriteDescriptorSet::default()
                .dst_set(sets[t.set as usize])
                .dst_binding(t.texture_binding)
                .descriptor_type(vk::DescriptorType::SAMPLED_IMAGE)
                .image_info(image),
        );
        writes.push(
            vk::WriteDescriptorSet::default()
                .dst_set(sets[t.set as usize])
                .dst_binding(t.sampler_binding)
                .descriptor_type(vk::DescriptorType::SAMPLER)
                .image_info(sampler),
        );
    }
    // SAFETY: no command buffer uses the sets yet (none is recorded); every buffer, view and
    // sampler written was just created and is tracked by `r`, which outlives the sets; each
    // write's binding has its type in the set's layout (both come from the same lists).
    unsafe { r.gpu.device.update_descriptor_sets(&writes, &[]) };
    Ok(uploads)
}
