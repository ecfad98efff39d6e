//! Draw descriptions that would make a driver read past what they hand over are refused
//! with an error before any driver call: a texture whose levels do not hold what its size
//! says, a Vulkan vertex stream shorter than the vertices a draw fetches, a GL index past
//! the vertices fed. (The runners promise their SAFETY comments on these checks.)

use halfway::Via;
use halfway_run::feed::Feed;
use halfway_run::gl::{self, Api, GlContext, GlDraw, GlShader};
use halfway_run::scene::Program;
use halfway_run::texture::{Texture, TextureKind};
use halfway_run::uniforms::{Value, VertexStream};
use halfway_run::vulkan::draw::{self, Draw, Format, Shader, Topology};
use halfway_run::vulkan::Gpu;
use halfway_run::{CompiledProgram, Error};

#[test]
fn a_texture_must_hold_what_its_size_says() {
    for kind in [TextureKind::TwoD, TextureKind::Cube] {
        let good = Texture::generated(kind, "t");
        assert_eq!(good.check(), Ok(()));

        let mut short = good.clone();
        short.levels[2][0].pop();
        let why = short.check().unwrap_err();
        assert!(why.contains("level 2"), "{why}");

        let mut faceless = good.clone();
        faceless.levels[0].pop();
        assert!(faceless.check().is_err());

        let mut deep = good.clone();
        deep.levels.push(vec![vec![0; 4]; kind.faces() as usize]);
        let why = deep.check().unwrap_err();
        assert!(why.contains("mip levels"), "{why}");

        let empty = Texture {
            levels: Vec::new(),
            ..good
        };
        assert!(empty.check().is_err());
    }
}

/// The canonical vertex shader's SPIR-V, with a position stream of `floats` numbers.
fn vulkan_draw(floats: usize, vertex_count: u32, indices: Option<&[u32]>) -> Result<(), Error> {
    let program = CompiledProgram::canonical(Program::BlinnPhong, Via::Naga).unwrap();
    let streams = [VertexStream {
        location: 0,
        components: 3,
        data: vec![0.0; floats],
    }];
    let d = Draw {
        vertex: Shader::from(&program.vertex),
        fragment: Shader::from(&program.fragment),
        streams: &streams,
        vertex_count,
        indices,
        topology: Topology::Triangles,
        uniforms: &[],
        textures: &[],
        width: 4,
        height: 4,
        targets: &[(Format::Rgba8Unorm, [0.0; 4])],
        depth: false,
    };
    let mut gpu = Gpu::shared().unwrap_or_else(|e| panic!("cannot open the Vulkan device: {e}"));
    draw::draw(&mut gpu, &d).map(|_| ())
}

#[test]
fn a_vulkan_stream_shorter_than_the_draw_is_refused() {
    match vulkan_draw(6, 3, None) {
        Err(Error::Interface(why)) => assert!(why.contains("holds 6 floats"), "{why}"),
        other => panic!("expected a refusal, got {other:?}"),
    }
    match vulkan_draw(9, 3, Some(&[0, 1, 3])) {
        Err(Error::Interface(why)) => assert!(why.contains("reads 4 vertices"), "{why}"),
        other => panic!("expected a refusal, got {other:?}"),
    }
}

/// A feed that nothing may ask: the refusal comes before the program is built.
struct Unasked;

impl Feed for Unasked {
    fn attribute(&self, name: &str, _: &str) -> Result<Vec<f32>, Error> {
        panic!("attribute `{name}` asked for")
    }
    fn uniform(&self, name: &str, _: &str) -> Result<Option<Value>, Error> {
        panic!("uniform `{name}` asked for")
    }
    fn texture(&self, name: &str, _: TextureKind) -> Texture {
        panic!("texture `{name}` asked for")
    }
}

#[test]
fn a_gl_index_past_the_vertices_is_refused() {
    let ctx = GlContext::new(Api::Gles2).unwrap_or_else(|e| panic!("{e}"));
    let d = GlDraw {
        vertex: GlShader {
            file: "t.vert",
            text: "attribute vec3 position;\nvoid main() { gl_Position = vec4(position, 1.0); }\n",
        },
        fragment: GlShader {
            file: "t.frag",
            text: "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n",
        },
        feed: &Unasked,
        strip_block_instance: false,
        vertex_count: 3,
        indices: Some(&[0, 1, 3]),
        topology: Topology::Triangles,
        width: 4,
        height: 4,
        targets: &[(Format::Rgba8Unorm, [0.0; 4])],
        depth: false,
    };
    match gl::draw(&ctx, &d) {
        Err(Error::Interface(why)) => assert!(why.contains("index 3"), "{why}"),
        other => panic!("expected a refusal, got {other:?}"),
    }
}
