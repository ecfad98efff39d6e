//! The Vulkan instance, device selection and the validation messenger: one [`Gpu`] per
//! process is enough (tests share one behind a mutex), and everything else borrows it.

use std::ffi::{c_void, CStr, CString};
use std::sync::{Mutex, MutexGuard, OnceLock};

use ash::{ext::debug_utils, vk};

use crate::{quiet_loader, vk_check, Error};

const VALIDATION_LAYER: &CStr = c"VK_LAYER_KHRONOS_validation";
const INSTALL_DRIVER: &str =
    "install mesa-vulkan-drivers and libvulkan1 (apt-get install mesa-vulkan-drivers libvulkan1)";

/// How to open the GPU.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct GpuOptions {
    /// A device index (`0`) or a case-insensitive substring of the device name (`llvmpipe`,
    /// `radv`). `None`: lavapipe, so that results do not depend on the machine's GPU.
    pub device: Option<String>,
    /// Turn on `VK_LAYER_KHRONOS_validation` and collect its messages.
    pub validation: bool,
}

/// An opened Vulkan device with one graphics queue.
///
/// The runners take `&mut Gpu`: Vulkan requires external synchronization of the queue and of
/// command pools, and the borrow checker enforces it that way for free.
pub struct Gpu {
    // Kept alive: the instance's function pointers come from the loader this owns.
    _entry: ash::Entry,
    pub(crate) instance: ash::Instance,
    messenger: Option<(debug_utils::Instance, vk::DebugUtilsMessengerEXT)>,
    /// The messenger's sink. Boxed so that its address, which the layer holds as user data,
    /// stays put when the `Gpu` moves.
    messages: Box<Mutex<Vec<String>>>,
    pub(crate) physical: vk::PhysicalDevice,
    pub(crate) device: ash::Device,
    pub(crate) queue: vk::Queue,
    pub(crate) queue_family: u32,
    pub(crate) memory: vk::PhysicalDeviceMemoryProperties,
    /// Nanoseconds per timestamp tick; `None` when the queue has no timestamps.
    pub(crate) timestamp_period_ns: Option<f64>,
    /// Whether `geometryShader` is on, which the capture pass's `gl_PrimitiveID` needs.
    pub(crate) primitive_id: bool,
    /// Whether `shaderFloat16` and 16-bit uniform/storage access are on (the `f16` variant's
    /// SPIR-V needs them).
    pub float16: bool,
    /// The largest square colour target the device draws: the least of
    /// `maxFramebufferWidth`, `maxFramebufferHeight` and `maxImageDimension2D`.
    pub max_framebuffer: u32,
    /// The device's name, as the driver reports it.
    pub name: String,
    /// Whether the validation layer is on (its messages are then collected).
    pub validation: bool,
}

// SAFETY: the handles are plain identifiers and ash's function tables are immutable; the one
// piece of shared state, the message sink, is a Mutex. External synchronization of the queue
// and pools is guaranteed by the runners taking `&mut Gpu`.
unsafe impl Send for Gpu {}

/// Writes every message the layer reports into the `Mutex<Vec<String>>` at `user_data`.
unsafe extern "system" fn collect(
    severity: vk::DebugUtilsMessageSeverityFlagsEXT,
    kind: vk::DebugUtilsMessageTypeFlagsEXT,
    data: *const vk::DebugUtilsMessengerCallbackDataEXT<'_>,
    user_data: *mut c_void,
) -> vk::Bool32 {
    // SAFETY: the layer passes a valid callback-data pointer for the duration of the call
    // (VUID of PFN_vkDebugUtilsMessengerCallbackEXT), and `user_data` is the boxed sink that
    // outlives the messenger (it is destroyed before the box is dropped).
    let (text, sink) = unsafe {
        let text = (*data)
            .message_as_c_str()
            .map(|m| m.to_string_lossy().into_owned())
            .unwrap_or_default();
        (text, &*(user_data as *const Mutex<Vec<String>>))
    };
    if let Ok(mut sink) = sink.lock() {
        sink.push(format!("{severity:?} {kind:?}: {text}"));
    }
    vk::FALSE
}

fn messenger_info(sink: &Mutex<Vec<String>>) -> vk::DebugUtilsMessengerCreateInfoEXT<'_> {
    // Warnings and errors: info and verbose are the loader's and layer's chatter about
    // themselves (which layers loaded, which ICD), not statements about halfway's use of
    // Vulkan.
    vk::DebugUtilsMessengerCreateInfoEXT::default()
        .message_severity(
            vk::DebugUtilsMessageSeverityFlagsEXT::WARNING
                | vk::DebugUtilsMessageSeverityFlagsEXT::ERROR,
        )
        .message_type(
            vk::DebugUtilsMessageTypeFlagsEXT::GENERAL
                | vk::DebugUtilsMessageTypeFlagsEXT::VALIDATION
                | vk::DebugUtilsMessageTypeFlagsEXT::PERFORMANCE,
        )
        .pfn_user_callback(Some(collect))
        .user_data(sink as *const Mutex<Vec<String>> as *mut c_void)
}

impl Gpu {
    /// The process's one lavapipe device with validation on, for harnesses and tests that
    /// draw many small frames: creating an instance and a device costs more than a small
    /// render. Callers take turns through the lock; a caller that panicked leaves the device
    /// usable.
    pub fn shared() -> Result<MutexGuard<'static, Gpu>, Error> {
        static GPU: OnceLock<Mutex<Gpu>> = OnceLock::new();
        if GPU.get().is_none() {
            let gpu = Gpu::new(&GpuOptions {
                device: None,
                validation: true,
            })?;
            // Another thread may have set it meanwhile; either device will do.
            let _ = GPU.set(Mutex::new(gpu));
        }
        let gpu = GPU
            .get()
            .ok_or_else(|| Error::NoDevice("no Vulkan device".into()))?;
        Ok(gpu.lock().unwrap_or_else(|poisoned| poisoned.into_inner()))
    }

    /// Loads Vulkan, creates an instance (with validation when asked) and opens the chosen
    /// device.
    pub fn new(options: &GpuOptions) -> Result<Gpu, Error> {
        quiet_loader();
        // SAFETY: loading libvulkan runs its initialisers; the loader is a well-behaved
        // library, and the Entry keeps it loaded for the life of the Gpu.
        let entry = unsafe { ash::Entry::load() }.map_err(|e| {
            Error::NoVulkan(format!(
                "cannot load the Vulkan loader ({e}): {INSTALL_DRIVER}"
            ))
        })?;
        let messages: Box<Mutex<Vec<String>>> = Box::default();
        let mut layers = Vec::new();
        let mut extensions = Vec::new();
        if options.validation {
            // SAFETY: plain enumeration, no handles involved.
            let available = vk_check("vkEnumerateInstanceLayerProperties", unsafe {
                entry.enumerate_instance_layer_properties()
            })?;
            let found = available
                .iter()
                .any(|l| l.layer_name_as_c_str() == Ok(VALIDATION_LAYER));
            if !found {
                return Err(Error::NoValidationLayer);
            }
            layers.push(VALIDATION_LAYER.as_ptr());
            extensions.push(debug_utils::NAME.as_ptr());
        }
        let app_name = CString::new("halfway").unwrap_or_default();
        let app = vk::ApplicationInfo::default()
            .application_name(&app_name)
            .application_version(1)
            .engine_name(&app_name)
            .api_version(vk::API_VERSION_1_1);
        let mut during_create = messenger_info(&messages);
        let mut info = vk::InstanceCreateInfo::default()
            .application_info(&app)
            .enabled_layer_names(&layers)
            .enabled_extension_names(&extensions);
        if options.validation {
            // Chained so that messages about instance creation itself are caught too.
            info = info.push_next(&mut during_create);
        }
        // SAFETY: every pointer in `info` (names, layers, chained messenger info) outlives the
        // call; the sink the messenger info points at is boxed and outlives the instance.
        let instance =
            unsafe { entry.create_instance(&info, None) }.map_err(|result| match result {
                vk::Result::ERROR_INCOMPATIBLE_DRIVER | vk::Result::ERROR_INITIALIZATION_FAILED => {
                    Error::NoVulkan(format!("no Vulkan driver ({result}): {INSTALL_DRIVER}"))
                }
                vk::Result::ERROR_LAYER_NOT_PRESENT => Error::NoValidationLayer,
                result => Error::Vulkan {
                    call: "vkCreateInstance",
                    result,
                },
            })?;
        Gpu::finish(entry, instance, messages, options)
    }

    /// The rest of `new` once the instance exists: on error it destroys the instance.
    fn finish(
        entry: ash::Entry,
        instance: ash::Instance,
        messages: Box<Mutex<Vec<String>>>,
        options: &GpuOptions,
    ) -> Result<Gpu, Error> {
        let messenger = if options.validation {
            let loader = debug_utils::Instance::new(&entry, &instance);
            // SAFETY: the instance was created with VK_EXT_debug_utils enabled; the sink is
            // boxed and outlives the messenger (destroyed in Drop before the box).
            match unsafe { loader.create_debug_utils_messenger(&messenger_info(&messages), None) } {
                Ok(m) => Some((loader, m)),
                Err(result) => {
                    // SAFETY: nothing was created from the instance yet.
                    unsafe { instance.destroy_instance(None) };
                    return Err(Error::Vulkan {
                        call: "vkCreateDebugUtilsMessengerEXT",
                        result,
                    });
                }
            }
        } else {
            None
        };
        let destroy = |messenger: &Option<(debug_utils::Instance, vk::DebugUtilsMessengerEXT)>| {
            // SAFETY: called only on error paths, before any device exists; the messenger is
            // destroyed before its instance.
            unsafe {
                if let Some((loader, m)) = messenger {
                    loader.destroy_debug_utils_messenger(*m, None);
                }
                instance.destroy_instance(None);
            }
        };
        let picked = match select_device(&instance, options.device.as_deref()) {
            Ok(p) => p,
            Err(e) => {
                destroy(&messenger);
                return Err(e);
            }
        };
        match open_device(&instance, picked) {
            Ok((device, queue, queue_family, primitive_id, float16)) => {
                // SAFETY: `picked` is a handle enumerated from this instance.
                let (props, memory) = unsafe {
                    (
                        instance.get_physical_device_properties(picked),
                        instance.get_physical_device_memory_properties(picked),
                    )
                };
                // SAFETY: as above.
                let families =
                    unsafe { instance.get_physical_device_queue_family_properties(picked) };
                let ticks = families[queue_family as usize].timestamp_valid_bits > 0
                    && props.limits.timestamp_compute_and_graphics != 0;
                Ok(Gpu {
                    _entry: entry,
                    instance,
                    messenger,
                    messages,
                    physical: picked,
                    device,
                    queue,
                    queue_family,
                    memory,
                    timestamp_period_ns: ticks.then_some(props.limits.timestamp_period as f64),
                    primitive_id,
                    float16,
                    max_framebuffer: props
                        .limits
                        .max_framebuffer_width
                        .min(props.limits.max_framebuffer_height)
                        .min(props.limits.max_image_dimension2_d),
                    name: props
                        .device_name_as_c_str()
                        .map(|n| n.to_string_lossy().into_owned())
                        .unwrap_or_default(),
                    validation: options.validation,
                })
            }
            Err(e) => {
                destroy(&messenger);
                Err(e)
            }
        }
    }

    /// The validation messages since the last call (empty without validation).
    pub fn take_messages(&self) -> Vec<String> {
        self.messages
            .lock()
            .map(|mut m| std::mem::take(&mut *m))
            .unwrap_or_default()
    }
}

impl Drop for Gpu {
    fn drop(&mut self) {
        // SAFETY: children before parents (device, then messenger, then instance), after the
        // device is idle so that nothing destroyed is still in use.
        unsafe {
            let _ = self.device.device_wait_idle();
            self.device.destroy_device(None);
            if let Some((loader, m)) = self.messenger.take() {
                loader.destroy_debug_utils_messenger(m, None);
            }
            self.instance.destroy_instance(None);
        }
    }
}

/// Every physical device's name, in enumeration order (what `--device N` indexes).
pub fn device_names(instance: &ash::Instance) -> Result<Vec<(vk::PhysicalDevice, String)>, Error> {
    // SAFETY: enumeration on a valid instance.
    let devices = vk_check("vkEnumeratePhysicalDevices", unsafe {
        instance.enumerate_physical_devices()
    })?;
    Ok(devices
        .into_iter()
        .map(|d| {
            // SAFETY: `d` was just enumerated from this instance.
            let props = unsafe { instance.get_physical_device_properties(d) };
            let name = props
                .device_name_as_c_str()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            (d, name)
        })
        .collect())
}

/// The device `wanted` names: an index, a name substring, or (None) lavapipe.
fn select_device(
    instance: &ash::Instance,
    wanted: Option<&str>,
) -> Result<vk::PhysicalDevice, Error> {
    let devices = device_names(instance)?;
    if devices.is_empty() {
        return Err(Error::NoVulkan(format!(
            "no Vulkan device found: {INSTALL_DRIVER}"
        )));
    }
    let list = || {
        devices
            .iter()
            .enumerate()
            .map(|(i, (_, n))| format!("{i}: {n}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let found = match wanted {
        None => devices.iter().find(|(_, n)| n.contains("llvmpipe")),
        Some(w) => match w.parse::<usize>() {
            Ok(i) => devices.get(i),
            Err(_) => devices
                .iter()
                .find(|(_, n)| n.to_lowercase().contains(&w.to_lowercase())),
        },
    };
    match (found, wanted) {
        (Some((d, _)), _) => Ok(*d),
        (None, None) => Err(Error::NoVulkan(format!(
            "lavapipe (llvmpipe) is not among the Vulkan devices ({}): {INSTALL_DRIVER}, or choose a device with --device",
            list()
        ))),
        (None, Some(w)) => Err(Error::NoDevice(format!(
            "no Vulkan device matches `{w}` (devices: {}); lavapipe needs mesa-vulkan-drivers and libvulkan1 (apt-get install mesa-vulkan-drivers libvulkan1)",
            list()
        ))),
    }
}

/// A logical device with one graphics queue; `geometryShader` on where the device has it.
fn open_device(
    instance: &ash::Instance,
    physical: vk::PhysicalDevice,
) -> Result<(ash::Device, vk::Queue, u32, bool, bool), Error> {
    // SAFETY: `physical` was enumerated from `instance`.
    let families = unsafe { instance.get_physical_device_queue_family_properties(physical) };
    let family = families
        .iter()
        .position(|f| f.queue_flags.contains(vk::QueueFlags::GRAPHICS))
        .ok_or_else(|| Error::NoDevice("the device has no graphics queue".into()))?
        as u32;
    // SAFETY: as above.
    let supported = unsafe { instance.get_physical_device_features(physical) };
    let primitive_id = supported.geometry_shader != 0;
    let features = vk::PhysicalDeviceFeatures::default().geometry_shader(primitive_id);
    let float16 = float16_support(instance, physical)?;
    let priorities = [1.0f32];
    let queues = [vk::DeviceQueueCreateInfo::default()
        .queue_family_index(family)
        .queue_priorities(&priorities)];
    // What the `f16` variant's SPIR-V declares (naga writes `Float16` with the two 16-bit
    // storage capabilities for every f16 type), on where the device has all of it.
    let mut half = vk::PhysicalDeviceShaderFloat16Int8Features::default().shader_float16(true);
    let mut storage = vk::PhysicalDevice16BitStorageFeatures::default()
        .storage_buffer16_bit_access(true)
        .uniform_and_storage_buffer16_bit_access(true);
    let extensions = [ash::khr::shader_float16_int8::NAME.as_ptr()];
    let mut info = vk::DeviceCreateInfo::default()
        .queue_create_infos(&queues)
        .enabled_features(&features);
    if float16 {
        info = info
            .enabled_extension_names(&extensions)
            .push_next(&mut half)
            .push_next(&mut storage);
    }
    // SAFETY: the family index exists, features are a subset of the supported ones, and the
    // infos outlive the call.
    let device = vk_check("vkCreateDevice", unsafe {
        instance.create_device(physical, &info, None)
    })?;
    // SAFETY: queue 0 of `family` was requested above.
    let queue = unsafe { device.get_device_queue(family, 0) };
    Ok((device, queue, family, primitive_id, float16))
}

/// Whether the device has `VK_KHR_shader_float16_int8` with `shaderFloat16`, and
/// `storageBuffer16BitAccess` and `uniformAndStorageBuffer16BitAccess`.
fn float16_support(instance: &ash::Instance, physical: vk::PhysicalDevice) -> Result<bool, Error> {
    // SAFETY: `physical` was enumerated from `instance`.
    let extensions = vk_check("vkEnumerateDeviceExtensionProperties", unsafe {
        instance.enumerate_device_extension_properties(physical)
    })?;
    if !extensions
        .iter()
        .any(|e| e.extension_name_as_c_str() == Ok(ash::khr::shader_float16_int8::NAME))
    {
        return Ok(false);
    }
    let mut half = vk::PhysicalDeviceShaderFloat16Int8Features::default();
    let mut storage = vk::PhysicalDevice16BitStorageFeatures::default();
    let mut features = vk::PhysicalDeviceFeatures2::default()
        .push_next(&mut half)
        .push_next(&mut storage);
    // SAFETY: as above; the chained structures outlive the call (Vulkan 1.1 instance).
    unsafe { instance.get_physical_device_features2(physical, &mut features) };
    Ok(half.shader_float16 != 0
        && storage.storage_buffer16_bit_access != 0
        && storage.uniform_and_storage_buffer16_bit_access != 0)
}
