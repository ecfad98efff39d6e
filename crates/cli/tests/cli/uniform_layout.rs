//! Uniform block layouts derived by hand from the rules (std140, HLSL's packing), against
//! the interface map and the bytes the runner writes: offsets never read back through the map
//! they are meant to check.

use halfway::Via;
use halfway_run::scene::{Program, Scene};
use halfway_run::uniforms::{self, ClipDepth};
use halfway_run::{CompiledProgram, Error};

/// A block's members by name and byte offset, in offset order.
pub(crate) type Layout = &'static [(&'static str, u32)];

/// The canonical legacy pair's one block (both stages share it: the vertex stage's uniforms
/// first, then the fragment stage's, in declaration order), laid out by hand from std140's
/// rules (GLSL 4.50 §7.6.2.2): a mat4 is four 16-aligned vec4 columns (64 bytes); a vec3
/// aligns to 16, and a scalar after it packs into its fourth word; an int after a mat4 sits
/// at the next 4. Size 292, rounded up to 304.
pub(crate) const BLINN_PHONG_BLOCK_SIZE: usize = 304;
pub(crate) const BLINN_PHONG_STD140: Layout = &[
    ("projection", 0),
    ("modelview", 64),
    ("normalMat", 128),
    ("mode", 192),
    ("lightPos", 208),
    ("lightColor", 224),
    ("lightPower", 236),
    ("ambientColor", 240),
    ("diffuseColor", 256),
    ("specColor", 272),
    ("shininess", 284),
    ("screenGamma", 288),
];

/// `blinn_phong.hlsl`'s cbuffers by hand, HLSL's packing (which agrees with std140 here): a
/// float3 that would cross a 16-byte register starts the next one; a scalar after a float3
/// fills its register; the struct `PointLight` starts a register and ends on one (48 bytes).
const HLSL_TRANSFORM: Layout = &[("projection", 0), ("modelview", 64), ("normalMat", 128)];
const HLSL_MATERIAL: Layout = &[
    ("light.position", 0),
    ("light.diffuseColor", 16),
    ("light.diffusePower", 28),
    ("light.specularColor", 32),
    ("light.specularPower", 44),
    ("ambientColor", 48),
    ("specularHardness", 60),
    ("diffuseMaterial", 64),
    ("screenGamma", 76),
    ("specularMaterial", 80),
    ("mode", 92),
];

/// The little-endian bytes a host must write for a scene value: f32 components, an i32, or a
/// column-major matrix (column c at 16·c).
pub(crate) fn value_bytes(value: &uniforms::Value) -> Vec<u8> {
    match value {
        uniforms::Value::Floats(v) => v.iter().flat_map(|x| (*x as f32).to_le_bytes()).collect(),
        uniforms::Value::Int(i) => i.to_le_bytes().to_vec(),
        uniforms::Value::Matrix(m) => m
            .iter()
            .flatten()
            .flat_map(|x| (*x as f32).to_le_bytes())
            .collect(),
    }
}

/// The uniform bytes sit where the layout rules put them: every member's offset in the
/// interface map is the one derived by hand above (legacy GLSL: the lowering's std140 block;
/// HLSL: reflected cbuffers with struct members), every value the scene gives is at that
/// offset in the buffer the runner writes, and a member the scene cannot fill is an error,
/// not a zero.
#[test]
fn render_uniforms_follow_the_interface_map() {
    let cases: [(Program, Via, ClipDepth, &[Layout]); 2] = [
        (
            Program::BlinnPhong,
            Via::Naga,
            ClipDepth::MinusOneToOne,
            &[BLINN_PHONG_STD140],
        ),
        (
            Program::Hlsl,
            Via::Glslang,
            ClipDepth::ZeroToOne,
            &[HLSL_TRANSFORM, HLSL_MATERIAL],
        ),
    ];
    for (program, via, clip, layouts) in cases {
        let compiled = CompiledProgram::canonical(program, via)
            .unwrap_or_else(|e| panic!("{program:?} via {via:?}: {e}"));
        assert_eq!(compiled.clip, clip);
        let s = Scene {
            program,
            ..Scene::default()
        };
        let blocks =
            uniforms::program_blocks(&compiled.interfaces()).unwrap_or_else(|e| panic!("{e}"));
        let buffers =
            uniforms::uniform_buffers(&s, &blocks, clip).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(blocks.len(), layouts.len(), "{program:?}: {blocks:#?}");
        for ((block, buffer), layout) in blocks.iter().zip(&buffers).zip(layouts.iter()) {
            assert_eq!((buffer.set, buffer.binding), (block.set, block.binding));
            let mut laid: Vec<(&str, u32)> = block
                .members
                .iter()
                .map(|m| (m.name.as_str(), m.offset))
                .collect();
            laid.sort_by_key(|(_, offset)| *offset);
            assert_eq!(
                &laid[..],
                *layout,
                "{program:?}: the interface map's offsets"
            );
            for &(name, offset) in *layout {
                let value = uniforms::value(&s, name, clip)
                    .unwrap_or_else(|| panic!("{program:?}: the scene has no `{name}`"));
                let want = value_bytes(&value);
                let at = offset as usize;
                assert_eq!(
                    &buffer.bytes[at..at + want.len()],
                    &want[..],
                    "{program:?}: `{name}` at byte {offset}"
                );
            }
        }

        let mut odd = blocks.clone();
        odd[0].members[0].name = "notInTheScene".into();
        match uniforms::uniform_buffers(&s, &odd, clip) {
            Err(Error::Interface(message)) => {
                assert!(message.contains("notInTheScene"), "{message}")
            }
            other => panic!("expected an interface error, got {other:?}"),
        }
    }
}
