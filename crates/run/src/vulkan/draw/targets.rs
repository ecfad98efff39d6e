//! Where a draw lands: one colour image per target (and the depth image), the render pass
//! that clears them and leaves the colour images ready to copy back, and its framebuffer.

use ash::vk;

use super::Draw;
use crate::vulkan::buffers::Resources;
use crate::{vk_check, Error};

/// The format of the depth attachment, where the draw has one.
const DEPTH_FORMAT: vk::Format = vk::Format::D32_SFLOAT;

/// The draw's attachments, made.
pub(super) struct Targets {
    /// The colour images, in target order: what the readback copies.
    pub images: Vec<vk::Image>,
    /// Clears every attachment; ends with the colour images in TRANSFER_SRC_OPTIMAL.
    pub render_pass: vk::RenderPass,
    /// The images' views, colour first, then depth.
    pub framebuffer: vk::Framebuffer,
}

/// The whole target as one rectangle: the render area and the scissor.
pub(super) fn full_area(d: &Draw<'_>) -> vk::Rect2D {
    vk::Rect2D {
        offset: vk::Offset2D { x: 0, y: 0 },
        extent: vk::Extent2D {
            width: d.width,
            height: d.height,
        },
    }
}

/// The colour images and the depth image, the render pass, the framebuffer.
pub(super) fn targets(r: &mut Resources<'_>, d: &Draw<'_>) -> Result<Targets, Error> {
    let color_usage = vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC;
    let mut views = Vec::new();
    let mut images = Vec::new();
    for (format, _) in d.targets {
        let (image, view) = r.image(
            format.vk(),
            d.width,
            d.height,
            color_usage,
            vk::ImageAspectFlags::COLOR,
        )?;
        images.push(image);
        views.push(view);
    }
    if d.depth {
        let (_, view) = r.image(
            DEPTH_FORMAT,
            d.width,
            d.height,
            vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT,
            vk::ImageAspectFlags::DEPTH,
        )?;
        views.push(view);
    }
    let render_pass = render_pass(r, d)?;
    let fb_info = vk::FramebufferCreateInfo::default()
        .render_pass(render_pass)
        .attachments(&views)
        .width(d.width)
        .height(d.height)
        .layers(1);
    // SAFETY: the views were made above, one per attachment of `render_pass` in its order,
    // with its formats and the framebuffer's size; all are tracked by `r`, which destroys
    // the framebuffer first.
    let framebuffer = vk_check("vkCreateFramebuffer", unsafe {
        r.gpu.device.create_framebuffer(&fb_info, None)
    })?;
    r.framebuffers.push(framebuffer);
    Ok(Targets {
        images,
        render_pass,
        framebuffer,
    })
}

/// One subpass writing every colour target (and the depth), cleared on load; the colour
/// attachments end in TRANSFER_SRC_OPTIMAL for the copy back.
fn render_pass(r: &mut Resources<'_>, d: &Draw<'_>) -> Result<vk::RenderPass, Error> {
    let mut attachments: Vec<vk::AttachmentDescription> = d
        .targets
        .iter()
        .map(|(format, _)| {
            vk::AttachmentDescription::default()
                .format(format.vk())
                .samples(vk::SampleCountFlags::TYPE_1)
                .load_op(vk::AttachmentLoadOp::CLEAR)
                .store_op(vk::AttachmentStoreOp::STORE)
                .stencil_load_op(vk::AttachmentLoadOp::DONT_CARE)
                .stencil_store_op(vk::AttachmentStoreOp::DONT_CARE)
                .initial_layout(vk::ImageLayout::UNDEFINED)
                .final_layout(vk::ImageLayout::TRANSFER_SRC_OPTIMAL)
        })
        .collect();
    if d.depth {
        attachments.push(
            vk::AttachmentDescription::default()
                .format(DEPTH_FORMAT)
                .samples(vk::SampleCountFlags::TYPE_1)
                .load_op(vk::AttachmentLoadOp::CLEAR)
                .store_op(vk::AttachmentStoreOp::DONT_CARE)
                .stencil_load_op(vk::AttachmentLoadOp::DONT_CARE)
                .stencil_store_op(vk::AttachmentStoreOp::DONT_CARE)
                .initial_layout(vk::ImageLayout::UNDEFINED)
                .final_layout(vk::ImageLayout::DEPTH_STENCIL_ATTACHMENT_OPTIMAL),
        );
    }
    let color_refs: Vec<vk::AttachmentReference> = (0..d.targets.len() as u32)
        .map(|i| {
            vk::AttachmentReference::default()
                .attachment(i)
                .layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
        })
        .collect();
    let depth_ref = vk::AttachmentReference::default()
        .attachment(d.targets.len() as u32)
        .layout(vk::ImageLayout::DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
    let mut subpass = vk::SubpassDescription::default()
        .pipeline_bind_point(vk::PipelineBindPoint::GRAPHICS)
        .color_attachments(&color_refs);
    if d.depth {
        subpass = subpass.depth_stencil_attachment(&depth_ref);
    }
    let subpasses = [subpass];
    // The copy to the readback buffer reads what the subpass wrote: the implicit external
    // dependency at the end of a render pass has no transfer in its destination scope.
    let dependencies = [vk::SubpassDependency::default()
        .src_subpass(0)
        .dst_subpass(vk::SUBPASS_EXTERNAL)
        .src_stage_mask(vk::PipelineStageFlags::COLOR_ATTACHMENT_OUTPUT)
        .src_access_mask(vk::AccessFlags::COLOR_ATTACHMENT_WRITE)
        .dst_stage_mask(vk::PipelineStageFlags::TRANSFER)
        .dst_access_mask(vk::AccessFlags::TRANSFER_READ)];
    let pass_info = vk::RenderPassCreateInfo::default()
        .attachments(&attachments)
        .subpasses(&subpasses)
        .dependencies(&dependencies);
    // SAFETY: every array the description points into lives until the call returns; the
    // references index `attachments` (colour 0..n, depth n only where it was pushed) in
    // layouts their usages allow.
    let render_pass = vk_check("vkCreateRenderPass", unsafe {
        r.gpu.device.create_render_pass(&pass_info, None)
    })?;
    r.render_passes.push(render_pass);
    Ok(render_pass)
}
