//! HLSL through halfway against the baseline `glslangValidator -Od` + naga, on the shaders of
//! `tests/hlsl/` (HLSL features one by one) and `tests/hlsl/legalise/` (what needs glslang's
//! legalisation: opaque values in functions, structs and locals; a loop that returns; a
//! multidimensional constant table; 1D and arrayed textures). Every output halfway writes
//! with success is checked by an independent reader: spirv-val, naga's WGSL front end,
//! glslangValidator for GLSL, glslang's HLSL front end for HLSL; MSL must hold no placeholder
//! binding (no Metal compiler runs on Linux).

use std::path::PathBuf;

use halfway::{FrontOptions, InputLanguage, Output, Source, Stage, Target};
use halfway::{GlslVersion, MslVersion, ShaderModel};

use crate::tools;

/// `(path, stage, entry)` of every corpus shader: `*_vs.hlsl` is `VSMain`, `*_ps.hlsl` `PSMain`.
fn corpus() -> Vec<(String, Stage, &'static str)> {
    let mut paths: Vec<PathBuf> = ["tests/hlsl", "tests/hlsl/legalise"]
        .iter()
        .flat_map(|dir| std::fs::read_dir(dir).unwrap())
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "hlsl"))
        .collect();
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let name = p.to_str().unwrap().to_owned();
            if name.ends_with("_vs.hlsl") {
                (name, Stage::Vertex, "VSMain")
            } else {
                assert!(name.ends_with("_ps.hlsl"), "{name}: name it *_vs or *_ps");
                (name, Stage::Fragment, "PSMain")
            }
        })
        .collect()
}

fn options(stage: Stage, entry: &str) -> FrontOptions {
    FrontOptions::new().stage(stage).entry(entry)
}

/// Checks one output with its independent reader; panics with the reader's report.
fn check(name: &str, target: Target, output: &Output, stage: Stage, entry: &str) {
    match (target, output) {
        (Target::SpirV, Output::SpirV(words)) => tools::spirv_val(words),
        (Target::Wgsl, Output::Text(text)) => tools::wgsl_roundtrip(text),
        (Target::Glsl(_), Output::Text(text)) => {
            tools::glslang_validator_accepts(text, stage).unwrap_or_else(|r| panic!("{name}: {r}"))
        }
        (Target::Msl(_), Output::Text(text)) => tools::assert_no_placeholder_bindings(name, text),
        (Target::Hlsl(_), Output::Text(text)) => {
            tools::assert_no_placeholder_bindings(name, text);
            let dir = tempfile::tempdir().unwrap();
            let out = dir.path().join("out.hlsl");
            std::fs::write(&out, text).unwrap();
            let read = tools::glslang_validator_hlsl(out.to_str().unwrap(), stage, entry, true);
            // The known idioms (README) are checked to still fail, so that the list stays true.
            if let Some(idiom) = tools::hlsl_idiom_glslang_cannot_read(text) {
                assert!(
                    read.is_err(),
                    "{name}: glslang reads {idiom} now; update the README and the list"
                );
            } else {
                read.unwrap_or_else(|r| {
                    panic!("{name}: glslang rejects the HLSL output: {r}\n{text}")
                });
            }
        }
        _ => panic!("{name}: {target:?} wrote the wrong kind of output"),
    }
}

#[test]
fn every_hlsl_output_halfway_writes_is_valid_and_legalisation_makes_the_difference() {
    let targets = [
        Target::SpirV,
        Target::Wgsl,
        Target::Msl(MslVersion::DEFAULT),
        Target::Glsl(GlslVersion::Desktop450),
        Target::Hlsl(ShaderModel::DEFAULT),
    ];
    let mut baseline_wgsl = Vec::new();
    let mut halfway_wgsl = Vec::new();
    let corpus = corpus();
    for (path, stage, entry) in &corpus {
        let source = Source::new(path.as_str(), std::fs::read(path).unwrap());
        let parsed = halfway::parse(&source, &options(*stage, entry))
            .unwrap_or_else(|d| panic!("{path}: {d}"));
        for target in targets {
            match halfway::write(&parsed, target) {
                Ok(output) => {
                    check(path, target, &output, *stage, entry);
                    if target == Target::Wgsl {
                        halfway_wgsl.push(path.clone());
                    }
                }
                // A refusal is allowed (a construct the target lacks); a crash or a file
                // nobody can read is not.
                Err(d) => assert!(
                    !d.to_string().contains("internal error"),
                    "{path} {target:?}: {d}"
                ),
            }
        }
        // The baseline: glslang without legalisation, then naga on its SPIR-V.
        let spv = tools::glslang_validator_hlsl(path, *stage, entry, false)
            .unwrap_or_else(|r| panic!("{path}: glslangValidator -Od: {r}"));
        let from_spv = halfway::parse(
            &Source::new("baseline.spv", spv),
            &FrontOptions::new()
                .language(InputLanguage::SpirV)
                .stage(*stage),
        );
        if let Ok(wgsl) = from_spv.map(|p| halfway::write(&p, Target::Wgsl)) {
            if wgsl.is_ok() {
                baseline_wgsl.push(path.clone());
            }
        }
    }
    eprintln!(
        "valid WGSL: halfway {}/{}, glslangValidator -Od + naga {}/{}",
        halfway_wgsl.len(),
        corpus.len(),
        baseline_wgsl.len(),
        corpus.len()
    );
    // What the README's table says: every shader but the one WGSL cannot express (1D depth
    // and 1D-array storage textures) gives valid WGSL; without legalisation four more fail.
    let unwritable = ["tests/hlsl/legalise/texture_1d_ps.hlsl"];
    let expected: Vec<&String> = corpus
        .iter()
        .map(|(p, _, _)| p)
        .filter(|p| !unwritable.contains(&p.as_str()))
        .collect();
    assert_eq!(halfway_wgsl.iter().collect::<Vec<_>>(), expected);
    for needs_legalising in [
        "do_loop_return_ps",
        "opaque_local_ps",
        "opaque_params_ps",
        "opaque_struct_ps",
    ] {
        let path = format!("tests/hlsl/legalise/{needs_legalising}.hlsl");
        assert!(
            !baseline_wgsl.contains(&path),
            "{path} translates without legalisation: it tests nothing"
        );
        assert!(halfway_wgsl.contains(&path), "{path}");
    }
}

#[test]
fn hlsl_in_a_frag_file_is_read_with_lang_hlsl() {
    let text = std::fs::read("tests/hlsl/texture_ps.hlsl").unwrap();
    let source = Source::new("texture.frag", text);
    // By its extension a `.frag` is GLSL, and glslang's GLSL reading fails.
    assert!(halfway::parse(&source, &options(Stage::Fragment, "PSMain")).is_err());
    let parsed = halfway::parse(
        &source,
        &options(Stage::Fragment, "PSMain").language(InputLanguage::Hlsl),
    )
    .unwrap_or_else(|d| panic!("{d}"));
    assert_eq!(parsed.language(), halfway::Language::Hlsl);
    assert_eq!(parsed.entry(), Some("PSMain"));
}

#[test]
fn a_texture_wgsl_lacks_is_refused_by_name() {
    let path = "tests/hlsl/legalise/texture_1d_ps.hlsl";
    let source = Source::new(path, std::fs::read(path).unwrap());
    let parsed = halfway::parse(&source, &options(Stage::Fragment, "PSMain")).unwrap();
    let error = halfway::write(&parsed, Target::Wgsl).unwrap_err();
    let text = error.to_string();
    assert!(
        text.contains("1D depth texture") && text.contains("`shadow`"),
        "{text}"
    );
    // Declarations read from SPIR-V have no line; the first use of the texture has one.
    let source = std::fs::read_to_string(path).unwrap();
    assert_eq!(error.0[0].line_col(&source), Some((11, 5)), "{text}");
}

/// naga's HLSL writer indexes a `RWTexture1DArray` store with `int3(x, layer)`, two values for
/// three components, which glslang (and any HLSL compiler) rejects, and its GLSL writer gives
/// `sampler1DShadow` a `vec2`: each refused at its statement for that target only.
#[test]
fn what_naga_writes_wrongly_for_1d_textures_is_refused_where_it_is_wrong() {
    let path = "tests/hlsl/legalise/texture_1d_ps.hlsl";
    let source = Source::new(path, std::fs::read(path).unwrap());
    let parsed = halfway::parse(&source, &options(Stage::Fragment, "PSMain")).unwrap();
    let error = halfway::write(&parsed, Target::Hlsl(ShaderModel::DEFAULT)).unwrap_err();
    let text = std::fs::read_to_string(path).unwrap();
    assert!(
        error.first_message().contains("`RWTexture1DArray`"),
        "{error}"
    );
    assert_eq!(error.0[0].line_col(&text), Some((13, 5)), "{error}");
    // The same file's 1D depth comparison: naga's GLSL passes a `vec2` to `sampler1DShadow`.
    let glsl = halfway::write(&parsed, Target::Glsl(GlslVersion::Desktop450)).unwrap_err();
    assert_eq!(
        glsl.first_message(),
        "GLSL output cannot hold a depth comparison on a 1D texture yet"
    );
    assert_eq!(glsl.0[0].line_col(&text), Some((11, 5)), "{glsl}");
    let output = halfway::write(&parsed, Target::SpirV).unwrap();
    check(path, Target::SpirV, &output, Stage::Fragment, "PSMain");
}

/// GL has a unit space per resource class, as D3D has a register file per class: in GLSL
/// output of HLSL, `register(tN)` is texture unit N and `register(uN)` image unit N (not
/// the Vulkan bindings 32 + N and 160 + N, past GL's limits), and glslangValidator takes it.
#[test]
fn hlsl_registers_become_gl_units_of_their_class() {
    let hlsl = "Texture2D ramp : register(t3);\n\
                SamplerState smp : register(s0);\n\
                RWTexture2D<float4> history : register(u1);\n\
                float4 PSMain(float4 pos : SV_Position) : SV_Target\n\
                {\n\
                \x20   float4 c = ramp.Sample(smp, pos.xy);\n\
                \x20   history[uint2(pos.xy)] = c;\n\
                \x20   return c;\n\
                }\n";
    let source = Source::new("units.hlsl", hlsl.as_bytes().to_vec());
    let parsed = halfway::parse(
        &source,
        &options(Stage::Fragment, "PSMain").language(InputLanguage::Hlsl),
    )
    .unwrap_or_else(|d| panic!("{d}"));
    let Output::Text(glsl) =
        halfway::write(&parsed, Target::Glsl(GlslVersion::Desktop450)).unwrap()
    else {
        panic!("GLSL as binary");
    };
    let binding_of = |kind: &str| {
        glsl.lines()
            .find(|l| l.contains(kind))
            .and_then(|l| l.split("binding = ").nth(1))
            .and_then(|rest| rest.split([',', ')']).next())
            .unwrap_or_else(|| panic!("no {kind} binding in\n{glsl}"))
            .to_owned()
    };
    assert_eq!(binding_of("uniform sampler2D"), "3", "{glsl}");
    assert_eq!(binding_of("uniform image2D"), "1", "{glsl}");
    tools::glslang_validator_accepts(&glsl, Stage::Fragment).unwrap_or_else(|r| panic!("{r}"));
}

/// glslang puts the counter of every append and consume buffer on set 0, binding 0: with two
/// such buffers and a `b0` cbuffer that is three resources on one binding, which naga rejects.
/// halfway gives each counter a binding of its own in its buffer's set (after every other
/// resource of that set); the WGSL and SPIR-V outputs are written and valid, and every other
/// target either refuses or writes a file its reader accepts.
#[test]
fn append_and_consume_counters_get_bindings_of_their_own() {
    let text = "
cbuffer Frame : register(b0) { float4 tint; };
struct Particle { float4 colour; };
AppendStructuredBuffer<Particle> emitted : register(u1);
ConsumeStructuredBuffer<Particle> queued : register(u2, space1);
float4 PSMain(float4 pos : SV_Position) : SV_Target
{
    Particle p = queued.Consume();
    p.colour *= tint;
    emitted.Append(p);
    return p.colour;
}
";
    let (stage, entry) = (Stage::Fragment, "PSMain");
    let parsed = halfway::parse(
        &Source::new("counters_ps.hlsl", text.as_bytes().to_vec()),
        &options(stage, entry).language(InputLanguage::Hlsl),
    )
    .unwrap_or_else(|d| panic!("{d}"));
    for target in [
        Target::Msl(MslVersion::DEFAULT),
        Target::Glsl(GlslVersion::Desktop450),
        Target::Hlsl(ShaderModel::DEFAULT),
    ] {
        match halfway::write(&parsed, target) {
            Ok(output) => check("counters_ps", target, &output, stage, entry),
            Err(d) => assert!(!d.to_string().contains("internal error"), "{target:?}: {d}"),
        }
    }
    let spirv = halfway::write(&parsed, Target::SpirV).unwrap_or_else(|d| panic!("{d}"));
    check("counters_ps", Target::SpirV, &spirv, stage, entry);
    let wgsl = halfway::write(&parsed, Target::Wgsl).unwrap_or_else(|d| panic!("{d}"));
    check("counters_ps", Target::Wgsl, &wgsl, stage, entry);

    let Output::Text(wgsl) = wgsl else {
        panic!("WGSL is text")
    };
    let module = naga::front::wgsl::parse_str(&wgsl).unwrap();
    // naga's namer may suffix the names (`queued_1`: a struct is called `queued` too).
    let binding = |name: &str, counter: bool| {
        let (_, var) = module
            .global_variables
            .iter()
            .find(|(_, v)| {
                v.name
                    .as_deref()
                    .is_some_and(|n| n.starts_with(name) && n.contains("_count") == counter)
            })
            .unwrap_or_else(|| panic!("no global {name} (counter {counter}) in\n{wgsl}"));
        let b = var.binding.as_ref().unwrap();
        (b.group, b.binding)
    };
    let all: Vec<(u32, u32)> = [
        ("frame", false),
        ("emitted", false),
        ("emitted", true),
        ("queued", false),
        ("queued", true),
    ]
    .into_iter()
    .map(|(name, counter)| binding(name, counter))
    .collect();
    let mut distinct = all.clone();
    distinct.sort();
    distinct.dedup();
    assert_eq!(
        distinct.len(),
        all.len(),
        "shared bindings {all:?} in\n{wgsl}"
    );
    assert_eq!(binding("emitted", true).0, binding("emitted", false).0);
    assert_eq!(binding("queued", true).0, 1, "{wgsl}");
}

/// glslang's I/O mapper fails without a message when the HLSL entry point is overloaded (it
/// cannot tell which definition the stage starts in); halfway names the cause and points at
/// the second definition; a call of the overload, or another function, does not count as one.
#[test]
fn an_overloaded_entry_point_is_a_located_error() {
    let text = "float2 helper(float2 a) { return a; }
float2 VSMain(float2 a) { return helper(a); }
float4 VSMain(float4 p : POSITION) : SV_Position { return p * VSMain(p.xy).x; }
";
    let error = halfway::parse(
        &Source::new("overloaded_vs.hlsl", text.as_bytes().to_vec()),
        &options(Stage::Vertex, "VSMain").language(InputLanguage::Hlsl),
    )
    .expect_err("an overloaded entry point must be refused");
    let report = error.to_string();
    assert!(
        report.contains("overloaded_vs.hlsl:3:8")
            && report.contains("the entry point `VSMain` is overloaded (2 definitions)"),
        "{report}"
    );
    // The same shader with one `VSMain` translates: the overload was the cause.
    let single = text
        .replace("float2 VSMain(", "float2 other(")
        .replace("VSMain(p.xy)", "other(p.xy)");
    halfway::parse(
        &Source::new("single_vs.hlsl", single.into_bytes()),
        &options(Stage::Vertex, "VSMain").language(InputLanguage::Hlsl),
    )
    .unwrap_or_else(|d| panic!("{d}"));
}

/// The register rule (`interface::hlsl_bindings`): `tN` → 32 + N, `uN` → 160 + N, for buffers
/// too. glslang shifts every structured buffer by one SSBO base, so `register(t1)` and
/// `register(u1)` met on one binding and naga refused the module; the writable one is moved
/// to the `u` range.
#[test]
fn t_and_u_buffers_of_one_register_number_get_the_rule_s_bindings() {
    let text = "
StructuredBuffer<float4> inputs : register(t1);
RWStructuredBuffer<float4> outputs : register(u1);
RWByteAddressBuffer raw : register(u2);
float4 PSMain(float4 pos : SV_Position) : SV_Target
{
    outputs[0] = inputs[0];
    raw.Store(0, 7u);
    return inputs[1];
}
";
    let (stage, entry) = (Stage::Fragment, "PSMain");
    let parsed = halfway::parse(
        &Source::new("buffers_ps.hlsl", text.as_bytes().to_vec()),
        &options(stage, entry).language(InputLanguage::Hlsl),
    )
    .unwrap_or_else(|d| panic!("{d}"));
    let mut bindings: Vec<(String, u32)> = parsed
        .module()
        .global_variables
        .iter()
        .filter_map(|(_, v)| Some((v.name.clone()?, v.binding.as_ref()?.binding)))
        .collect();
    bindings.sort();
    assert_eq!(
        bindings,
        [
            ("inputs".to_owned(), 32 + 1),
            ("outputs".to_owned(), 160 + 1),
            ("raw".to_owned(), 160 + 2)
        ]
    );
    for target in [Target::SpirV, Target::Wgsl] {
        let output = halfway::write(&parsed, target).unwrap_or_else(|d| panic!("{d}"));
        check("buffers_ps", target, &output, stage, entry);
    }
}

/// HLSL to HLSL keeps every register: the class offsets halfway gives the Vulkan bindings
/// (`t` at 32 + N, `u` at 160 + N) come off again, for textures, buffers and UAVs alike, and
/// glslang reads the result.
#[test]
fn hlsl_registers_survive_a_round_trip_to_hlsl() {
    let hlsl = "Texture2D ramp : register(t3);\n\
                SamplerState smp : register(s0);\n\
                RWTexture2D<float4> history : register(u1);\n\
                StructuredBuffer<float4> sb : register(t1);\n\
                RWStructuredBuffer<float4> rb : register(u2);\n\
                cbuffer P : register(b1) { float4 k; };\n\
                float4 PSMain(float4 pos : SV_Position) : SV_Target\n\
                {\n\
                \x20   float4 c = ramp.Sample(smp, pos.xy) + sb[0] + k;\n\
                \x20   history[uint2(pos.xy)] = c;\n\
                \x20   rb[1] = c;\n\
                \x20   return c;\n\
                }\n";
    let source = Source::new("registers.hlsl", hlsl.as_bytes().to_vec());
    let parsed = halfway::parse(
        &source,
        &options(Stage::Fragment, "PSMain").language(InputLanguage::Hlsl),
    )
    .unwrap_or_else(|d| panic!("{d}"));
    let Output::Text(out) = halfway::write(&parsed, Target::Hlsl(ShaderModel::DEFAULT)).unwrap()
    else {
        panic!("HLSL as binary");
    };
    let register_of = |name: &str| {
        out.lines()
            .find(|l| l.contains(&format!(" {name}")) && l.contains("register("))
            .and_then(|l| l.split("register(").nth(1))
            .and_then(|rest| rest.split([')', ',']).next())
            .unwrap_or_else(|| panic!("no register for {name} in\n{out}"))
            .to_owned()
    };
    assert_eq!(register_of("ramp"), "t3", "{out}");
    assert_eq!(register_of("history"), "u1", "{out}");
    assert_eq!(register_of("sb_1"), "t1", "{out}");
    assert_eq!(register_of("rb_1"), "u2", "{out}");
    assert_eq!(register_of("p"), "b1", "{out}");
    check(
        "registers.hlsl",
        Target::Hlsl(ShaderModel::DEFAULT),
        &Output::Text(out.clone()),
        Stage::Fragment,
        "PSMain",
    );
}
