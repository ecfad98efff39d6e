//! The savings table of `halfway specialize`: for every scene of the matrix
//! (`tests/scenes/*.toml`), generic against specialised, side by side in one run.
//!
//! ```sh
//! cargo run -p halfway-run --example specialize_savings -- [--frames 30] [--size 1024] [SCENE.toml...]
//! ```
//!
//! Per stage: SPIR-V instructions (halfway's, then after `spirv-opt -O`, the optimiser a user
//! would reach for and the anchor here), naga expressions and statements, uniform-block
//! bytes, varyings, attributes, and the lines of every text target. Per scene: the lavapipe
//! GPU time of one frame (timestamp queries around the render pass), median of `--frames`
//! frames after two warm-up frames, generic and specialised interleaved (`--frames 0`: counts
//! only).

use std::path::{Path, PathBuf};

use halfway::specialize::stats;
use halfway::{GlslVersion, MslVersion, ShaderModel};
use halfway::{Target, Via};
use halfway_run::scene::Scene;
use halfway_run::specialized;
use halfway_run::vulkan::{self, Gpu, GpuOptions};
use halfway_run::{CompiledProgram, CompiledStage};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut frames = 30usize;
    let mut size = 1024u32;
    let mut files: Vec<PathBuf> = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--frames" => frames = args.next().ok_or("--frames N")?.parse()?,
            "--size" => size = args.next().ok_or("--size N")?.parse()?,
            _ => files.push(arg.into()),
        }
    }
    if files.is_empty() {
        // The workspace root's scenes (this example lives in crates/run).
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/scenes");
        files = std::fs::read_dir(dir)?
            .map(|e| e.map(|e| e.path()))
            .collect::<Result<_, _>>()?;
        files.retain(|p| p.extension().is_some_and(|e| e == "toml"));
        files.sort();
    }
    let mut gpu = Gpu::new(&GpuOptions {
        device: None,
        validation: false,
    })?;
    println!("| scene | stage | SPIR-V instr. generic → specialised (ratio) | spirv-opt -O: generic → specialised (ratio) | expressions | statements | block bytes | varyings | attributes | lines WGSL / MSL / GLSL / HLSL |");
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    let mut times = Vec::new();
    for file in &files {
        let name = file
            .file_stem()
            .unwrap_or_default()
            .to_string_lossy()
            .into_owned();
        let text = std::fs::read_to_string(file)?;
        let mut scene = Scene::from_toml(&name, &text).map_err(|d| d.render(&text, false))?;
        scene.width = size;
        scene.height = size;
        let pair = specialized::program(&scene, &name, Via::Naga)?;
        for (stage, g, s) in [
            ("vert", &pair.generic.vertex, &pair.specialized.vertex),
            ("frag", &pair.generic.fragment, &pair.specialized.fragment),
        ] {
            println!("| {name} | {stage} | {} |", row(g, s)?);
        }
        if frames > 0 {
            let t = gpu_times(&mut gpu, &pair.generic, &pair.specialized, &scene, frames)?;
            times.push((name, t));
        }
    }
    if frames == 0 {
        return Ok(());
    }
    println!();
    println!("| scene | GPU ms generic | GPU ms specialised | ratio |");
    println!("| --- | --- | --- | --- |");
    for (name, (g, s)) in times {
        println!("| {name} | {g:.3} | {s:.3} | {:.2} |", s / g);
    }
    println!();
    println!("{size}x{size}, median of {frames} frames each after 2 warm-up frames, interleaved; device {}", gpu.name);
    Ok(())
}

fn ratio(g: usize, s: usize) -> String {
    format!("{g} → {s} ({:.2})", s as f64 / g.max(1) as f64)
}

fn row(g: &CompiledStage, s: &CompiledStage) -> Result<String, Box<dyn std::error::Error>> {
    let (cg, cs) = (stats::counts(&g.parsed)?, stats::counts(&s.parsed)?);
    let (og, os) = (
        stats::optimized_instructions(&g.spirv)?,
        stats::optimized_instructions(&s.spirv)?,
    );
    let lines = |p: &halfway::Parsed| -> Result<String, Box<dyn std::error::Error>> {
        let mut out = Vec::new();
        for t in [
            Target::Wgsl,
            Target::Msl(MslVersion::DEFAULT),
            Target::Glsl(GlslVersion::DEFAULT),
            Target::Hlsl(ShaderModel::DEFAULT),
        ] {
            let text = halfway::write(p, t)?;
            out.push(text.as_text().map_or(0, |t| t.lines().count()).to_string());
        }
        Ok(out.join(" / "))
    };
    Ok(format!(
        "{} | {} | {} | {} | {} | {} | {} | {} → {}",
        ratio(
            cg.spirv_instructions.unwrap_or(0),
            cs.spirv_instructions.unwrap_or(0)
        ),
        ratio(og, os),
        ratio(cg.expressions, cs.expressions),
        ratio(cg.statements, cs.statements),
        ratio(cg.uniform_bytes as usize, cs.uniform_bytes as usize),
        ratio(cg.varyings, cs.varyings),
        ratio(cg.attributes, cs.attributes),
        lines(&g.parsed)?,
        lines(&s.parsed)?,
    ))
}

/// Median GPU time of the generic and the specialised frame, interleaved.
fn gpu_times(
    gpu: &mut Gpu,
    generic: &CompiledProgram,
    special: &CompiledProgram,
    scene: &Scene,
    frames: usize,
) -> Result<(f64, f64), Box<dyn std::error::Error>> {
    let (mut g, mut s) = (Vec::new(), Vec::new());
    for i in 0..frames + 2 {
        let a = vulkan::render(gpu, generic, scene, false)?.stats.gpu_ms;
        let b = vulkan::render(gpu, special, scene, false)?.stats.gpu_ms;
        if i >= 2 {
            g.push(a.ok_or("the queue has no timestamps")?);
            s.push(b.ok_or("the queue has no timestamps")?);
        }
    }
    Ok((median(&mut g), median(&mut s)))
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}
