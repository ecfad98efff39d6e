//! The wgpu runner: the translator's WGSL for both stages, drawn through wgpu's Vulkan back
//! end on lavapipe, with the same vertex streams and uniform bytes as the ash runner (the
//! WGSL has the SPIR-V's bindings and locations: both come from one naga module). Its job is
//! to show that the WGSL output draws the same picture as the SPIR-V output.

use std::time::Instant;

use wgpu::util::DeviceExt;

use super::program::CompiledProgram;
use super::uniforms;
use super::vulkan::render::scene_inputs;
use super::{quiet_loader, Error, RenderStats};
use crate::image::Image;
use crate::scene::Scene;

/// A wgpu device on the Vulkan back end.
pub struct WgpuGpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    /// The adapter's name (lavapipe's is `llvmpipe`).
    pub name: String,
}

impl WgpuGpu {
    /// Opens the Vulkan adapter whose name contains `device` (default `llvmpipe`), or the one
    /// at that index.
    pub fn new(device: Option<&str>) -> Result<WgpuGpu, Error> {
        quiet_loader();
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = wgpu::Backends::VULKAN;
        let instance = wgpu::Instance::new(desc);
        let adapters = pollster::block_on(instance.enumerate_adapters(wgpu::Backends::VULKAN));
        let names: Vec<String> = adapters.iter().map(|a| a.get_info().name).collect();
        let wanted = device.unwrap_or("llvmpipe");
        let index = match wanted.parse::<usize>() {
            Ok(i) if i < adapters.len() => Some(i),
            Ok(_) => None,
            Err(_) => names
                .iter()
                .position(|n| n.to_lowercase().contains(&wanted.to_lowercase())),
        };
        let Some(index) = index else {
            return Err(Error::NoVulkan(format!(
                "wgpu finds no Vulkan adapter matching `{wanted}` (adapters: {}): install mesa-vulkan-drivers and libvulkan1 (apt-get install mesa-vulkan-drivers libvulkan1)",
                if names.is_empty() { "none".to_owned() } else { names.join(", ") }
            )));
        };
        let adapter = &adapters[index];
        let (device, queue) =
            pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
                .map_err(|e| Error::Wgpu(format!("cannot open {}: {e}", names[index])))?;
        Ok(WgpuGpu {
            device,
            queue,
            name: names[index].clone(),
        })
    }
}

/// Renders `scene` with `program`'s WGSL into an RGBA8 UNORM target.
pub fn render(
    gpu: &WgpuGpu,
    program: &CompiledProgram,
    scene: &Scene,
) -> Result<(Image<u8>, RenderStats), Error> {
    let started = Instant::now();
    scene.check("scene")?;
    let device = &gpu.device;
    if program.interfaces().iter().any(|m| !m.samplers.is_empty()) {
        return Err(Error::Interface(
            "the wgpu runner binds no textures; the ash runner (`vulkan::render`) does".into(),
        ));
    }
    let (mesh, streams, buffers) =
        scene_inputs(&program.vertex, &program.interfaces(), scene, program.clip)?;
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);

    let vs_text = program.vertex.wgsl()?;
    let fs_text = program.fragment.wgsl()?;
    let vs = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("vertex"),
        source: wgpu::ShaderSource::Wgsl(vs_text.into()),
    });
    let fs = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("fragment"),
        source: wgpu::ShaderSource::Wgsl(fs_text.into()),
    });
    let bindings = Bindings::new(device, &buffers);
    let pipeline = pipeline(device, program, [&vs, &fs], &streams, &bindings.layouts);
    let vertex_buffers: Vec<wgpu::Buffer> = streams
        .iter()
        .map(|s| {
            let bytes: Vec<u8> = s.data.iter().flat_map(|x| x.to_le_bytes()).collect();
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: None,
                contents: &bytes,
                usage: wgpu::BufferUsages::VERTEX,
            })
        })
        .collect();
    let index_bytes: Vec<u8> = mesh.indices.iter().flat_map(|x| x.to_le_bytes()).collect();
    let index_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: None,
        contents: &index_bytes,
        usage: wgpu::BufferUsages::INDEX,
    });
    let targets = Targets::new(device, scene);

    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = begin_pass(&mut encoder, &targets, scene.background);
        pass.set_pipeline(&pipeline);
        for (i, g) in bindings.groups.iter().enumerate() {
            pass.set_bind_group(i as u32, g, &[]);
        }
        for (i, b) in vertex_buffers.iter().enumerate() {
            pass.set_vertex_buffer(i as u32, b.slice(..));
        }
        pass.set_index_buffer(index_buffer.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..mesh.indices.len() as u32, 0, 0..1);
    }
    encoder.copy_texture_to_buffer(
        targets.color.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &targets.readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(targets.row),
                rows_per_image: Some(scene.height),
            },
        },
        targets.size,
    );
    let submitted = Instant::now();
    gpu.queue.submit([encoder.finish()]);
    targets
        .readback
        .slice(..)
        .map_async(wgpu::MapMode::Read, |_| {});
    device
        .poll(wgpu::PollType::Wait {
            submission_index: None,
            timeout: None,
        })
        .map_err(|e| Error::Wgpu(format!("waiting for the GPU: {e}")))?;
    let submit_ms = submitted.elapsed().as_secs_f64() * 1e3;
    if let Some(error) = pollster::block_on(scope.pop()) {
        return Err(Error::Wgpu(error.to_string()));
    }
    let image = targets.read(scene)?;
    Ok((
        image,
        RenderStats {
            gpu_ms: None,
            submit_ms,
            wall_ms: started.elapsed().as_secs_f64() * 1e3,
        },
    ))
}

/// The uniform buffers and one bind group per `@group` (the SPIR-V's descriptor set), each
/// buffer at its binding.
struct Bindings {
    layouts: Vec<wgpu::BindGroupLayout>,
    groups: Vec<wgpu::BindGroup>,
    /// Kept beside the groups that bind them, for as long as the draw.
    _buffers: Vec<wgpu::Buffer>,
}

impl Bindings {
    fn new(device: &wgpu::Device, buffers: &[uniforms::UniformBuffer]) -> Bindings {
        let group_count = buffers.iter().map(|b| b.set + 1).max().unwrap_or(0);
        let visibility = wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT;
        let mut layouts = Vec::new();
        let mut groups = Vec::new();
        let mut uniform_buffers = Vec::new();
        for b in buffers {
            uniform_buffers.push(
                device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(&b.name),
                    contents: &b.bytes,
                    usage: wgpu::BufferUsages::UNIFORM,
                }),
            );
        }
        for group in 0..group_count {
            let members: Vec<(usize, &uniforms::UniformBuffer)> = buffers
                .iter()
                .enumerate()
                .filter(|(_, b)| b.set == group)
                .collect();
            let entries: Vec<wgpu::BindGroupLayoutEntry> = members
                .iter()
                .map(|(_, b)| wgpu::BindGroupLayoutEntry {
                    binding: b.binding,
                    visibility,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                })
                .collect();
            let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: None,
                entries: &entries,
            });
            let bind: Vec<wgpu::BindGroupEntry> = members
                .iter()
                .map(|(i, b)| wgpu::BindGroupEntry {
                    binding: b.binding,
                    resource: uniform_buffers[*i].as_entire_binding(),
                })
                .collect();
            groups.push(device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: None,
                layout: &layout,
                entries: &bind,
            }));
            layouts.push(layout);
        }
        Bindings {
            layouts,
            groups,
            _buffers: uniform_buffers,
        }
    }
}

/// The render pipeline: the streams as tightly packed f32 vertex buffers, one RGBA8 UNORM
/// target, a Depth32Float LESS test, no culling (as in the ash runner).
fn pipeline(
    device: &wgpu::Device,
    program: &CompiledProgram,
    [vs, fs]: [&wgpu::ShaderModule; 2],
    streams: &[uniforms::VertexStream],
    layouts: &[wgpu::BindGroupLayout],
) -> wgpu::RenderPipeline {
    let layout_refs: Vec<Option<&wgpu::BindGroupLayout>> = layouts.iter().map(Some).collect();
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: None,
        bind_group_layouts: &layout_refs,
        immediate_size: 0,
    });
    let attributes: Vec<[wgpu::VertexAttribute; 1]> = streams
        .iter()
        .map(|s| {
            [wgpu::VertexAttribute {
                format: match s.components {
                    1 => wgpu::VertexFormat::Float32,
                    2 => wgpu::VertexFormat::Float32x2,
                    3 => wgpu::VertexFormat::Float32x3,
                    _ => wgpu::VertexFormat::Float32x4,
                },
                offset: 0,
                shader_location: s.location,
            }]
        })
        .collect();
    let vertex_layouts: Vec<Option<wgpu::VertexBufferLayout>> = streams
        .iter()
        .zip(&attributes)
        .map(|(s, a)| {
            Some(wgpu::VertexBufferLayout {
                array_stride: s.components as u64 * 4,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: a,
            })
        })
        .collect();
    let targets = [Some(wgpu::ColorTargetState {
        format: COLOR_FORMAT,
        blend: None,
        write_mask: wgpu::ColorWrites::ALL,
    })];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(&program.name),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: vs,
            entry_point: Some(&program.vertex.entry),
            compilation_options: Default::default(),
            buffers: &vertex_layouts,
        },
        // As in the ash runner: counter-clockwise front faces, no culling.
        primitive: wgpu::PrimitiveState {
            topology: wgpu::PrimitiveTopology::TriangleList,
            front_face: wgpu::FrontFace::Ccw,
            cull_mode: None,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: wgpu::TextureFormat::Depth32Float,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module: fs,
            entry_point: Some(&program.fragment.entry),
            compilation_options: Default::default(),
            targets: &targets,
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// The colour target's format: what the other runners' scene renders store.
const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The colour and depth targets at the scene's size, and the buffer the colour is copied
/// back into.
struct Targets {
    size: wgpu::Extent3d,
    color: wgpu::Texture,
    color_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    /// Bytes per row of `readback`: wgpu copies rows at a 256-byte pitch.
    row: u32,
    readback: wgpu::Buffer,
}

impl Targets {
    fn new(device: &wgpu::Device, scene: &Scene) -> Targets {
        let size = wgpu::Extent3d {
            width: scene.width,
            height: scene.height,
            depth_or_array_layers: 1,
        };
        let texture = |format, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: None,
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let color = texture(
            COLOR_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let depth = texture(
            wgpu::TextureFormat::Depth32Float,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let color_view = color.create_view(&Default::default());
        let depth_view = depth.create_view(&Default::default());
        let row = (scene.width * 4).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: row as u64 * scene.height as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Targets {
            size,
            color,
            color_view,
            depth_view,
            row,
            readback,
        }
    }

    /// The mapped readback as an image, the row padding dropped; unmaps it.
    fn read(&self, scene: &Scene) -> Result<Image<u8>, Error> {
        let row = self.row as usize;
        let mut image = Image::new(scene.width, scene.height);
        {
            let data = self
                .readback
                .slice(..)
                .get_mapped_range()
                .map_err(|e| Error::Wgpu(format!("reading back: {e}")))?;
            for y in 0..scene.height as usize {
                for x in 0..scene.width as usize {
                    let at = y * row + 4 * x;
                    image.pixels[y * scene.width as usize + x] =
                        [data[at], data[at + 1], data[at + 2], data[at + 3]];
                }
            }
        }
        self.readback.unmap();
        Ok(image)
    }
}

/// The render pass: the colour cleared to `background`, the depth to 1 (and discarded).
fn begin_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    targets: &Targets,
    background: [f64; 4],
) -> wgpu::RenderPass<'e> {
    let bg = background;
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: None,
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: &targets.color_view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color {
                    r: bg[0],
                    g: bg[1],
                    b: bg[2],
                    a: bg[3],
                }),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
            view: &targets.depth_view,
            depth_ops: Some(wgpu::Operations {
                load: wgpu::LoadOp::Clear(1.0),
                store: wgpu::StoreOp::Discard,
            }),
            stencil_ops: None,
        }),
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}
