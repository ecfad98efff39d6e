//! The draw's program: its two shader modules (refused, before Vulkan sees them, where they
//! need 16-bit floats the device lacks) and the graphics pipeline, whose creation is timed
//! because that is where lavapipe compiles the shaders.

use std::time::Instant;

use ash::vk;

use super::targets::full_area;
use super::{Draw, Topology};
use crate::vulkan::buffers::Resources;
use crate::{vk_check, Error};

/// The vertex and the fragment module.
pub(super) fn shader_modules(
    r: &mut Resources<'_>,
    d: &Draw<'_>,
) -> Result<[vk::ShaderModule; 2], Error> {
    let gpu = r.gpu;
    let mut modules = [vk::ShaderModule::null(); 2];
    for (slot, shader) in modules.iter_mut().zip([d.vertex, d.fragment]) {
        if !gpu.float16 && halfway::precision::declares(shader.spirv, halfway::precision::FLOAT16) {
            return Err(Error::NoDevice(format!(
                "{} lacks shaderFloat16 (VK_KHR_shader_float16_int8) or 16-bit uniform and storage access, which this shader's f16 arithmetic (SPIR-V capability Float16) needs: choose another device with --device, or a variant without `f16`",
                gpu.name
            )));
        }
        let info = vk::ShaderModuleCreateInfo::default().code(shader.spirv);
        // SAFETY: `code` is whole words (a `&[u32]`, so aligned and a multiple of 4 bytes);
        // that they are valid SPIR-V is the `Shader`'s contract, which every caller keeps
        // by taking them from halfway's writer after naga's validator; the one capability a
        // device may lack (Float16) was refused above.
        let module = vk_check("vkCreateShaderModule", unsafe {
            gpu.device.create_shader_module(&info, None)
        })?;
        r.modules.push(module);
        *slot = module;
    }
    Ok(modules)
}

/// The graphics pipeline of `d` in `render_pass`, and the host milliseconds its creation
/// took.
pub(super) fn pipeline(
    r: &mut Resources<'_>,
    d: &Draw<'_>,
    [vs, fs]: [vk::ShaderModule; 2],
    layout: vk::PipelineLayout,
    render_pass: vk::RenderPass,
) -> Result<(vk::Pipeline, f64), Error> {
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
    let (bindings, attributes) = vertex_input(d);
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
    let scissors = [full_area(d)];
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
        .layout(layout)
        .render_pass(render_pass)
        .subpass(0);
    if d.depth {
        pipeline_info = pipeline_info.depth_stencil_state(&depth_state);
    }
    let started = Instant::now();
    // SAFETY: every state the pipeline needs is given and outlives the call (the depth
    // state wherever the render pass has a depth attachment, one blend state per colour
    // attachment); the modules, layout and render pass are live, tracked by `r`, which
    // destroys the pipeline first. That the vertex inputs, descriptor layouts and targets
    // match the shaders' interfaces is the description's promise: every caller builds it
    // from the interface map.
    let pipeline = unsafe {
        r.gpu
            .device
            .create_graphics_pipelines(vk::PipelineCache::null(), &[pipeline_info], None)
    }
    .map_err(|(_, result)| Error::Vulkan {
        call: "vkCreateGraphicsPipelines",
        result,
    })?[0];
    let pipeline_ms = started.elapsed().as_secs_f64() * 1e3;
    r.pipelines.push(pipeline);
    Ok((pipeline, pipeline_ms))
}

/// One binding per vertex stream, tightly packed f32 vectors, each attribute at its
/// stream's location.
fn vertex_input(
    d: &Draw<'_>,
) -> (
    Vec<vk::VertexInputBindingDescription>,
    Vec<vk::VertexInputAttributeDescription>,
) {
    let bindings = (0..d.streams.len() as u32)
        .map(|i| {
            vk::VertexInputBindingDescription::default()
                .binding(i)
                .stride(d.streams[i as usize].components * 4)
                .input_rate(vk::VertexInputRate::VERTEX)
        })
        .collect();
    let attributes = d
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
    (bindings, attributes)
}
