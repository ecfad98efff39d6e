//! In-process translation speed: every canonical shader to SPIR-V, WGSL and MSL, and the
//! headline case, `blinn_phong.frag` to MSL, front end to back end. The whole-process
//! comparison with naga's CLI and glslang + spirv-cross is `scripts/bench-cli.sh`.
//!
//! Run: `cargo bench -p halfway-benches --bench translate`.

use criterion::{criterion_group, criterion_main, Criterion};
use halfway::MslVersion;
use halfway::{emit, shaders, FrontOptions, Target};

fn canonical_to_three_targets(c: &mut Criterion) {
    let options = FrontOptions::default();
    let targets = [
        Target::SpirV,
        Target::Wgsl,
        Target::Msl(MslVersion::DEFAULT),
    ];
    c.bench_function("all canonical shaders -> spv+wgsl+msl", |b| {
        b.iter(|| {
            let stages = emit::canonical_stages(&options).unwrap();
            emit::write_targets(&stages, &targets).unwrap()
        })
    });
    let frag = shaders::find("blinn_phong.frag").unwrap().source();
    c.bench_function("blinn_phong.frag -> msl", |b| {
        b.iter(|| {
            let parsed = halfway::parse(&frag, &options).unwrap();
            halfway::write(&parsed, Target::Msl(MslVersion::DEFAULT)).unwrap()
        })
    });
    // The same work minus halfway's lowering: naga alone on the GLSL 450 the lowering wrote,
    // as naga's CLI would run it. The difference is what the lowering costs.
    let parsed = halfway::parse(&frag, &options).unwrap();
    let lowered = parsed.lowered().unwrap().to_owned();
    let lowered = halfway::Source::new("lowered.frag", lowered);
    c.bench_function("lowered GLSL 450 -> msl (naga alone)", |b| {
        b.iter(|| {
            let parsed = halfway::parse(&lowered, &options).unwrap();
            halfway::write(&parsed, Target::Msl(MslVersion::DEFAULT)).unwrap()
        })
    });
    let stages = emit::canonical_stages(&options).unwrap();
    let parsed = &stages
        .iter()
        .find(|s| s.name == "blinn_phong.frag")
        .unwrap()
        .parsed;
    c.bench_function("blinn_phong.frag -> msl (back end only)", |b| {
        b.iter(|| halfway::write(parsed, Target::Msl(MslVersion::DEFAULT)).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = canonical_to_three_targets
}
criterion_main!(benches);
