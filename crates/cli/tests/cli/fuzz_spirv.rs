//! The mutation fuzzer's SPIR-V half: binaries mutated word by word, through the SPIR-V front
//! end to every target. Text mutations (`fuzz.rs`) never reach the SPIR-V reader with the
//! words a compiler would not write: a flipped bit in an operand, an instruction removed or
//! repeated, an id pointing at the wrong thing. naga's SPIR-V reader "is not a validator" and
//! assumes valid input (NOTES.md), so this is where its panics and invalid outputs hide.
//!
//! Seeds: the SPIR-V halfway writes for every canonical shader (valid: spirv-val checks them
//! elsewhere) and the `.spv` inputs of `tests/robustness/`. Each mutant must end as outputs
//! that pass their checkers or as diagnostics that are not caught panics, checked exactly as
//! the text mutants are (`fuzz::check_every_target`). A mutant the front end refuses proves
//! little, so the test also asserts how many reached a back end. For a longer run:
//!
//! ```sh
//! HALFWAY_FUZZ_SPIRV_CASES=5000 HALFWAY_FUZZ_SEED=7 cargo test --release -p halfway-cli --test cli fuzz_spirv -- --nocapture
//! ```

use std::collections::HashMap;

use halfway::{FrontOptions, Source, Stage, Target};
use proptest::test_runner::{RngAlgorithm, TestRng};

use crate::fuzz::{below, check_every_target, env_number, no_panic, Reached};

/// Mutants per CI run, the seed, and the share of them (in percent) that must reach a back
/// end: under it, the mutations have drifted into inputs the front end refuses outright.
const CASES: usize = 200;
const SEED: u64 = 0x5b;
const REACHED_PERCENT: usize = 30;

/// The words after the 5-word header.
const HEADER: usize = 5;

/// One seed: a name for diagnostics, the module's words, and how to read it.
struct Seed {
    name: String,
    words: Vec<u32>,
    stage: Option<Stage>,
    entry: Option<String>,
}

fn seeds() -> Vec<Seed> {
    let mut seeds = Vec::new();
    for shader in halfway::shaders::ALL {
        let hlsl = shader.name.ends_with(".hlsl");
        let entries: &[(Option<&str>, Option<Stage>)] = if hlsl {
            &[
                (Some("VSMain"), Some(Stage::Vertex)),
                (Some("PSMain"), Some(Stage::Fragment)),
            ]
        } else {
            &[(None, None)]
        };
        for &(entry, stage) in entries {
            let mut options = FrontOptions::default();
            options.stage = stage;
            options.entry = entry.map(str::to_owned);
            let parsed = halfway::parse(&Source::new(shader.name, shader.text), &options).unwrap();
            let Ok(halfway::Output::SpirV(words)) = halfway::write(&parsed, Target::SpirV) else {
                panic!("{}: no SPIR-V", shader.name);
            };
            seeds.push(Seed {
                name: format!("{}{}.spv", shader.name, entry.unwrap_or("")),
                words,
                stage,
                entry: entry.map(str::to_owned),
            });
        }
    }
    let dir = crate::tools::workspace_root().join("tests/robustness");
    let mut stored: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "spv"))
        .collect();
    stored.sort();
    for path in stored {
        let bytes = std::fs::read(&path).unwrap();
        seeds.push(Seed {
            name: path.file_name().unwrap().to_string_lossy().into_owned(),
            words: bytes
                .chunks_exact(4)
                .map(|w| u32::from_le_bytes([w[0], w[1], w[2], w[3]]))
                .collect(),
            stage: None,
            entry: None,
        });
    }
    seeds
}

/// Where each instruction starts and how many words it has (SPIR-V 2.3: the high half of an
/// instruction's first word is its word count), up to the first malformed one.
pub(crate) fn instructions(words: &[u32]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut at = HEADER;
    while at < words.len() {
        let count = (words[at] >> 16) as usize;
        if count == 0 || at + count > words.len() {
            break;
        }
        out.push((at, count));
        at += count;
    }
    out
}

/// The opcode of the instruction that defines each result id (SPIR-V 2.4: the result id is
/// the first operand of a type declaration, the second of other instructions that have one;
/// this reads both places, which is enough to find ids of the same kind).
fn definitions(words: &[u32], all: &[(usize, usize)]) -> HashMap<u32, u32> {
    let mut out = HashMap::new();
    for &(at, count) in all {
        let opcode = words[at] & 0xffff;
        // OpTypeVoid (19) .. OpTypeForwardPointer (39) put the result first.
        let result = if (19..=39).contains(&opcode) { 1 } else { 2 };
        if count > result {
            out.entry(words[at + result]).or_insert(opcode);
        }
    }
    out
}

/// A value an operand could take that a compiler would not write: another id defined by the
/// same kind of instruction (a type for a type, a constant for a constant), or for a literal
/// a small number, a limit or a flipped bit.
fn operand(rng: &mut TestRng, old: u32, defined: &HashMap<u32, u32>) -> u32 {
    if let Some(kind) = defined.get(&old) {
        let mut same: Vec<u32> = (defined.iter())
            .filter(|(_, k)| *k == kind)
            .map(|(id, _)| *id)
            .collect();
        same.sort_unstable();
        return same[below(rng, same.len())];
    }
    match below(rng, 4) {
        0 => below(rng, 8) as u32,
        1 => [0, u32::MAX, 0x8000_0000, i32::MAX as u32][below(rng, 4)],
        2 => old.wrapping_add(1),
        _ => old ^ (1 << below(rng, 32)),
    }
}

/// One mutation of `words`: a flipped bit anywhere after the magic number, an instruction
/// removed, an instruction repeated, an instruction swapped with the next, or one operand of
/// an instruction changed (the most often, as it most often still reads).
fn mutate(rng: &mut TestRng, words: &[u32]) -> Vec<u32> {
    let mut out = words.to_vec();
    let all = instructions(words);
    if all.is_empty() {
        return out;
    }
    let pick = below(rng, all.len());
    let (at, count) = all[pick];
    match below(rng, 8) {
        0 => {
            let word = 1 + below(rng, out.len() - 1);
            out[word] ^= 1 << below(rng, 32);
        }
        1 => {
            out.drain(at..at + count);
        }
        2 => {
            let copy = words[at..at + count].to_vec();
            out.splice(at..at, copy);
        }
        3 if pick + 1 < all.len() => {
            let (next, next_count) = all[pick + 1];
            let mut swapped = words[next..next + next_count].to_vec();
            swapped.extend_from_slice(&words[at..at + count]);
            out.splice(at..next + next_count, swapped);
        }
        _ if count > 1 => {
            let word = at + 1 + below(rng, count - 1);
            out[word] = operand(rng, out[word], &definitions(words, &all));
        }
        _ => out[at] ^= 1 << below(rng, 16),
    }
    out
}

/// What a mutant did wrong, if anything, and whether it reached the back ends.
fn run_case(seed: &Seed, words: &[u32]) -> (bool, Result<(), String>) {
    let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
    let mut options = FrontOptions::default();
    options.stage = seed.stage;
    options.entry = seed.entry.clone();
    match halfway::parse(&Source::new("mutant.spv", bytes), &options) {
        Ok(parsed) => match check_every_target(&parsed) {
            Ok(reached) => (reached == Reached::BackEnd, Ok(())),
            Err(finding) => (true, Err(finding)),
        },
        Err(errors) => (false, no_panic(&errors)),
    }
}

#[test]
fn fuzz_spirv_binaries_with_word_mutations() {
    let cases = env_number("HALFWAY_FUZZ_SPIRV_CASES", CASES as u64) as usize;
    let seed_value = env_number("HALFWAY_FUZZ_SEED", SEED);
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed_value.to_le_bytes());
    let mut rng = TestRng::from_seed(RngAlgorithm::ChaCha, &key);
    // A seed the front end refuses as it is (a type too large for naga) tells nothing.
    let seeds: Vec<Seed> = seeds()
        .into_iter()
        .filter(|seed| run_case(seed, &seed.words).0)
        .collect();
    let mut findings = Vec::new();
    let mut reached = 0;
    for case in 0..cases {
        let seed = &seeds[below(&mut rng, seeds.len())];
        let mut words = seed.words.clone();
        words = mutate(&mut rng, &words);
        let (back_end, result) = run_case(seed, &words);
        reached += usize::from(back_end);
        if let Err(what) = result {
            let hex: Vec<String> = words.iter().map(|w| format!("{w:08x}")).collect();
            findings.push(format!(
                "case {case} (seed {}): {what}\n--- words ---\n{}",
                seed.name,
                hex.join(" ")
            ));
        }
    }
    // One line that `scripts/figures.sh` reads (jobs `fuzz`, `fuzz-long`).
    println!(
        "{cases} SPIR-V mutants of {} seeds, seed {seed_value:#x}: {reached} reached a back end, {} findings",
        seeds.len(),
        findings.len()
    );
    assert!(
        findings.is_empty(),
        "{} findings:\n{}",
        findings.len(),
        findings.join("\n\n")
    );
    assert!(
        reached * 100 >= cases * REACHED_PERCENT,
        "only {reached} of {cases} mutants reached a back end (at least {REACHED_PERCENT}% must)"
    );
}
