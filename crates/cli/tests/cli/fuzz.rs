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
//! that are not caught panics, in either form (`tools::caught_panic`: an "internal error", or
//! a located error with the panic in a note). The run counts the mutants that reached a back
//! end and fails where too few did, or where none ran: "everything refused" must not pass
//! as "every output valid". HLSL that holds one of the idioms glslang does not read but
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
use proptest::test_runner::{RngAlgorithm, TestRng};

use crate::tools;

mod mutate;

pub(crate) use mutate::below;
use mutate::mutate;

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

/// How far a mutant got: refused with diagnostics (none a caught panic), or parsed and
/// written by at least one back end, every output accepted by its checker.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Reached {
    Refused,
    BackEnd,
}

/// A finding when `errors` holds a caught panic, in either form halfway reports one
/// (`tools::caught_panic`). None is excused: the two naga panics that once were are errors
/// with spans in the vendored naga (vendor/README.md).
pub(crate) fn no_panic(errors: &halfway::Diagnostics) -> Result<(), String> {
    match errors.0.iter().find(|d| tools::caught_panic(d)) {
        Some(d) => Err(format!(
            "caught panic: {} ({})",
            d.message,
            d.notes.join("; ")
        )),
        None => Ok(()),
    }
}

/// What a mutant did wrong, if anything, and else how far it got.
fn run_case(seed: &Seed, text: &str, worker: &Path) -> Result<Reached, String> {
    let mut options = FrontOptions::new().glslang_isolation(Isolation::Worker(worker.to_owned()));
    options.stage = seed.stage;
    options.entry = seed.entry.clone();
    let parsed = match halfway::parse(&Source::new(seed.name.as_str(), text), &options) {
        Ok(parsed) => parsed,
        Err(errors) => return no_panic(&errors).map(|()| Reached::Refused),
    };
    check_every_target(&parsed)
}

/// Writes `parsed` to every target: each output must pass its checker, and each refusal be
/// a diagnostic, not a caught panic (shared with the SPIR-V mutator, `fuzz_spirv.rs`).
pub(crate) fn check_every_target(parsed: &halfway::Parsed) -> Result<Reached, String> {
    let single = parsed
        .entry_point(parsed.stage())
        .ok()
        .map(|ep| (stage_of(ep.stage), ep.name.clone()));
    let mut reached = Reached::Refused;
    for target in Target::ALL {
        match halfway::write(parsed, target) {
            Err(errors) => no_panic(&errors)?,
            Ok(output) => {
                reached = Reached::BackEnd;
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
    Ok(reached)
}

fn stage_of(stage: naga::ShaderStage) -> Stage {
    match stage {
        naga::ShaderStage::Vertex => Stage::Vertex,
        naga::ShaderStage::Compute => Stage::Compute,
        _ => Stage::Fragment,
    }
}

pub(crate) fn env_number(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The outcome of a run of mutants.
#[derive(Debug, Default)]
struct Tally {
    cases: usize,
    /// Mutants that at least one back end wrote, every output accepted by its checker.
    reached_back_end: usize,
    /// Mutants refused with diagnostics, none of them a caught panic.
    refused: usize,
    findings: Vec<String>,
}

impl Tally {
    /// What the run proves, or why it proves nothing: a finding fails it, and so do a run
    /// of no mutants and a run in which no mutant reached a back end (then "every output
    /// valid" was never put to the test: everything was refused).
    fn verdict(&self) -> Result<(), String> {
        if !self.findings.is_empty() {
            return Err(format!(
                "{} findings:\n{}",
                self.findings.len(),
                self.findings.join("\n\n")
            ));
        }
        if self.cases == 0 {
            return Err("no mutant was run (HALFWAY_FUZZ_CASES=0): nothing was tested".into());
        }
        // On the fixed seed about 1 in 10 mutants reaches a back end (docs/figures/fuzz.md); one whose
        // mutants nearly all fail to parse checks no writer (at least 1 in 20 must).
        if self.reached_back_end * 20 < self.cases {
            return Err(format!(
                "only {} of {} mutants reached a back end: the writers and their checkers were hardly tested",
                self.reached_back_end, self.cases
            ));
        }
        Ok(())
    }
}

/// Runs `cases` mutants from the seed `seed_value`.
fn fuzz(cases: usize, seed_value: u64) -> Tally {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed_value.to_le_bytes());
    let mut rng = TestRng::from_seed(RngAlgorithm::ChaCha, &key);
    let worker = assert_cmd::cargo::cargo_bin("halfway");
    let seeds = seeds();
    let mut tally = Tally {
        cases,
        ..Tally::default()
    };
    for case in 0..cases {
        let seed = &seeds[below(&mut rng, seeds.len())];
        let mut text = seed.text.clone();
        for _ in 0..1 + below(&mut rng, 3) {
            text = mutate(&mut rng, &text);
        }
        match run_case(seed, &text, &worker) {
            Ok(Reached::BackEnd) => tally.reached_back_end += 1,
            Ok(Reached::Refused) => tally.refused += 1,
            Err(what) => tally.findings.push(format!(
                "case {case} (seed {}): {what}\n--- input ---\n{}",
                seed.name,
                text.chars().take(2_000).collect::<String>()
            )),
        }
    }
    // One line that `scripts/figures.sh` reads (jobs `fuzz`, `fuzz-long`).
    println!(
        "{cases} mutants of {} seeds, seed {seed_value:#x}: {} reached a back end with every output valid, {} refused without a caught panic, {} findings",
        seeds.len(),
        tally.reached_back_end,
        tally.refused,
        tally.findings.len()
    );
    tally
}

#[test]
fn fuzz_the_pipeline_with_structured_mutations() {
    let cases = env_number("HALFWAY_FUZZ_CASES", FUZZ_CASES as u64) as usize;
    let seed_value = env_number("HALFWAY_FUZZ_SEED", FUZZ_SEED);
    if let Err(why) = fuzz(cases, seed_value).verdict() {
        panic!("{why}");
    }
}

/// The verdict cannot pass on a run that tested nothing: no mutants, or mutants that were
/// all refused; and a caught panic, located or not, is a finding.
#[test]
fn fuzz_verdict_fails_a_run_that_proves_nothing() {
    let none = fuzz(0, FUZZ_SEED).verdict().unwrap_err();
    assert!(none.contains("HALFWAY_FUZZ_CASES=0"), "{none}");
    let all_refused = Tally {
        cases: 100,
        refused: 100,
        ..Tally::default()
    };
    let why = all_refused.verdict().unwrap_err();
    assert!(why.contains("0 of 100 mutants reached a back end"), "{why}");
    let located_panic =
        halfway::Diagnostic::error("f.frag", "naga's GLSL front end cannot read the code here")
            .with_span(0..1)
            .with_note("naga stopped with a panic: attempt to subtract with overflow");
    let why = no_panic(&located_panic.into()).unwrap_err();
    assert!(why.starts_with("caught panic: naga's GLSL"), "{why}");
    let internal = halfway::Diagnostic::error(
        "f.wgsl",
        "naga failed on this input (internal error: unreachable)",
    );
    assert!(no_panic(&internal.into()).is_err());
    let plain = halfway::Diagnostic::error("f.frag", "Unknown variable: x").with_span(0..1);
    assert_eq!(no_panic(&plain.into()), Ok(()));
}
