//! A structured mutation fuzzer for the whole pipeline: source → every target → the target's
//! independent checker.
//!
//! `cargo fuzz` needs a nightly toolchain, which this project's machines do not have, so this
//! is a coverage-less mutator that knows shader syntax: it edits tokens (delete, duplicate,
//! swap, replace with a dictionary of keywords, operators and extreme literals), statements
//! (lines deleted, duplicated, moved), nesting (statement and expression chains, brackets,
//! blocks, hundreds deep) and the preprocessor (`#define`, `#ifdef` around a line, a second
//! `#version`, `#line`). Seeds: the canonical shaders, the test shaders (`tests/hlsl/`), the
//! inputs of `tests/robustness/`, and the WGSL halfway writes for the canonical shaders.
//!
//! Each mutant is translated to every target; it must end as valid outputs (spirv-val, naga's
//! WGSL parser, glslangValidator for GLSL, glslang's HLSL front end for HLSL) or as diagnostics
//! that are not caught panics. HLSL that holds one of the idioms glslang does not read but
//! FXC and DXC take (`tools::hlsl_idiom_glslang_cannot_read`, the README's known gaps) is not
//! checked; MSL is not checked: no Metal compiler runs on Linux. A process abort fails the
//! test binary. The seed and the budget are fixed for CI
//! (`FUZZ_CASES` below); for a longer run:
//!
//! ```sh
//! HALFWAY_FUZZ_CASES=20000 HALFWAY_FUZZ_SEED=7 cargo test --release -p halfway-cli --test cli fuzz -- --nocapture
//! ```

use std::path::{Path, PathBuf};

use halfway::glslang::Isolation;
use halfway::{FrontOptions, Output, Source, Stage, Target};
use proptest::prelude::Rng;
use proptest::test_runner::{RngAlgorithm, TestRng};

use crate::tools;

/// Mutants per CI run, and the seed: a fixed budget, so that CI is deterministic.
const FUZZ_CASES: usize = 300;
const FUZZ_SEED: u64 = 0x12;

/// One seed input: its name (the extension says the language) and text, and how to read it.
struct Seed {
    name: String,
    text: String,
    stage: Option<Stage>,
    entry: Option<String>,
}

fn seeds() -> Vec<Seed> {
    let mut seeds = Vec::new();
    for shader in halfway::shaders::ALL {
        let hlsl = shader.name.ends_with(".hlsl");
        let entries: &[(&str, Stage)] = if hlsl {
            &[("VSMain", Stage::Vertex), ("PSMain", Stage::Fragment)]
        } else {
            &[("", Stage::Fragment)]
        };
        for &(entry, stage) in entries {
            seeds.push(Seed {
                name: shader.name.to_owned(),
                text: shader.text.to_owned(),
                stage: hlsl.then_some(stage),
                entry: hlsl.then(|| entry.to_owned()),
            });
        }
        if !hlsl {
            // The WGSL halfway writes: a seed for the WGSL front end.
            let parsed = halfway::parse(
                &Source::new(shader.name, shader.text),
                &FrontOptions::default(),
            )
            .unwrap();
            let wgsl = halfway::write(&parsed, Target::Wgsl).unwrap();
            seeds.push(Seed {
                name: format!("{}.wgsl", shader.name.replace('.', "_")),
                text: wgsl.as_text().unwrap().to_owned(),
                stage: None,
                entry: None,
            });
        }
    }
    for dir in ["tests/hlsl", "tests/robustness"] {
        let mut files: Vec<PathBuf> = std::fs::read_dir(crate::tools::workspace_root().join(dir))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e != "md"))
            .collect();
        files.sort();
        for path in files {
            let name = path.file_name().unwrap().to_str().unwrap().to_owned();
            let text = String::from_utf8_lossy(&std::fs::read(&path).unwrap()).into_owned();
            let (stage, entry) = match () {
                _ if name.ends_with("_vs.hlsl") => (Some(Stage::Vertex), Some("VSMain")),
                _ if name.ends_with(".hlsl") => (Some(Stage::Fragment), Some("PSMain")),
                _ => (None, None),
            };
            seeds.push(Seed {
                name,
                text,
                stage,
                entry: entry.map(str::to_owned),
            });
        }
    }
    seeds
}

/// Replacement tokens: keywords, types, operators, and literals at and past the limits.
const DICTIONARY: &[&str] = &[
    "if",
    "else",
    "for",
    "while",
    "do",
    "switch",
    "case",
    "default:",
    "break;",
    "continue;",
    "return",
    "discard;",
    "struct",
    "uniform",
    "varying",
    "attribute",
    "in",
    "out",
    "inout",
    "const",
    "precision",
    "highp",
    "float",
    "int",
    "uint",
    "bool",
    "double",
    "vec2",
    "vec4",
    "dvec4",
    "mat2",
    "mat4",
    "sampler2D",
    "f32",
    "i32",
    "u32",
    "vec4<f32>",
    "array<f32, 4>",
    "var",
    "let",
    "fn",
    "@builtin(sample_mask)",
    "@location(0)",
    "gl_FragColor",
    "gl_FragCoord",
    "gl_Position",
    "main",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    ";",
    ",",
    ".",
    "?",
    ":",
    "=",
    "+",
    "-",
    "*",
    "/",
    "%",
    "!",
    "~",
    "&",
    "|",
    "^",
    "<<",
    ">>",
    "==",
    "<",
    ">",
    "++",
    "--",
    "0",
    "1",
    "-1",
    "2147483648",
    "4294967296",
    "99999999999999999999",
    "0x",
    "1e",
    "1e99999",
    "1.0lf",
    "0.5",
    "1.0h",
    "-0.0",
    "\u{e9}",
    "$",
    "\\",
    "\"",
    "'",
    "\0",
    "#",
];

/// Text from `rng` in `0..n`.
fn below(rng: &mut TestRng, n: usize) -> usize {
    (rng.next_u64() % n.max(1) as u64) as usize
}

/// Splits `text` into tokens (identifiers and numbers, single punctuation, whitespace runs)
/// so that mutations respect token boundaries.
fn tokens(text: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut start = 0;
    let mut chars = text.char_indices().peekable();
    while let Some((i, c)) = chars.next() {
        let class = |c: char| {
            if c.is_alphanumeric() || c == '_' || c == '.' {
                0
            } else if c.is_whitespace() {
                1
            } else {
                2
            }
        };
        let k = class(c);
        let end = match chars.peek() {
            Some(&(_, next)) if k != 2 && class(next) == k => continue,
            Some(&(j, _)) => j,
            None => text.len(),
        };
        out.push(&text[start.min(i)..end]);
        start = end;
    }
    out
}

/// One structured mutation of `text`.
fn mutate(rng: &mut TestRng, text: &str) -> String {
    let toks = tokens(text);
    let lines: Vec<&str> = text.lines().collect();
    let pick = |rng: &mut TestRng, n: usize| below(rng, n);
    match below(rng, 12) {
        // Tokens.
        0 => {
            let i = pick(rng, toks.len());
            let mut t = toks.clone();
            if i < t.len() {
                t.remove(i);
            }
            t.concat()
        }
        1 => {
            let i = pick(rng, toks.len());
            let mut t = toks.clone();
            if let Some(&tok) = t.get(i) {
                t.insert(i, tok);
            }
            t.concat()
        }
        2 => {
            let i = pick(rng, toks.len().saturating_sub(1));
            let mut t = toks.clone();
            if i + 1 < t.len() {
                t.swap(i, i + 1);
            }
            t.concat()
        }
        3 | 4 => {
            let i = pick(rng, toks.len());
            let word = DICTIONARY[pick(rng, DICTIONARY.len())];
            let mut t = toks.clone();
            if i < t.len() {
                t[i] = word;
            }
            t.concat()
        }
        // Statements (lines).
        5 => {
            let mut l = lines.clone();
            if !l.is_empty() {
                l.remove(pick(rng, l.len()));
            }
            l.join("\n")
        }
        6 => {
            let mut l = lines.clone();
            if !l.is_empty() {
                let line = l[pick(rng, l.len())];
                let at = pick(rng, l.len() + 1);
                l.insert(at, line);
            }
            l.join("\n")
        }
        // Nesting: statement chains, blocks, brackets and prefix operators, up to 600 deep.
        7 | 8 => {
            let depth = 1 + pick(rng, 600);
            let wraps = [
                ("if (true) ", ""),
                ("while (false) ", ""),
                ("{", "}"),
                ("(", ")"),
                ("-", ""),
                ("!", ""),
                ("true ? ", " : 0.0"),
                ("if true { ", "}"),
            ];
            let (open, close) = wraps[pick(rng, wraps.len())];
            let i = pick(rng, toks.len());
            let mut t: Vec<String> = toks.iter().map(|s| (*s).to_owned()).collect();
            if i < t.len() {
                t[i] = format!("{}{}{}", open.repeat(depth), t[i], close.repeat(depth));
            }
            t.concat()
        }
        // The preprocessor.
        _ => {
            let directives = [
                "#define X if (true)",
                "#define main X",
                "#ifdef X",
                "#endif",
                "#version 450",
                "#version 100",
                "#line 99999",
                "#if 1",
                "#else",
                "#undef main",
                "#extension GL_EXT_foo : require",
                "#pragma optimize(off)",
            ];
            let mut l = lines.clone();
            let at = pick(rng, l.len() + 1);
            l.insert(at, directives[pick(rng, directives.len())]);
            l.join("\n")
        }
    }
}

/// What a mutant did wrong, if anything.
fn run_case(seed: &Seed, text: &str, worker: &Path) -> Result<(), String> {
    let mut options = FrontOptions::new().glslang_isolation(Isolation::Worker(worker.to_owned()));
    options.stage = seed.stage;
    options.entry = seed.entry.clone();
    let no_panic = |errors: &halfway::Diagnostics| match errors
        .0
        .iter()
        .find(|d| d.message.contains("internal error"))
    {
        Some(d) => Err(format!("caught panic: {}", d.message)),
        None => Ok(()),
    };
    let parsed = match halfway::parse(&Source::new(seed.name.as_str(), text), &options) {
        Ok(parsed) => parsed,
        Err(errors) => return no_panic(&errors),
    };
    let single = parsed
        .entry_point(parsed.stage())
        .ok()
        .map(|ep| (stage_of(ep.stage), ep.name.clone()));
    for target in Target::ALL {
        match halfway::write(&parsed, target) {
            Err(errors) => no_panic(&errors)?,
            Ok(output) => {
                let checked = std::panic::catch_unwind(|| match (&output, target, &single) {
                    (Output::SpirV(words), _, _) => tools::spirv_val(words),
                    (Output::Text(t), Target::Wgsl, _) => tools::wgsl_roundtrip(t),
                    (Output::Text(t), Target::Essl100(_), Some((stage, _))) => {
                        tools::essl100_validator(t, *stage)
                    }
                    (Output::Text(t), Target::Glsl(_), Some((stage, _))) => {
                        tools::glslang_validator(t, *stage)
                    }
                    (Output::Text(t), Target::Hlsl(_), Some((stage, entry)))
                        if tools::hlsl_idiom_glslang_cannot_read(t).is_none() =>
                    {
                        tools::hlsl_validator(t, *stage, entry)
                    }
                    _ => {}
                });
                if checked.is_err() {
                    return Err(format!("{} output rejected by its checker", target.name()));
                }
            }
        }
    }
    Ok(())
}

fn stage_of(stage: naga::ShaderStage) -> Stage {
    match stage {
        naga::ShaderStage::Vertex => Stage::Vertex,
        naga::ShaderStage::Compute => Stage::Compute,
        _ => Stage::Fragment,
    }
}

fn env_number(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn fuzz_the_pipeline_with_structured_mutations() {
    let cases = env_number("HALFWAY_FUZZ_CASES", FUZZ_CASES as u64) as usize;
    let seed_value = env_number("HALFWAY_FUZZ_SEED", FUZZ_SEED);
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed_value.to_le_bytes());
    let mut rng = TestRng::from_seed(RngAlgorithm::ChaCha, &key);
    let worker = assert_cmd::cargo::cargo_bin("halfway");
    let seeds = seeds();
    let mut findings = Vec::new();
    let mut clean = 0;
    for case in 0..cases {
        let seed = &seeds[below(&mut rng, seeds.len())];
        let mut text = seed.text.clone();
        for _ in 0..1 + below(&mut rng, 3) {
            text = mutate(&mut rng, &text);
        }
        match run_case(seed, &text, &worker) {
            Ok(()) => clean += 1,
            Err(what) => findings.push(format!(
                "case {case} (seed {}): {what}\n--- input ---\n{}",
                seed.name,
                text.chars().take(2_000).collect::<String>()
            )),
        }
    }
    println!(
        "{cases} mutants of {} seeds: {clean} without findings",
        seeds.len()
    );
    assert!(
        findings.is_empty(),
        "{} findings:\n{}",
        findings.len(),
        findings.join("\n\n")
    );
}
