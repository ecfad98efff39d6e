//! Buffers and images with their memory, and a tracker that destroys whatever one draw
//! created, on success and on every error path alike.

use ash::vk;

use super::Gpu;
use crate::{vk_check, Error};

/// Everything one draw creates, destroyed in reverse order on drop.
pub(crate) struct Resources<'g> {
    pub gpu: &'g Gpu,
    /// Each buffer with its memory and the memory's size in bytes.
    buffers: Vec<(vk::Buffer, vk::DeviceMemory, u64)>,
    images: Vec<(vk::Image, vk::DeviceMemory, vk::ImageView)>,
    pub modules: Vec<vk::ShaderModule>,
    pub set_layouts: Vec<vk::DescriptorSetLayout>,
    pub pools: Vec<vk::DescriptorPool>,
    pub layouts: Vec<vk::PipelineLayout>,
    pub render_passes: Vec<vk::RenderPass>,
    pub framebuffers: Vec<vk::Framebuffer>,
    pub pipelines: Vec<vk::Pipeline>,
    pub command_pools: Vec<vk::CommandPool>,
    pub query_pools: Vec<vk::QueryPool>,
    pub fences: Vec<vk::Fence>,
    pub samplers: Vec<vk::Sampler>,
}

impl<'g> Resources<'g> {
    pub fn new(gpu: &'g Gpu) -> Self {
        Resources {
            gpu,
            buffers: Vec::new(),
            images: Vec::new(),
            modules: Vec::new(),
            set_layouts: Vec::new(),
            pools: Vec::new(),
            layouts: Vec::new(),
            render_passes: Vec::new(),
            framebuffers: Vec::new(),
            pipelines: Vec::new(),
            command_pools: Vec::new(),
            query_pools: Vec::new(),
            fences: Vec::new(),
            samplers: Vec::new(),
        }
    }

    fn memory_type(&self, bits: u32, wanted: vk::MemoryPropertyFlags) -> Option<u32> {
        let m = &self.gpu.memory;
        (0..m.memory_type_count).find(|&i| {
            bits & (1 << i) != 0 && m.memory_types[i as usize].property_flags.contains(wanted)
        })
    }

    /// A host-visible, host-coherent buffer: lavapipe's memory is all host memory, and on a
    /// discrete GPU these buffers are small (vertices, uniforms, readback) or read once.
    /// Coherent memory needs no flush or invalidate around the host's reads and writes.
    pub fn buffer(
        &mut self,
        size: u64,
        usage: vk::BufferUsageFlags,
    ) -> Result<(vk::Buffer, vk::DeviceMemory), Error> {
        let device = &self.gpu.device;
        let info = vk::BufferCreateInfo::default()
            .size(size.max(4))
            .usage(usage)
            .sharing_mode(vk::SharingMode::EXCLUSIVE);
        // SAFETY: a valid create info on a live device; the buffer is tracked for destruction.
        let buffer = vk_check("vkCreateBuffer", unsafe {
            device.create_buffer(&info, None)
        })?;
        // SAFETY: `buffer` was created from this device.
        let needs = unsafe { device.get_buffer_memory_requirements(buffer) };
        let Some(kind) = self.memory_type(
            needs.memory_type_bits,
            vk::MemoryPropertyFlags::HOST_VISIBLE | vk::MemoryPropertyFlags::HOST_COHERENT,
        ) else {
            // SAFETY: not bound or used yet.
            unsafe { device.destroy_buffer(buffer, None) };
            return Err(Error::NoDevice(
                "the device has no host-visible coherent memory".into(),
            ));
        };
        let alloc = vk::MemoryAllocateInfo::default()
            .allocation_size(needs.size)
            .memory_type_index(kind);
        // SAFETY: size and type come from the buffer's requirements.
        let memory = match unsafe { device.allocate_memory(&alloc, None) } {
            Ok(m) => m,
            Err(result) => {
                // SAFETY: not bound or used yet.
                unsafe { device.destroy_buffer(buffer, None) };
                return Err(Error::Vulkan {
                    call: "vkAllocateMemory",
                    result,
                });
            }
        };
        self.buffers.push((buffer, memory, needs.size));
        // SAFETY: fresh memory of a compatible type and sufficient size, offset 0 (aligned).
        vk_check("vkBindBufferMemory", unsafe {
            device.bind_buffer_memory(buffer, memory, 0)
        })?;
        Ok((buffer, memory))
    }

    /// A buffer holding `bytes`.
    pub fn buffer_with(
        &mut self,
        bytes: &[u8],
        usage: vk::BufferUsageFlags,
    ) -> Result<vk::Buffer, Error> {
        let (buffer, memory) = self.buffer(bytes.len() as u64, usage)?;
        let device = &self.gpu.device;
        // SAFETY: the memory was just allocated for this buffer: host-visible, bound, not
        // mapped and not in use by the device yet, and at least `bytes.len()` long (the
        // buffer's size, within its requirements' size); coherent, so no flush is needed
        // before the submit; unmapped before anything else can map it.
        unsafe {
            let ptr = vk_check(
                "vkMapMemory",
                device.map_memory(memory, 0, vk::WHOLE_SIZE, vk::MemoryMapFlags::empty()),
            )?;
            std::ptr::copy_nonoverlapping(bytes.as_ptr(), ptr as *mut u8, bytes.len());
            device.unmap_memory(memory);
        }
        Ok(buffer)
    }

    /// Reads `len` bytes back from the memory of one of these buffers; other memory, or
    /// more bytes than it holds, is an error. What the bytes mean is the caller's to know:
    /// after the fence of the submit that wrote them, and a TRANSFER_WRITE → HOST_READ
    /// barrier, the device's writes.
    pub fn read(&self, memory: vk::DeviceMemory, len: usize) -> Result<Vec<u8>, Error> {
        let device = &self.gpu.device;
        if !self
            .buffers
            .iter()
            .any(|&(_, m, size)| m == memory && len as u64 <= size)
        {
            return Err(Error::Interface(format!(
                "cannot read {len} bytes back: the memory is not one of this draw's buffers, or holds fewer"
            )));
        }
        let mut out = vec![0u8; len];
        // SAFETY: `memory` is one of these buffers' (checked above): host-visible, coherent
        // (no invalidate needed), bound, not mapped (every map here is undone before it
        // returns), and at least `len` bytes long, so the copy stays inside the mapping.
        unsafe {
            let ptr = vk_check(
                "vkMapMemory",
                device.map_memory(memory, 0, vk::WHOLE_SIZE, vk::MemoryMapFlags::empty()),
            )?;
            std::ptr::copy_nonoverlapping(ptr as *const u8, out.as_mut_ptr(), len);
            device.unmap_memory(memory);
        }
        Ok(out)
    }

    /// A 2-D optimal-tiling image with a view, in device memory where there is some.
    pub fn image(
        &mut self,
        format: vk::Format,
        width: u32,
        height: u32,
        usage: vk::ImageUsageFlags,
        aspect: vk::ImageAspectFlags,
    ) -> Result<(vk::Image, vk::ImageView), Error> {
        let needed = if aspect == vk::ImageAspectFlags::DEPTH {
            vk::FormatFeatureFlags::DEPTH_STENCIL_ATTACHMENT
        } else {
            vk::FormatFeatureFlags::COLOR_ATTACHMENT
        };
        self.image_with(
            &ImageShape {
                format,
                size: (width, height),
                levels: 1,
                cube: false,
            },
            usage,
            aspect,
            needed,
        )
    }

    /// A sampled RGBA8 texture (2-D or cube, every mip level) with a view, to be filled by a
    /// copy from a buffer.
    pub fn texture(
        &mut self,
        size: u32,
        levels: u32,
        cube: bool,
    ) -> Result<(vk::Image, vk::ImageView), Error> {
        self.image_with(
            &ImageShape {
                format: vk::Format::R8G8B8A8_UNORM,
                size: (size, size),
                levels,
                cube,
            },
            vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST,
            vk::ImageAspectFlags::COLOR,
            vk::FormatFeatureFlags::SAMPLED_IMAGE
                | vk::FormatFeatureFlags::SAMPLED_IMAGE_FILTER_LINEAR
                | vk::FormatFeatureFlags::TRANSFER_DST,
        )
    }

    fn image_with(
        &mut self,
        shape: &ImageShape,
        usage: vk::ImageUsageFlags,
        aspect: vk::ImageAspectFlags,
        needed: vk::FormatFeatureFlags,
    ) -> Result<(vk::Image, vk::ImageView), Error> {
        let device = &self.gpu.device;
        let format = shape.format;
        let (width, height) = shape.size;
        let layers = if shape.cube { 6 } else { 1 };
        // SAFETY: a query on a physical device of this instance.
        let props = unsafe {
            self.gpu
                .instance
                .get_physical_device_format_properties(self.gpu.physical, format)
        };
        if !props.optimal_tiling_features.contains(needed) {
            return Err(Error::NoDevice(format!(
                "the device lacks {needed:?} for {format:?}"
            )));
        }
        let info = vk::ImageCreateInfo::default()
            .flags(if shape.cube {
                vk::ImageCreateFlags::CUBE_COMPATIBLE
            } else {
                vk::ImageCreateFlags::empty()
            })
            .image_type(vk::ImageType::TYPE_2D)
            .format(format)
            .extent(vk::Extent3D {
                width,
                height,
                depth: 1,
            })
            .mip_levels(shape.levels)
            .array_layers(layers)
            .samples(vk::SampleCountFlags::TYPE_1)
            .tiling(vk::ImageTiling::OPTIMAL)
            .usage(usage)
            .sharing_mode(vk::SharingMode::EXCLUSIVE)
            .initial_layout(vk::ImageLayout::UNDEFINED);
        // SAFETY: the format supports this use (checked above); tracked for destruction.
        let image = vk_check("vkCreateImage", unsafe { device.create_image(&info, None) })?;
        // SAFETY: `image` belongs to this device.
        let needs = unsafe { device.get_image_memory_requirements(image) };
        let kind = self
            .memory_type(
                needs.memory_type_bits,
                vk::MemoryPropertyFlags::DEVICE_LOCAL,
            )
            .or_else(|| self.memory_type(needs.memory_type_bits, vk::MemoryPropertyFlags::empty()));
        let alloc = vk::MemoryAllocateInfo::default()
            .allocation_size(needs.size)
            .memory_type_index(kind.unwrap_or(0));
        // SAFETY: size and type from the image's requirements.
        let memory = match unsafe { device.allocate_memory(&alloc, None) } {
            Ok(m) => m,
            Err(result) => {
                // SAFETY: not bound or used yet.
                unsafe { device.destroy_image(image, None) };
                return Err(Error::Vulkan {
                    call: "vkAllocateMemory",
                    result,
                });
            }
        };
        // SAFETY: fresh, compatible memory at offset 0.
        if let Err(result) = unsafe { device.bind_image_memory(image, memory, 0) } {
            // SAFETY: neither is in use.
            unsafe {
                device.destroy_image(image, None);
                device.free_memory(memory, None);
            }
            return Err(Error::Vulkan {
                call: "vkBindImageMemory",
                result,
            });
        }
        let view_info = vk::ImageViewCreateInfo::default()
            .image(image)
            .view_type(if shape.cube {
                vk::ImageViewType::CUBE
            } else {
                vk::ImageViewType::TYPE_2D
            })
            .format(format)
            .subresource_range(
                vk::ImageSubresourceRange::default()
                    .aspect_mask(aspect)
                    .level_count(shape.levels)
                    .layer_count(layers),
            );
        // SAFETY: the view matches the image's format, type, levels and layers.
        let view = match unsafe { device.create_image_view(&view_info, None) } {
            Ok(v) => v,
            Err(result) => {
                // SAFETY: neither is in use.
                unsafe {
                    device.destroy_image(image, None);
                    device.free_memory(memory, None);
                }
                return Err(Error::Vulkan {
                    call: "vkCreateImageView",
                    result,
                });
            }
        };
        self.images.push((image, memory, view));
        Ok((image, view))
    }
}

/// What [`Resources::image_with`] creates: a 2-D image of `levels` mip levels, six layers
/// (a cube) where `cube`.
struct ImageShape {
    format: vk::Format,
    size: (u32, u32),
    levels: u32,
    cube: bool,
}

impl Drop for Resources<'_> {
    fn drop(&mut self) {
        let d = &self.gpu.device;
        // SAFETY: the device is idle first (nothing created here is still in use, also on
        // error paths after a submit); then every object is destroyed once, children before
        // the objects they were created from.
        unsafe {
            let _ = d.device_wait_idle();
            self.fences.drain(..).for_each(|x| d.destroy_fence(x, None));
            self.query_pools
                .drain(..)
                .for_each(|x| d.destroy_query_pool(x, None));
            self.command_pools
                .drain(..)
                .for_each(|x| d.destroy_command_pool(x, None));
            self.pipelines
                .drain(..)
                .for_each(|x| d.destroy_pipeline(x, None));
            self.framebuffers
                .drain(..)
                .for_each(|x| d.destroy_framebuffer(x, None));
            self.render_passes
                .drain(..)
                .for_each(|x| d.destroy_render_pass(x, None));
            self.layouts
                .drain(..)
                .for_each(|x| d.destroy_pipeline_layout(x, None));
            self.pools
                .drain(..)
                .for_each(|x| d.destroy_descriptor_pool(x, None));
            self.set_layouts
                .drain(..)
                .for_each(|x| d.destroy_descriptor_set_layout(x, None));
            self.modules
                .drain(..)
                .for_each(|x| d.destroy_shader_module(x, None));
            self.samplers
                .drain(..)
                .for_each(|x| d.destroy_sampler(x, None));
            for (image, memory, view) in self.images.drain(..) {
                d.destroy_image_view(view, None);
                d.destroy_image(image, None);
                d.free_memory(memory, None);
            }
            for (buffer, memory, _) in self.buffers.drain(..) {
                d.destroy_buffer(buffer, None);
                d.free_memory(memory, None);
            }
        }
    }
}
