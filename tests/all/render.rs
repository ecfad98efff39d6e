//! The Vulkan smoke tests: every canonical program on lavapipe, with validation on.

use std::sync::{Mutex, MutexGuard, OnceLock};

use halfway::run::vulkan::{self, Gpu, GpuOptions};
use halfway::run::CompiledProgram;
use halfway::scene::{Program, Scene};
use halfway::Via;

/// One instance and device per test process: creating them costs more than a small render.
fn gpu() -> MutexGuard<'static, Gpu> {
    static GPU: OnceLock<Mutex<Gpu>> = OnceLock::new();
    GPU.get_or_init(|| {
        let options = GpuOptions { device: None, validation: true };
        Mutex::new(Gpu::new(&options).unwrap_or_else(|e| panic!("cannot open the Vulkan device: {e}")))
    })
    .lock()
    .unwrap_or_else(|poisoned| poisoned.into_inner())
}

fn small_scene(program: Program) -> Scene {
    Scene { width: 64, height: 64, program, ..Scene::default() }
}

#[test]
fn render_blinn_phong_naga_smoke() {
    let program = CompiledProgram::canonical(Program::BlinnPhong, Via::Naga).unwrap_or_else(|e| panic!("{e}"));
    let scene = small_scene(Program::BlinnPhong);
    let frame = vulkan::render(&mut gpu(), &program, &scene, false).unwrap_or_else(|e| panic!("{e}"));
    assert!(frame.messages.is_empty(), "{:#?}", frame.messages);
    frame.unorm.save_png(std::path::Path::new("/tmp/hw_bp.png")).unwrap();
    eprintln!("{:?}", frame.stats);
}
