//! The draw's command buffer: vertex, index and readback buffers, the timestamp queries, and
//! the commands (texture uploads, the render pass, the copies back to the host), recorded
//! once so that a [`super::Batch`] can submit them again.

use ash::vk;

use super::targets::full_area;
use super::textures::{record_upload, Upload};
use super::Draw;
use crate::vulkan::buffers::Resources;
use crate::{vk_check, Error};

/// The buffers the commands read and write.
pub(super) struct Buffers {
    /// One per vertex stream, bound at the stream's index.
    pub vertex: Vec<vk::Buffer>,
    /// The indices, where the draw has them.
    pub index: Option<vk::Buffer>,
    /// One host-visible buffer per colour target, with its length in bytes.
    pub readback: Vec<((vk::Buffer, vk::DeviceMemory), usize)>,
}

/// Vertex, index and readback buffers.
pub(super) fn buffers(r: &mut Resources<'_>, d: &Draw<'_>) -> Result<Buffers, Error> {
    let mut vertex = Vec::new();
    for s in d.streams {
        let bytes: Vec<u8> = s.data.iter().flat_map(|x| x.to_le_bytes()).collect();
        vertex.push(r.buffer_with(&bytes, vk::BufferUsageFlags::VERTEX_BUFFER)?);
    }
    let index = match d.indices {
        Some(indices) => {
            let bytes: Vec<u8> = indices.iter().flat_map(|x| x.to_le_bytes()).collect();
            Some(r.buffer_with(&bytes, vk::BufferUsageFlags::INDEX_BUFFER)?)
        }
        None => None,
    };
    let mut readback = Vec::new();
    for (format, _) in d.targets {
        let len = d.width as usize * d.height as usize * format.bytes_per_pixel();
        readback.push((
            r.buffer(len as u64, vk::BufferUsageFlags::TRANSFER_DST)?,
            len,
        ));
    }
    Ok(Buffers {
        vertex,
        index,
        readback,
    })
}

/// A primary command buffer from a pool of its own, and a pool of two timestamp queries
/// where the queue has timestamps.
pub(super) fn command_buffer(
    r: &mut Resources<'_>,
) -> Result<(vk::CommandBuffer, Option<vk::QueryPool>), Error> {
    let gpu = r.gpu;
    let device = &gpu.device;
    let pool_info = vk::CommandPoolCreateInfo::default()
        .flags(vk::CommandPoolCreateFlags::TRANSIENT)
        .queue_family_index(gpu.queue_family);
    // SAFETY: the family index is the one the device's queue was created from.
    let command_pool = vk_check("vkCreateCommandPool", unsafe {
        device.create_command_pool(&pool_info, None)
    })?;
    r.command_pools.push(command_pool);
    let alloc = vk::CommandBufferAllocateInfo::default()
        .command_pool(command_pool)
        .level(vk::CommandBufferLevel::PRIMARY)
        .command_buffer_count(1);
    // SAFETY: the pool was just created; nothing but this draw's `Resources` knows it, so
    // its use is externally synchronized.
    let cmd = vk_check("vkAllocateCommandBuffers", unsafe {
        device.allocate_command_buffers(&alloc)
    })?[0];
    let queries = match gpu.timestamp_period_ns {
        Some(_) => {
            let info = vk::QueryPoolCreateInfo::default()
                .query_type(vk::QueryType::TIMESTAMP)
                .query_count(2);
            // SAFETY: a plain two-query timestamp pool; the queue has timestamps (the `Gpu`
            // has a period only where its family reports valid timestamp bits).
            let pool = vk_check("vkCreateQueryPool", unsafe {
                device.create_query_pool(&info, None)
            })?;
            r.query_pools.push(pool);
            Some(pool)
        }
        None => None,
    };
    Ok((cmd, queries))
}

/// The handles a recording uses, all made for the same draw.
pub(super) struct Recording<'a> {
    /// Freshly allocated, not yet recorded.
    pub cmd: vk::CommandBuffer,
    /// The textures to copy in before the pass.
    pub uploads: &'a [Upload],
    /// The two timestamps, where the queue has them.
    pub queries: Option<vk::QueryPool>,
    /// The pass and framebuffer the targets were made with.
    pub render_pass: vk::RenderPass,
    /// See `render_pass`.
    pub framebuffer: vk::Framebuffer,
    /// The pipeline and its layout.
    pub pipeline: vk::Pipeline,
    /// See `pipeline`.
    pub layout: vk::PipelineLayout,
    /// The descriptor sets, one per set number from 0; empty where nothing is bound.
    pub sets: &'a [vk::DescriptorSet],
    /// The colour images, in target order.
    pub images: &'a [vk::Image],
    /// The vertex, index and readback buffers.
    pub buffers: &'a Buffers,
}

/// Records the whole draw into `rec.cmd`: the uploads, the timestamps around the render
/// pass, the copies of the colour images into the readback buffers, and the barrier that
/// makes them visible to the host. Not one-time: a batch submits it again, and each submit
/// resets the queries it writes.
///
/// # Safety
/// Every handle in `rec` was made on `device` for `d` (by this module's siblings, from the
/// same `Resources`) and lives as long as the command buffer; `rec.cmd` is in the initial
/// state, and its pool is used by this thread only.
pub(super) unsafe fn record(
    device: &ash::Device,
    d: &Draw<'_>,
    rec: &Recording<'_>,
) -> Result<(), Error> {
    let cmd = rec.cmd;
    // SAFETY: `cmd` is in the initial state (the contract), so it may begin.
    vk_check("vkBeginCommandBuffer", unsafe {
        device.begin_command_buffer(cmd, &vk::CommandBufferBeginInfo::default())
    })?;
    for u in rec.uploads {
        // SAFETY: `cmd` is recording; the upload's image and staging buffer belong to the
        // same `Resources` as `cmd`, so they live as long as it.
        unsafe { record_upload(device, cmd, u) };
    }
    if let Some(q) = rec.queries {
        // SAFETY: `cmd` is recording, outside a render pass; the pool holds queries 0 and 1,
        // reset before the first is written.
        unsafe {
            device.cmd_reset_query_pool(cmd, q, 0, 2);
            device.cmd_write_timestamp(cmd, vk::PipelineStageFlags::TOP_OF_PIPE, q, 0);
        }
    }
    // SAFETY: `cmd` is recording, outside a render pass (the contract).
    unsafe { record_pass(device, d, rec) };
    if let Some(q) = rec.queries {
        // SAFETY: query 1 was reset above and is written once per recording.
        unsafe { device.cmd_write_timestamp(cmd, vk::PipelineStageFlags::BOTTOM_OF_PIPE, q, 1) };
    }
    // SAFETY: `cmd` is recording, after the render pass.
    unsafe { record_readback(device, d, rec) };
    // SAFETY: `cmd` is recording and no render pass is open.
    vk_check("vkEndCommandBuffer", unsafe {
        device.end_command_buffer(cmd)
    })
}

/// The render pass: clear, bind, draw.
///
/// # Safety
/// As [`record`]'s, and `rec.cmd` is recording outside a render pass.
unsafe fn record_pass(device: &ash::Device, d: &Draw<'_>, rec: &Recording<'_>) {
    let cmd = rec.cmd;
    let mut clears: Vec<vk::ClearValue> = d
        .targets
        .iter()
        .map(|(_, c)| vk::ClearValue {
            color: vk::ClearColorValue { float32: *c },
        })
        .collect();
    if d.depth {
        clears.push(vk::ClearValue {
            depth_stencil: vk::ClearDepthStencilValue {
                depth: 1.0,
                stencil: 0,
            },
        });
    }
    let pass_begin = vk::RenderPassBeginInfo::default()
        .render_pass(rec.render_pass)
        .framebuffer(rec.framebuffer)
        .render_area(full_area(d))
        .clear_values(&clears);
    // SAFETY: the framebuffer was made for this render pass at the draw's size, with one
    // clear value per attachment (colour in order, then depth).
    unsafe { device.cmd_begin_render_pass(cmd, &pass_begin, vk::SubpassContents::INLINE) };
    // SAFETY: the pipeline was made for subpass 0 of this pass, with `layout`; the sets are
    // one per set number from 0, allocated from that layout's set layouts and written.
    unsafe {
        device.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::GRAPHICS, rec.pipeline);
        if !rec.sets.is_empty() {
            device.cmd_bind_descriptor_sets(
                cmd,
                vk::PipelineBindPoint::GRAPHICS,
                rec.layout,
                0,
                rec.sets,
                &[],
            );
        }
    }
    let vertex = &rec.buffers.vertex;
    if !vertex.is_empty() {
        let offsets = vec![0u64; vertex.len()];
        // SAFETY: one buffer per binding of the pipeline's vertex input, at offset 0.
        unsafe { device.cmd_bind_vertex_buffers(cmd, 0, vertex, &offsets) };
    }
    match (rec.buffers.index, d.indices) {
        (Some(ib), Some(indices)) => {
            // SAFETY: the index buffer holds `indices` as u32; every index names a vertex
            // each stream holds (`check_bounds`), so no fetch leaves a vertex buffer.
            unsafe {
                device.cmd_bind_index_buffer(cmd, ib, 0, vk::IndexType::UINT32);
                device.cmd_draw_indexed(cmd, indices.len() as u32, 1, 0, 0, 0);
            }
        }
        // SAFETY: every stream holds `vertex_count` vertices (`check_bounds`).
        _ => unsafe { device.cmd_draw(cmd, d.vertex_count, 1, 0, 0) },
    }
    // SAFETY: the pass begun above is open, in its only subpass.
    unsafe { device.cmd_end_render_pass(cmd) };
}

/// The copies of the colour images into the readback buffers, and the barrier that makes
/// the copies visible to the host once the fence signals.
///
/// # Safety
/// As [`record`]'s, and `rec.cmd` is recording after the render pass.
unsafe fn record_readback(device: &ash::Device, d: &Draw<'_>, rec: &Recording<'_>) {
    let cmd = rec.cmd;
    for (image, ((buffer, _), _)) in rec.images.iter().zip(&rec.buffers.readback) {
        let region = vk::BufferImageCopy::default()
            .image_subresource(
                vk::ImageSubresourceLayers::default()
                    .aspect_mask(vk::ImageAspectFlags::COLOR)
                    .layer_count(1),
            )
            .image_extent(vk::Extent3D {
                width: d.width,
                height: d.height,
                depth: 1,
            });
        // SAFETY: the render pass left the image in TRANSFER_SRC_OPTIMAL (its final layout)
        // and its outgoing dependency orders the attachment writes before this transfer;
        // the buffer holds width × height pixels of the target's format, tightly packed.
        unsafe {
            device.cmd_copy_image_to_buffer(
                cmd,
                *image,
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                *buffer,
                &[region],
            )
        };
    }
    let to_host = [vk::MemoryBarrier::default()
        .src_access_mask(vk::AccessFlags::TRANSFER_WRITE)
        .dst_access_mask(vk::AccessFlags::HOST_READ)];
    // SAFETY: a global memory barrier outside a render pass; with the fence wait it lets the
    // host read the readback buffers.
    unsafe {
        device.cmd_pipeline_barrier(
            cmd,
            vk::PipelineStageFlags::TRANSFER,
            vk::PipelineStageFlags::HOST,
            vk::DependencyFlags::empty(),
            &to_host,
            &[],
            &[],
        )
    };
}
