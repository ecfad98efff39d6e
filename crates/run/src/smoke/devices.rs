//! The devices every smoke test in the process shares: one lavapipe device with the
//! validation layer on, and one wgpu adapter, each opened on first use.

use std::sync::{MutexGuard, OnceLock};

use crate::vulkan::Gpu;
use crate::wgpu::WgpuGpu;
use crate::Error;

/// The process's shared lavapipe device, validation on.
pub(super) fn gpu() -> Result<MutexGuard<'static, Gpu>, Error> {
    Gpu::shared()
}

/// The process's shared wgpu adapter (lavapipe's), opened on first use.
pub(super) fn wgpu_gpu() -> Result<&'static WgpuGpu, Error> {
    static GPU: OnceLock<WgpuGpu> = OnceLock::new();
    if GPU.get().is_none() {
        let _ = GPU.set(WgpuGpu::new(None)?);
    }
    GPU.get()
        .ok_or_else(|| Error::Wgpu("no wgpu adapter".into()))
}
