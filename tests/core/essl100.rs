//! GLSL ES 1.00 out: what ES 1.00 cannot express is a refusal located in the user's file
//! (`file:line:col` and an excerpt), never an invalid file; what it can is written in ES
//! 1.00's forms (`switch` as an `if` chain, Appendix A's `for`, uniform arrays indexed as
//! Appendix A allows).

use halfway::{EsslPrecision, FrontOptions, Output, Source, Stage, Target};

use crate::tools;

fn parse(name: &str, text: &str) -> halfway::Parsed {
    halfway::parse(&Source::new(name, text), &FrontOptions::default())
        .unwrap_or_else(|e| panic!("{}", e.render(text, false)))
}

fn essl100(name: &str, text: &str) -> Result<String, String> {
    match halfway::write(&parse(name, text), Target::Essl100(EsslPrecision::DEFAULT)) {
        Ok(Output::Text(t)) => Ok(t),
        Ok(Output::SpirV(_)) => unreachable!(),
        Err(e) => Err(e.render(text, false)),
    }
}

/// The refusal's rendering; it must start at `file:line:col` with an excerpt and say `what`.
fn refused(name: &str, text: &str, at: &str, what: &str) -> String {
    let report = essl100(name, text).expect_err("ES 1.00 cannot hold it");
    let first = report.lines().next().unwrap_or("");
    assert!(
        first.starts_with(&format!("{name}:{at}: error: GLSL ES 1.00 output: ")),
        "not at {name}:{at}:\n{report}"
    );
    assert!(report.contains(what), "no `{what}`:\n{report}");
    assert!(report.contains(" │ "), "no excerpt:\n{report}");
    report
}

const DATA_LOOP: &str = "precision highp float;
uniform int count;
void main() {
    float s = 0.0;
    for (int i = 0; i < count; i++) {
        s += 0.125;
    }
    gl_FragColor = vec4(s);
}
";

#[test]
fn a_data_dependent_loop_is_refused_at_the_loop() {
    refused("loop.frag", DATA_LOOP, "5:5", "depends on data");
}

#[test]
fn a_loop_that_writes_its_index_is_refused() {
    let text = DATA_LOOP
        .replace("i < count", "i < 8")
        .replace("s += 0.125;", "s += 0.125;\n        i += count;");
    refused("index.frag", &text, "5:5", "Appendix A's `for`");
}

#[test]
fn a_constant_loop_is_appendix_a_for() {
    let text = essl100("loop.frag", &DATA_LOOP.replace("i < count", "i < 8")).unwrap();
    assert!(text.contains("for (int i = 0; i < 8; i++) {"), "{text}");
    tools::essl100_validator(&text, Stage::Fragment);
}

#[test]
fn unsigned_integers_are_refused_where_used() {
    let wgsl = "@fragment fn main(@location(0) p: vec2<f32>) -> @location(0) vec4<f32> {\n    let cell = u32(p.x * 8.0);\n    return vec4<f32>(f32(cell) / 8.0);\n}\n";
    refused("cell.wgsl", wgsl, "2:16", "unsigned integers");
}

#[test]
fn bit_operations_are_refused_where_used() {
    let wgsl = "@fragment fn main(@location(0) p: vec2<f32>) -> @location(0) vec4<f32> {\n    let cell = i32(p.x * 8.0);\n    let odd = cell & 1;\n    return vec4<f32>(f32(odd));\n}\n";
    refused("bits.wgsl", wgsl, "3:15", "no bit operations");
}

#[test]
fn a_texture_form_es_100_lacks_is_refused() {
    let wgsl = "@group(0) @binding(0) var t: texture_2d<f32>;\n@group(0) @binding(1) var s: sampler;\n@fragment fn main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {\n    return textureSampleLevel(t, s, uv, 2.0);\n}\n";
    refused(
        "lod.wgsl",
        wgsl,
        "4:12",
        "explicit level in a fragment shader",
    );
}

const PALETTE: &str = "precision highp float;
uniform vec4 palette[4];
uniform int which;
void main() {
    gl_FragColor = palette[which];
}
";

#[test]
fn a_dynamic_index_into_a_uniform_array_is_refused_in_the_fragment_stage() {
    refused(
        "palette.frag",
        PALETTE,
        "5:27",
        "uniform array in a fragment shader",
    );
}

#[test]
fn a_dynamic_index_into_a_uniform_array_is_written_in_the_vertex_stage() {
    let vert = "attribute vec4 position;\nuniform vec4 offsets[4];\nuniform int which;\nvoid main() {\n    gl_Position = position + offsets[which];\n}\n";
    let text = essl100("palette.vert", vert).unwrap();
    assert!(text.contains("offsets[_e"), "{text}");
    tools::essl100_validator(&text, Stage::Vertex);
}

#[test]
fn a_loop_index_may_index_a_uniform_array_in_the_fragment_stage() {
    let text = PALETTE.replace(
        "gl_FragColor = palette[which];",
        "vec4 sum = vec4(0.0);\n    for (int i = 0; i < 4; i++) {\n        sum += palette[i];\n    }\n    gl_FragColor = sum;",
    );
    let out = essl100("sum.frag", &text).unwrap();
    assert!(out.contains("palette[i]"), "{out}");
    tools::essl100_validator(&out, Stage::Fragment);
}

#[test]
fn more_uniform_vectors_than_es_100_guarantees_are_refused_with_the_count() {
    let text = "precision highp float;\nuniform vec4 a[12];\nuniform vec4 b[5];\nvoid main() {\n    gl_FragColor = a[0] + b[4];\n}\n";
    refused(
        "wide.frag",
        text,
        "5:28",
        "the uniforms take 17 vectors, and ES 1.00 guarantees 16",
    );
    // 16 fit.
    let fits = text
        .replace("vec4 b[5]", "vec4 b[4]")
        .replace("+ b[4]", "+ b[3]");
    essl100("fits.frag", &fits).unwrap();
}

#[test]
fn more_varying_vectors_than_es_100_guarantees_are_refused_with_the_count() {
    let names: Vec<String> = (0..9).map(|i| format!("v{i}")).collect();
    let mut vert = String::from("attribute vec4 position;\n");
    for n in &names {
        vert.push_str(&format!("varying vec4 {n};\n"));
    }
    vert.push_str("void main() {\n");
    for n in &names {
        vert.push_str(&format!("    {n} = position;\n"));
    }
    vert.push_str("    gl_Position = position;\n}\n");
    // At the ninth, the one past the guarantee.
    refused(
        "many.vert",
        &vert,
        "10:14",
        "the varyings take 9 vectors, and ES 1.00 guarantees 8",
    );
}

#[test]
fn a_switch_becomes_an_if_chain() {
    let wgsl = "@fragment fn main(@location(0) @interpolate(flat) k: i32) -> @location(0) vec4<f32> {\n    var c = 0.0;\n    switch k {\n        case 1, 2: { c = 0.5; }\n        case 3: { c = 0.75; }\n        default: { c = 1.0; }\n    }\n    return vec4<f32>(c);\n}\n";
    // A flat integer input has no ES 1.00 varying: the refusal says so.
    refused(
        "flat.wgsl",
        wgsl,
        "1:51",
        "float scalars, vectors and matrices",
    );
    let wgsl = wgsl
        .replace(
            "@location(0) @interpolate(flat) k: i32",
            "@location(0) p: vec2<f32>",
        )
        .replace("switch k {", "switch i32(p.x * 4.0) {");
    let text = essl100("switch.wgsl", &wgsl).unwrap();
    assert!(!text.contains("switch"), "{text}");
    assert!(
        text.contains(" == 1 || ") && text.contains("} else {"),
        "{text}"
    );
    tools::essl100_validator(&text, Stage::Fragment);
}

/// highp by default in both stages (what the other targets compute); the source's own
/// `precision mediump float;` back where the user asks for it, and highp where the source
/// gave none.
#[test]
fn the_source_s_float_precision_comes_back_when_asked() {
    let write = |name: &str, precision| {
        let canonical = halfway::shaders::find(name).unwrap();
        let parsed = parse(name, canonical.text);
        match halfway::write(&parsed, Target::Essl100(precision)).unwrap() {
            Output::Text(t) => t,
            Output::SpirV(_) => unreachable!(),
        }
    };
    let frag = write("blinn_phong.frag", EsslPrecision::DEFAULT);
    assert!(frag.contains("precision highp float;"), "{frag}");
    let as_written = write("blinn_phong.frag", EsslPrecision::AsWritten);
    assert!(
        as_written.contains("precision mediump float;"),
        "{as_written}"
    );
    tools::essl100_validator(&as_written, Stage::Fragment);
    let vert = write("blinn_phong.vert", EsslPrecision::AsWritten);
    assert!(vert.contains("precision highp float;"), "{vert}");
}

#[test]
fn gl_frag_coord_is_refused_at_the_users_read_of_it() {
    // The module's fragment position runs down from the top, ES 1.00's up from the bottom:
    // refused where the user's shader reads it (the entry point's argument, which the
    // lowering made, has no place in the file).
    let text = "precision mediump float;\nuniform vec2 u_resolution;\nvoid main() {\n    vec2 st = gl_FragCoord.xy / u_resolution;\n    gl_FragColor = vec4(st, 0.0, 1.0);\n}\n";
    refused("coord.frag", text, "4:15", "`gl_FragCoord`");
}
