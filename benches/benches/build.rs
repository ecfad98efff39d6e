//! `halfway::build` on one thread against several: the four canonical legacy shaders (two
//! pairs, two independent jobs) to SPIR-V, WGSL and MSL, side by side in one run.
//!
//! Run (the dev profile, near what a build script gets): `cargo bench -p halfway-benches --profile dev --bench build`.

use criterion::{criterion_group, criterion_main, Criterion};
use halfway::build::Shaders;
use halfway::MslVersion;
use halfway::Target;

fn sequential_against_parallel(c: &mut Criterion) {
    let package = tempfile::tempdir().unwrap();
    let shaders = package.path().join("shaders");
    std::fs::create_dir_all(&shaders).unwrap();
    for canonical in halfway::shaders::ALL
        .iter()
        .filter(|c| c.name.ends_with(".vert") || c.name.ends_with(".frag"))
    {
        std::fs::write(shaders.join(canonical.name), canonical.text).unwrap();
    }
    let out = package.path().join("out");
    std::fs::create_dir_all(&out).unwrap();
    let compile = |parallel: bool| {
        Shaders::new()
            .glob("shaders/*.vert")
            .glob("shaders/*.frag")
            .targets([
                Target::SpirV,
                Target::Wgsl,
                Target::Msl(MslVersion::DEFAULT),
            ])
            .parallel(parallel)
            .compile_into(package.path(), &out)
            .unwrap()
    };
    let mut group = c.benchmark_group("build: 2 canonical pairs -> spv+wgsl+msl");
    group.bench_function("one thread", |b| b.iter(|| compile(false)));
    group.bench_function("parallel", |b| b.iter(|| compile(true)));
    group.finish();
}

criterion_group!(benches, sequential_against_parallel);
criterion_main!(benches);
