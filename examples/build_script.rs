//! What a `build.rs` does with halfway as a build-dependency (`default-features = false`:
//! naga only): translate a WebGL1 shader pair at build time to SPIR-V and WGSL, and keep the
//! interface map for the host code.
//!
//! Run: `cargo run --no-default-features --example build_script -- OUT_DIR`

use halfway::{shaders, FrontOptions, Target};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out_dir = std::path::PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "target/shaders".into()),
    );
    std::fs::create_dir_all(&out_dir)?;
    // In a real build script: Source::new(path, std::fs::read(path)?) and
    // println!("cargo:rerun-if-changed={path}").
    let vert = shaders::find("blinn_phong.vert")
        .ok_or("no vertex shader")?
        .source();
    let frag = shaders::find("blinn_phong.frag")
        .ok_or("no fragment shader")?
        .source();
    let (v, f) = halfway::parse_pair(&vert, &frag, &FrontOptions::default())?;
    for (name, parsed) in [("blinn_phong.vert", &v), ("blinn_phong.frag", &f)] {
        for target in [Target::SpirV, Target::Wgsl] {
            let path = out_dir.join(format!("{name}.{}", target.extension()));
            std::fs::write(&path, halfway::write(parsed, target)?.to_bytes())?;
        }
    }
    std::fs::write(
        out_dir.join("blinn_phong.interface.json"),
        serde_json::to_string_pretty(&f.interface)?,
    )?;
    println!(
        "wrote SPIR-V, WGSL and the interface map to {}",
        out_dir.display()
    );
    Ok(())
}
