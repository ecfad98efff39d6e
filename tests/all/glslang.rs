//! glslang integration (feature `glslang`).
#![cfg(feature = "glslang")]

use halfway::front::glslang::{self, Input, Isolation};
use halfway::Stage;

fn show(text: &str, stage: Stage) {
    match glslang::validate("t.frag", text, stage, &[("FOO".into(), "1".into())], &Isolation::InProcess) {
        Ok(()) => println!("OK"),
        Err(d) => println!("{}", d.render(text, false)),
    }
}

#[test]
fn probe() {
    show("void main() { gl_FragColor = vec4(1.0); }\n", Stage::Fragment);
    show("precision mediump float;\nvoid main() { gl_FragColor = vec4(FOO); }\n", Stage::Fragment);
    show("#version 100\nprecision mediump float;\nvoid main() {\n  float x = foo;\n gl_FragColor = vec4(x); }\n", Stage::Fragment);
    show("#version 450\nlayout(location=0) out vec4 c;\nvoid main() { c = vec4(FOO); \n x }\n", Stage::Fragment);
    let t = std::time::Instant::now();
    let w = glslang::compile("t.frag", "#version 450\nlayout(location=0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n", Stage::Fragment, Input::Glsl, &[], &Isolation::InProcess);
    println!("{:?} {:?}", w.map(|w| w.len()), t.elapsed());
    let hlsl = std::fs::read_to_string("shaders/blinn_phong.hlsl").unwrap();
    let w = glslang::compile("b.hlsl", &hlsl, Stage::Vertex, Input::Hlsl { entry: "VSMain" }, &[], &Isolation::InProcess).unwrap();
    std::fs::write("/tmp/vs.spv", halfway::front::spirv::words_to_bytes(&w)).unwrap();
    let w = glslang::compile("b.hlsl", &hlsl, Stage::Fragment, Input::Hlsl { entry: "PSMain" }, &[], &Isolation::InProcess).unwrap();
    std::fs::write("/tmp/ps.spv", halfway::front::spirv::words_to_bytes(&w)).unwrap();
}

#[test]
fn probe_hlsl() {
    let hlsl = std::fs::read("shaders/blinn_phong.hlsl").unwrap();
    for (entry, stage) in [("VSMain", Stage::Vertex), ("PSMain", Stage::Fragment)] {
        let opts = halfway::FrontOptions { entry: Some(entry.into()), stage: Some(stage), ..Default::default() };
        let p = halfway::parse(&halfway::Source::new("b.hlsl", hlsl.clone()), &opts).unwrap();
        match halfway::write(&p, halfway::Target::Wgsl).unwrap() { halfway::Output::Text(t) => println!("{t}"), _ => {} }
    }
}
