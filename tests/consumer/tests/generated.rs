//! The generated module against halfway itself: the uniform bytes sit where the interface
//! map says, and the embedded SPIR-V is what the translator writes.

use halfway::{FrontOptions, Output, Source, Target};
use halfway_consumer::{blinn_phong, classic_uniforms, uniform_bytes};

fn pair() -> (halfway::Parsed, halfway::Parsed) {
    let read = |name: &str| {
        let path = format!("{}/../../shaders/{name}", env!("CARGO_MANIFEST_DIR"));
        Source::new(
            format!("../../shaders/{name}"),
            std::fs::read(path).unwrap(),
        )
    };
    halfway::parse_pair(
        &read("blinn_phong.vert"),
        &read("blinn_phong.frag"),
        &FrontOptions::new(),
    )
    .unwrap()
}

fn floats(bytes: &[u8]) -> Vec<f32> {
    bytes
        .chunks(4)
        .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

#[test]
fn uniform_values_land_at_the_interface_maps_offsets() {
    let (_, f) = pair();
    let u = classic_uniforms();
    let bytes = uniform_bytes(&u);
    let block = &f.interface().uniform_blocks[0];
    assert_eq!(bytes.len() as u32, block.size);
    assert_eq!(block.set, blinn_phong::HalfwayUniforms::SET);
    assert_eq!(block.binding, blinn_phong::HalfwayUniforms::BINDING);
    let at = |name: &str, n: usize| {
        let (_, m) = f
            .interface()
            .uniform(name)
            .unwrap_or_else(|| panic!("no {name}"));
        floats(&bytes[m.offset as usize..m.offset as usize + 4 * n])
    };
    assert_eq!(at("lightPos", 3), [1.0, 1.0, 1.0]);
    assert_eq!(at("lightPower", 1), [40.0]);
    assert_eq!(at("ambientColor", 3), [0.1, 0.0, 0.0]);
    assert_eq!(at("diffuseColor", 3), [0.5, 0.0, 0.0]);
    assert_eq!(at("shininess", 1), [16.0]);
    assert_eq!(at("screenGamma", 1), [2.2]);
}

#[test]
fn embedded_spirv_is_the_translators() {
    let (v, f) = pair();
    let words = |p: &halfway::Parsed| match halfway::write(p, Target::SpirV).unwrap() {
        Output::SpirV(w) => w,
        Output::Text(_) => unreachable!(),
    };
    assert_eq!(blinn_phong::vert::SPIRV, words(&v).as_slice());
    assert_eq!(blinn_phong::frag::SPIRV, words(&f).as_slice());
    assert_eq!(
        blinn_phong::vert::attribute::INPUT_POSITION,
        v.interface().attribute("inputPosition").unwrap().location
    );
    assert!(blinn_phong::frag::WGSL.contains("@fragment"));
}
