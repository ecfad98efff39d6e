//! One offscreen draw, described by data: shaders, vertex streams, uniform buffers, colour
//! targets. The scene render, the varying capture and the probe are all this one function
//! with different descriptions, so that they share every Vulkan rule they must keep.

use std::time::Instant;

use ash::vk;

use super::buffers::Resources;
use super::Gpu;
use crate::texture::{Texture, TextureKind};
use crate::uniforms::{UniformBuffer, VertexStream};
use crate::{vk_check, Error};

/// A colour target's format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// 8-bit UNORM: what a display shows.
    Rgba8Unorm,
    /// The framebuffer encodes linear → sRGB on store.
    Rgba8Srgb,
    /// 32-bit floats: the shader's values unquantized, for NaN/Inf checks and sub-code error.
    Rgba32Float,
}

impl Format {
    fn vk(self) -> vk::Format {
        match self {
            Format::Rgba8Unorm => vk::Format::R8G8B8A8_UNORM,
            Format::Rgba8Srgb => vk::Format::R8G8B8A8_SRGB,
            Format::Rgba32Float => vk::Format::R32G32B32A32_SFLOAT,
        }
    }

    /// Bytes of one pixel, for reading targets back.
    pub fn bytes_per_pixel(self) -> usize {
        match self {
            Format::Rgba8Unorm | Format::Rgba8Srgb => 4,
            Format::Rgba32Float => 16,
        }
    }
}

/// SPIR-V and the entry point to run.
#[derive(Clone, Copy, Debug)]
pub struct Shader<'a> {
    /// The module's words.
    pub spirv: &'a [u32],
    /// The entry point's name in the module.
    pub entry: &'a str,
}

impl<'a> From<&'a crate::program::CompiledStage> for Shader<'a> {
    fn from(stage: &'a crate::program::CompiledStage) -> Self {
        Shader {
            spirv: &stage.spirv,
            entry: &stage.entry,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
/// What the vertices make.
pub enum Topology {
    /// A triangle list.
    Triangles,
    /// One pixel per vertex; the vertex shader must write `PointSize`.
    Points,
}

/// A texture bound to a legacy sampler's split pair (README "The interface map"): the image
/// with its whole mip chain at `texture_binding`, a linear, mipmapped sampler (repeating for
/// 2-D, clamped to the edge for a cube, as the GL runner sets them) at `sampler_binding`.
#[derive(Clone, Copy, Debug)]
pub struct TextureBinding<'a> {
    /// Descriptor set of both halves.
    pub set: u32,
    /// Binding of the sampled image.
    pub texture_binding: u32,
    /// Binding of the sampler.
    pub sampler_binding: u32,
    /// The texels.
    pub texture: &'a Texture,
}

/// Everything one draw needs.
#[derive(Clone, Debug)]
pub struct Draw<'a> {
    /// The vertex stage.
    pub vertex: Shader<'a>,
    /// The fragment stage.
    pub fragment: Shader<'a>,
    /// One buffer per vertex attribute, at its location.
    pub streams: &'a [VertexStream],
    /// Vertices to draw.
    pub vertex_count: u32,
    /// Indices into the streams; `None` draws them in order.
    pub indices: Option<&'a [u32]>,
    /// Triangles or points.
    pub topology: Topology,
    /// The uniform buffers, each at its set and binding.
    pub uniforms: &'a [UniformBuffer],
    /// The textures of legacy samplers.
    pub textures: &'a [TextureBinding<'a>],
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// Colour targets at locations 0, 1, ... with their clear colours.
    pub targets: &'a [(Format, [f32; 4])],
    /// A D32 depth buffer, cleared to 1, LESS test.
    pub depth: bool,
}

/// The targets' pixels, tightly packed rows, top row first.
#[derive(Clone, Debug)]
pub struct DrawOutput {
    /// The bytes of each colour target, row 0 at the top.
    pub targets: Vec<Vec<u8>>,
    /// GPU time from timestamp queries, where the device has them.
    pub gpu_ms: Option<f64>,
    /// Host time of the submission and wait.
    pub submit_ms: f64,
}

/// Records, submits and reads back one draw; waits for it to finish.
pub fn draw(gpu: &mut Gpu, d: &Draw<'_>) -> Result<DrawOutput, Error> {
    let mut batch = prepare(gpu, std::slice::from_ref(d))?;
    let timing = batch.submit(0)?;
    Ok(DrawOutput {
        targets: batch.targets(0)?,
        gpu_ms: timing.gpu_ms,
        submit_ms: timing.submit_ms,
    })
}

/// What one submit of a prepared draw cost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Timing {
    /// Timestamps around the render pass; `None` where the queue has none.
    pub gpu_ms: Option<f64>,
    /// Host wall time from submit to fence.
    pub submit_ms: f64,
}

/// Draws recorded once and submitted as often as asked, in any order: what a benchmark
/// needs to interleave the frames of several programs. It holds the [`Gpu`] exclusively
/// (the queue needs external synchronization) until dropped.
pub struct Batch<'g> {
    draws: Vec<Prepared<'g>>,
}

struct Prepared<'g> {
    r: Resources<'g>,
    cmd: vk::CommandBuffer,
    fence: vk::Fence,
    queries: Option<vk::QueryPool>,
    readback: Vec<((vk::Buffer, vk::DeviceMemory), usize)>,
    submitted: bool,
    pipeline_ms: f64,
}

/// Creates every resource and pipeline of `draws` and records their command buffers.
pub fn prepare<'g>(gpu: &'g mut Gpu, draws: &[Draw<'_>]) -> Result<Batch<'g>, Error> {
    let gpu: &'g Gpu = gpu;
    let draws = draws
        .iter()
        .map(|d| prepare_one(gpu, d))
        .collect::<Result<_, _>>()?;
    Ok(Batch { draws })
}

impl Batch<'_> {
    /// The draws recorded.
    pub fn len(&self) -> usize {
        self.draws.len()
    }

    /// Whether no draw was recorded.
    pub fn is_empty(&self) -> bool {
        self.draws.is_empty()
    }

    /// Host wall time of draw `i`'s `vkCreateGraphicsPipelines` (where lavapipe compiles
    /// the shaders).
    pub fn pipeline_ms(&self, i: usize) -> f64 {
        self.draws[i].pipeline_ms
    }

    /// Submits draw `i` and waits for it.
    pub fn submit(&mut self, i: usize) -> Result<Timing, Error> {
        self.draws[i].submit()
    }

    /// `warmup` untimed rounds of every draw, then `rounds` timed ones in a rotating order
    /// (round r starts at draw r mod n), so that the machine's drift hits every draw alike:
    /// each draw's GPU times, NaN where the queue has no timestamps. `after_round` hears of
    /// each finished timed round (a progress bar).
    pub fn interleaved(
        &mut self,
        warmup: u32,
        rounds: u32,
        mut after_round: impl FnMut(usize),
    ) -> Result<Vec<Vec<f64>>, Error> {
        let n = self.len();
        for _ in 0..warmup {
            for i in 0..n {
                self.submit(i)?;
            }
        }
        let mut times = vec![Vec::with_capacity(rounds as usize); n];
        for round in 0..rounds as usize {
            for j in 0..n {
                let i = (j + round) % n;
                times[i].push(self.submit(i)?.gpu_ms.unwrap_or(f64::NAN));
            }
            after_round(round);
        }
        Ok(times)
    }

    /// Draw `i`'s targets as its last submit left them.
    pub fn targets(&self, i: usize) -> Result<Vec<Vec<u8>>, Error> {
        let p = &self.draws[i];
        p.readback
            .iter()
            .map(|((_, memory), len)| p.r.read(*memory, *len))
            .collect()
    }
}

fn prepare_one<'g>(gpu: &'g Gpu, d: &Draw<'_>) -> Result<Prepared<'g>, Error> {
    let mut r = Resources::new(gpu);
    let device = &gpu.device;

    // Shaders.
    for shader in [d.vertex, d.fragment] {
        if !gpu.float16 && halfway::precision::declares(shader.spirv, halfway::precision::FLOAT16) {
            return Err(Error::NoDevice(format!(
                "{} lacks shaderFloat16 (VK_KHR_shader_float16_int8) or 16-bit uniform and storage access, which this shader's f16 arithmetic (SPIR-V capability Float16) needs: choose another device with --device, or a variant without `f16`",
                gpu.name
            )));
        }
        let info = vk::ShaderModuleCreateInfo::default().code(shader.spirv);
        // SAFETY: the code is whole SPIR-V words from halfway's SPIR-V writer.
        let module = vk_check("vkCreateShaderModule", unsafe {
            device.create_shader_module(&info, None)
        })?;
        r.modules.push(module);
    }
    let (vs, fs) = (r.modules[0], r.modules[1]);

    // Descriptor sets: one layout per set number 0..=max, uniform buffers, textures and
    // samplers at their bindings.
    let set_count = d
        .uniforms
        .iter()
        .map(|u| u.set + 1)
        .chain(d.textures.iter().map(|t| t.set + 1))
        .max()
        .unwrap_or(0);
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
        // SAFETY: binding numbers are unique per set (the interface map's blocks and
        // samplers are keyed by set and binding).
        let layout = vk_check("vkCreateDescriptorSetLayout", unsafe {
            device.create_descriptor_set_layout(&info, None)
        })?;
        r.set_layouts.push(layout);
    }
    let layout_info = vk::PipelineLayoutCreateInfo::default().set_layouts(&r.set_layouts);
    // SAFETY: the set layouts are live.
    let pipeline_layout = vk_check("vkCreatePipelineLayout", unsafe {
        device.create_pipeline_layout(&layout_info, None)
    })?;
    r.layouts.push(pipeline_layout);

    let mut sets = Vec::new();
    let mut uploads = Vec::new();
    if set_count > 0 {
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
        // SAFETY: a valid pool description.
        let pool = vk_check("vkCreateDescriptorPool", unsafe {
            device.create_descriptor_pool(&info, None)
        })?;
        r.pools.push(pool);
        let alloc = vk::DescriptorSetAllocateInfo::default()
            .descriptor_pool(pool)
            .set_layouts(&r.set_layouts);
        // SAFETY: the pool holds exactly enough for these layouts.
        sets = vk_check("vkAllocateDescriptorSets", unsafe {
            device.allocate_descriptor_sets(&alloc)
        })?;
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
        let mut image_infos = Vec::new();
        for t in d.textures {
            let upload = upload(&mut r, t.texture)?;
            image_infos.push((
                t,
                [vk::DescriptorImageInfo::default()
                    .image_view(upload.view)
                    .image_layout(vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL)],
                [vk::DescriptorImageInfo::default().sampler(sampler(&mut r, t.texture)?)],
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
        // SAFETY: the sets are not in use by any command buffer yet; buffers, views and
        // samplers are live.
        unsafe { device.update_descriptor_sets(&writes, &[]) };
    }

    // Targets, render pass, framebuffer.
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
    let depth_format = vk::Format::D32_SFLOAT;
    if d.depth {
        let (_, view) = r.image(
            depth_format,
            d.width,
            d.height,
            vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT,
            vk::ImageAspectFlags::DEPTH,
        )?;
        views.push(view);
    }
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
                .format(depth_format)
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
    // SAFETY: attachment references index `attachments`; layouts fit their usages.
    let render_pass = vk_check("vkCreateRenderPass", unsafe {
        device.create_render_pass(&pass_info, None)
    })?;
    r.render_passes.push(render_pass);
    let fb_info = vk::FramebufferCreateInfo::default()
        .render_pass(render_pass)
        .attachments(&views)
        .width(d.width)
        .height(d.height)
        .layers(1);
    // SAFETY: the views match the render pass's attachments in number, format and size.
    let framebuffer = vk_check("vkCreateFramebuffer", unsafe {
        device.create_framebuffer(&fb_info, None)
    })?;
    r.framebuffers.push(framebuffer);

    // Pipeline.
    let entries: Vec<std::ffi::CString> = [d.vertex.entry, d.fragment.entry]
        .iter()
        .map(|e| {
            std::ffi::CString::new(*e)
                .map_err(|_| Error::Interface(format!("entry point name `{e}` holds a NUL")))
        })
        .collect::<Result<_, _>>()?;
    let stage_infos = [
        vk::PipelineShaderStageCreateInfo::default()
            .stage(vk::ShaderStageFlags::VERTEX)
            .module(vs)
            .name(&entries[0]),
        vk::PipelineShaderStageCreateInfo::default()
            .stage(vk::ShaderStageFlags::FRAGMENT)
            .module(fs)
            .name(&entries[1]),
    ];
    let bindings: Vec<vk::VertexInputBindingDescription> = (0..d.streams.len() as u32)
        .map(|i| {
            vk::VertexInputBindingDescription::default()
                .binding(i)
                .stride(d.streams[i as usize].components * 4)
                .input_rate(vk::VertexInputRate::VERTEX)
        })
        .collect();
    let attributes: Vec<vk::VertexInputAttributeDescription> = d
        .streams
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let format = match s.components {
                1 => vk::Format::R32_SFLOAT,
                2 => vk::Format::R32G32_SFLOAT,
                3 => vk::Format::R32G32B32_SFLOAT,
                _ => vk::Format::R32G32B32A32_SFLOAT,
            };
            vk::VertexInputAttributeDescription::default()
                .location(s.location)
                .binding(i as u32)
                .format(format)
                .offset(0)
        })
        .collect();
    let vertex_input = vk::PipelineVertexInputStateCreateInfo::default()
        .vertex_binding_descriptions(&bindings)
        .vertex_attribute_descriptions(&attributes);
    let assembly = vk::PipelineInputAssemblyStateCreateInfo::default().topology(match d.topology {
        Topology::Triangles => vk::PrimitiveTopology::TRIANGLE_LIST,
        Topology::Points => vk::PrimitiveTopology::POINT_LIST,
    });
    // An ordinary positive-height viewport: the SPIR-V writer already flipped y, so row 0 of
    // the target is the top of GL's picture.
    let viewports = [vk::Viewport {
        x: 0.0,
        y: 0.0,
        width: d.width as f32,
        height: d.height as f32,
        min_depth: 0.0,
        max_depth: 1.0,
    }];
    let scissors = [vk::Rect2D {
        offset: vk::Offset2D { x: 0, y: 0 },
        extent: vk::Extent2D {
            width: d.width,
            height: d.height,
        },
    }];
    let viewport = vk::PipelineViewportStateCreateInfo::default()
        .viewports(&viewports)
        .scissors(&scissors);
    // GL draws both faces by default and calls counter-clockwise front; the scene's plane
    // and sphere are seen from one side only, so culling would change nothing but risk.
    let raster = vk::PipelineRasterizationStateCreateInfo::default()
        .polygon_mode(vk::PolygonMode::FILL)
        .cull_mode(vk::CullModeFlags::NONE)
        .front_face(vk::FrontFace::COUNTER_CLOCKWISE)
        .line_width(1.0);
    let multisample = vk::PipelineMultisampleStateCreateInfo::default()
        .rasterization_samples(vk::SampleCountFlags::TYPE_1);
    let depth_state = vk::PipelineDepthStencilStateCreateInfo::default()
        .depth_test_enable(d.depth)
        .depth_write_enable(d.depth)
        .depth_compare_op(vk::CompareOp::LESS);
    let blend_attachments: Vec<vk::PipelineColorBlendAttachmentState> = d
        .targets
        .iter()
        .map(|_| {
            vk::PipelineColorBlendAttachmentState::default()
                .color_write_mask(vk::ColorComponentFlags::RGBA)
        })
        .collect();
    let blend = vk::PipelineColorBlendStateCreateInfo::default().attachments(&blend_attachments);
    let mut pipeline_info = vk::GraphicsPipelineCreateInfo::default()
        .stages(&stage_infos)
        .vertex_input_state(&vertex_input)
        .input_assembly_state(&assembly)
        .viewport_state(&viewport)
        .rasterization_state(&raster)
        .multisample_state(&multisample)
        .color_blend_state(&blend)
        .layout(pipeline_layout)
        .render_pass(render_pass)
        .subpass(0);
    if d.depth {
        pipeline_info = pipeline_info.depth_stencil_state(&depth_state);
    }
    let pipeline_started = Instant::now();
    // SAFETY: every state the pipeline needs is given and outlives the call; the render pass
    // and layout are live and compatible with the shaders' interfaces (the interface map).
    let pipeline = unsafe {
        device.create_graphics_pipelines(vk::PipelineCache::null(), &[pipeline_info], None)
    }
    .map_err(|(_, result)| Error::Vulkan {
        call: "vkCreateGraphicsPipelines",
        result,
    })?[0];
    let pipeline_ms = pipeline_started.elapsed().as_secs_f64() * 1e3;
    r.pipelines.push(pipeline);

    // Vertex, index and readback buffers.
    let mut vertex_buffers = Vec::new();
    for s in d.streams {
        let bytes: Vec<u8> = s.data.iter().flat_map(|x| x.to_le_bytes()).collect();
        vertex_buffers.push(r.buffer_with(&bytes, vk::BufferUsageFlags::VERTEX_BUFFER)?);
    }
    let index_buffer = match d.indices {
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

    // Commands.
    let pool_info = vk::CommandPoolCreateInfo::default()
        .flags(vk::CommandPoolCreateFlags::TRANSIENT)
        .queue_family_index(gpu.queue_family);
    // SAFETY: the family index is the queue's.
    let command_pool = vk_check("vkCreateCommandPool", unsafe {
        device.create_command_pool(&pool_info, None)
    })?;
    r.command_pools.push(command_pool);
    let alloc = vk::CommandBufferAllocateInfo::default()
        .command_pool(command_pool)
        .level(vk::CommandBufferLevel::PRIMARY)
        .command_buffer_count(1);
    // SAFETY: the pool is live and used by this thread only.
    let cmd = vk_check("vkAllocateCommandBuffers", unsafe {
        device.allocate_command_buffers(&alloc)
    })?[0];
    let queries = match gpu.timestamp_period_ns {
        Some(_) => {
            let info = vk::QueryPoolCreateInfo::default()
                .query_type(vk::QueryType::TIMESTAMP)
                .query_count(2);
            // SAFETY: timestamps are supported on this queue (checked when the Gpu opened).
            let pool = vk_check("vkCreateQueryPool", unsafe {
                device.create_query_pool(&info, None)
            })?;
            r.query_pools.push(pool);
            Some(pool)
        }
        None => None,
    };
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
    // SAFETY: recording into a freshly allocated primary command buffer; every handle used
    // lives as long as the command buffer (both belong to `r`); queries are reset before they
    // are written; the
    // images are in TRANSFER_SRC_OPTIMAL (the render pass's final layout) when copied; the
    // host reads the readback buffers only after the HOST_READ barrier and the fence.
    unsafe {
        // Not one-time: a batch submits it again; each submit resets the queries it writes.
        let begin = vk::CommandBufferBeginInfo::default();
        vk_check(
            "vkBeginCommandBuffer",
            device.begin_command_buffer(cmd, &begin),
        )?;
        for u in &uploads {
            record_upload(device, cmd, u);
        }
        if let Some(q) = queries {
            device.cmd_reset_query_pool(cmd, q, 0, 2);
            device.cmd_write_timestamp(cmd, vk::PipelineStageFlags::TOP_OF_PIPE, q, 0);
        }
        let pass_begin = vk::RenderPassBeginInfo::default()
            .render_pass(render_pass)
            .framebuffer(framebuffer)
            .render_area(scissors[0])
            .clear_values(&clears);
        device.cmd_begin_render_pass(cmd, &pass_begin, vk::SubpassContents::INLINE);
        device.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::GRAPHICS, pipeline);
        if !sets.is_empty() {
            device.cmd_bind_descriptor_sets(
                cmd,
                vk::PipelineBindPoint::GRAPHICS,
                pipeline_layout,
                0,
                &sets,
                &[],
            );
        }
        if !vertex_buffers.is_empty() {
            let offsets = vec![0u64; vertex_buffers.len()];
            device.cmd_bind_vertex_buffers(cmd, 0, &vertex_buffers, &offsets);
        }
        match (index_buffer, d.indices) {
            (Some(ib), Some(indices)) => {
                device.cmd_bind_index_buffer(cmd, ib, 0, vk::IndexType::UINT32);
                device.cmd_draw_indexed(cmd, indices.len() as u32, 1, 0, 0, 0);
            }
            _ => device.cmd_draw(cmd, d.vertex_count, 1, 0, 0),
        }
        device.cmd_end_render_pass(cmd);
        if let Some(q) = queries {
            device.cmd_write_timestamp(cmd, vk::PipelineStageFlags::BOTTOM_OF_PIPE, q, 1);
        }
        for (image, ((buffer, _), _)) in images.iter().zip(&readback) {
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
            device.cmd_copy_image_to_buffer(
                cmd,
                *image,
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                *buffer,
                &[region],
            );
        }
        let to_host = [vk::MemoryBarrier::default()
            .src_access_mask(vk::AccessFlags::TRANSFER_WRITE)
            .dst_access_mask(vk::AccessFlags::HOST_READ)];
        device.cmd_pipeline_barrier(
            cmd,
            vk::PipelineStageFlags::TRANSFER,
            vk::PipelineStageFlags::HOST,
            vk::DependencyFlags::empty(),
            &to_host,
            &[],
            &[],
        );
        vk_check("vkEndCommandBuffer", device.end_command_buffer(cmd))?;
    }
    // SAFETY: a fresh unsignalled fence.
    let fence = vk_check("vkCreateFence", unsafe {
        device.create_fence(&vk::FenceCreateInfo::default(), None)
    })?;
    r.fences.push(fence);
    Ok(Prepared {
        r,
        cmd,
        fence,
        queries,
        readback,
        submitted: false,
        pipeline_ms,
    })
}

impl Prepared<'_> {
    fn submit(&mut self) -> Result<Timing, Error> {
        let gpu = self.r.gpu;
        let device = &gpu.device;
        if self.submitted {
            // SAFETY: the fence was signalled by the previous submit's wait; nothing waits
            // on it now.
            vk_check("vkResetFences", unsafe {
                device.reset_fences(&[self.fence])
            })?;
        }
        let cmds = [self.cmd];
        let submit = [vk::SubmitInfo::default().command_buffers(&cmds)];
        let started = Instant::now();
        // SAFETY: the queue is externally synchronized (the batch holds the `Gpu`
        // exclusively); the command buffer is recorded and not pending (the previous submit
        // was waited for); the fence is unsignalled.
        unsafe {
            vk_check(
                "vkQueueSubmit",
                device.queue_submit(gpu.queue, &submit, self.fence),
            )?;
            vk_check(
                "vkWaitForFences",
                device.wait_for_fences(&[self.fence], true, u64::MAX),
            )?;
        }
        self.submitted = true;
        let submit_ms = started.elapsed().as_secs_f64() * 1e3;
        let gpu_ms = match (self.queries, gpu.timestamp_period_ns) {
            (Some(q), Some(period)) => {
                let mut ticks = [0u64; 2];
                // SAFETY: both queries were written by the finished submit; 64-bit results.
                vk_check("vkGetQueryPoolResults", unsafe {
                    device.get_query_pool_results(
                        q,
                        0,
                        &mut ticks,
                        vk::QueryResultFlags::TYPE_64 | vk::QueryResultFlags::WAIT,
                    )
                })?;
                Some(ticks[1].wrapping_sub(ticks[0]) as f64 * period / 1e6)
            }
            _ => None,
        };
        Ok(Timing { gpu_ms, submit_ms })
    }
}

/// A texture's image and the staging buffer its levels are copied from.
struct Upload {
    image: vk::Image,
    view: vk::ImageView,
    staging: vk::Buffer,
    regions: Vec<vk::BufferImageCopy>,
    levels: u32,
    layers: u32,
}

/// Creates `texture`'s image and a staging buffer holding every level of every face.
fn upload(r: &mut Resources<'_>, texture: &Texture) -> Result<Upload, Error> {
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
fn sampler(r: &mut Resources<'_>, texture: &Texture) -> Result<vk::Sampler, Error> {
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
/// `cmd` is recording; the upload's image and buffer live as long as it.
unsafe fn record_upload(device: &ash::Device, cmd: vk::CommandBuffer, u: &Upload) {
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
    device.cmd_pipeline_barrier(
        cmd,
        shaders,
        vk::PipelineStageFlags::TRANSFER,
        vk::DependencyFlags::empty(),
        &[],
        &[],
        &to_transfer,
    );
    device.cmd_copy_buffer_to_image(
        cmd,
        u.staging,
        u.image,
        vk::ImageLayout::TRANSFER_DST_OPTIMAL,
        &u.regions,
    );
    let to_shaders = [vk::ImageMemoryBarrier::default()
        .src_access_mask(vk::AccessFlags::TRANSFER_WRITE)
        .dst_access_mask(vk::AccessFlags::SHADER_READ)
        .old_layout(vk::ImageLayout::TRANSFER_DST_OPTIMAL)
        .new_layout(vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL)
        .src_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .dst_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .image(u.image)
        .subresource_range(range)];
    device.cmd_pipeline_barrier(
        cmd,
        vk::PipelineStageFlags::TRANSFER,
        shaders,
        vk::DependencyFlags::empty(),
        &[],
        &[],
        &to_shaders,
    );
}
