"""The timing figures (written, never checked: a time moves between runs) and the corpus
figures (the corpora live outside the repository, at one stated place each)."""

import difflib
import os
import re
import shutil
import subprocess
import sys
import tempfile

import figures_quick as quick

from figures_common import (
    EXACT,
    ESSL_CORPUS,
    FIGURES,
    HALFWAY,
    HLSL_CORPUS,
    ROOT,
    TIMING,
    Failure,
    device,
    halfway,
    halfway_json,
    run,
    table,
)

def bench_tables(markdown, stem, title, commands):
    """One figure per size of a bench.md: its table and its recommendations."""
    figures = {}
    for m in re.finditer(r"^### (\d+)×\d+\n\n(.*?)(?=^### |\Z)", markdown, re.S | re.M):
        figures[f"{stem}-{m.group(1)}"] = (
            f"{title}, {m.group(1)}×{m.group(1)}",
            commands,
            device(),
            TIMING + "; the error columns are deterministic",
            m.group(2).strip(),
        )
    if not figures:
        raise Failure("bench.md has no table")
    return figures


def bench(out):
    work = tempfile.mkdtemp()
    args = f"bench --frames 40 --out {work}"
    halfway(args)
    with open(os.path.join(work, "bench.md")) as f:
        md = f.read()
    shutil.copy(os.path.join(work, "bench.png"), os.path.join(out, "bench.png"))
    shutil.rmtree(work)
    return bench_tables(md, "bench", "Run time against error, every variant", ["halfway bench --frames 40 --out DIR"])


AXES = "canonical,mediump,f16,specialized,squaring,squaring+specialized,squaring+gamma_sqrt,squaring+gamma_sqrt+specialized,gouraud+squaring+gamma_sqrt+specialized"


def bench_axes(out):
    work = tempfile.mkdtemp()
    halfway(f"bench --variants {AXES} --sizes 1024 --frames 40 --out {work}")
    with open(os.path.join(work, "bench.md")) as f:
        md = f.read()
    shutil.copy(os.path.join(work, "bench.png"), os.path.join(out, "bench-axes.png"))
    shutil.rmtree(work)
    return bench_tables(
        md,
        "bench-axes",
        "The precision and specialisation axes",
        [f"halfway bench --variants {AXES} --sizes 1024 --frames 40 --out DIR"],
    )


def cost(program):
    extra = " --program hlsl" if program == "hlsl" else ""
    command = f"cargo run -q --example stability_cost --{extra} --rounds 300 --size 1024"
    output = run(command).strip()
    return {
        f"stability-cost{'-hlsl' if program == 'hlsl' else ''}": (
            f"What the stable variants cost ({program}), median paired GPU-time ratios",
            [command],
            device(),
            TIMING + "; the instruction counts are deterministic",
            output,
        )
    }


def specialize_gpu():
    command = "cargo run -q --example specialize_savings -- tests/scenes/*.toml"
    out = run(command)
    gpu = out[out.index("| scene | GPU ms generic"):].strip()
    return {
        "specialize-gpu": (
            "What specialisation saves in GPU time: every scene of tests/scenes/, 1024×1024",
            [command],
            device(),
            TIMING,
            gpu,
        )
    }


def bench_cli():
    command = "scripts/bench-cli.sh 200"
    output = run(command).strip()
    return {
        "bench-cli": (
            "Whole-process translation speed: halfway, naga's CLI, glslang + spirv-cross",
            [command],
            device(),
            TIMING,
            "```text\n" + output + "\n```",
        )
    }


def corpus_files(directory, patterns):
    """The corpus's files (relative paths) and their SHA-256, sorted: what it is, pinned."""
    files = []
    for base, _, names in os.walk(directory):
        for n in names:
            if any(n.endswith(p) for p in patterns):
                files.append(os.path.relpath(os.path.join(base, n), directory))
    return sorted(files)


def pin_corpus(name, directory, patterns):
    """Checks the corpus at `directory` against docs/figures/corpus/NAME.sha256, or pins it
    there where no list was recorded yet. A missing corpus or one without files fails."""
    if not os.path.isdir(directory):
        raise Failure(
            f"the {name} corpus is not at {directory}: set HALFWAY_{name.upper()}_CORPUS to its folder "
            f"(docs/figures/corpus/README.md says what it is and where it comes from)"
        )
    files = corpus_files(directory, patterns)
    if not files:
        raise Failure(f"the {name} corpus at {directory} has no {'/'.join(patterns)} file")
    listing = run("sha256sum " + " ".join(f"'{f}'" for f in files), cwd=directory)
    pinned = os.path.join(FIGURES, "corpus", f"{name}.sha256")
    if os.path.exists(pinned):
        with open(pinned) as f:
            want = f.read()
        if want != listing:
            diff = "\n".join(list(difflib.unified_diff(want.splitlines(), listing.splitlines(), "pinned", directory, lineterm=""))[:30])
            raise Failure(f"the {name} corpus at {directory} is not the pinned one ({pinned}):\n{diff}")
    else:
        with open(pinned, "w") as f:
            f.write(listing)
        print(f"figures: pinned the {name} corpus's {len(files)} files in {pinned}: commit it", file=sys.stderr)
    return len(files)


def essl_corpus():
    n = pin_corpus("essl", ESSL_CORPUS, [".vert", ".frag"])
    command = f"scripts/essl-corpus.sh {ESSL_CORPUS}"
    output = run(command, env={"HALFWAY": HALFWAY}).strip().replace(ESSL_CORPUS, "$HALFWAY_ESSL_CORPUS")
    return {
        "essl-corpus": (
            f"ESSL 1.00 conformance sample ({n} files) to valid SPIR-V",
            [f"HALFWAY_ESSL_CORPUS={ESSL_CORPUS} " + command],
            device(),
            EXACT,
            "```text\n" + output + "\n```",
        )
    }


def hlsl_corpus():
    n = pin_corpus("hlsl", HLSL_CORPUS, [".vert", ".frag", ".comp", "LIST"])
    command = f"scripts/hlsl-corpus.sh {HLSL_CORPUS} {HLSL_CORPUS}/LIST"
    output = run(command, env={"HALFWAY": HALFWAY}).strip().replace(HLSL_CORPUS, "$HALFWAY_HLSL_CORPUS")
    # The run's time is the one line that is not deterministic.
    output = re.sub(r"^time: .*$", "time: (not kept: timing)", output, flags=re.M)
    return {
        "hlsl-corpus": (
            f"HLSL goal on a sample of glslang's test shaders ({n} files)",
            [f"HALFWAY_HLSL_CORPUS={HLSL_CORPUS} " + command],
            device(),
            EXACT,
            "```text\n" + output + "\n```",
        )
    }



GL_RUNS = 3


def gl_times():
    """Draw times of `render --backend gl` (the canonical GLSL program), three runs side by
    side: lavapipe's single draw (submit to fence), and each GL draw's first draw through
    `glFinish` (Mesa compiles at the first draw) and the same draw again."""
    args = "render --backend gl --shader blinn_phong --compare --json"
    runs = [halfway_json(args) for _ in range(GL_RUNS)]
    # The report's own `stats` are GL's first row; lavapipe's draw is the accuracy's render.
    rows = [["lavapipe, halfway's SPIR-V"] + [f"{r['accuracy']['render']['submit_ms']:.1f} ms" for r in runs]]
    for k, row in enumerate(runs[0]["gl"]["rows"]):
        cells = []
        for r in runs:
            g = r["gl"]["rows"][k]
            cells.append(f"{g['stats']['submit_ms']:.1f} / {g['again_ms']:.1f} ms")
        rows.append([f"GL, {row['source']}, first / again"] + cells)
    header = ["draw"] + [f"run {i + 1}" for i in range(GL_RUNS)]
    return {
        "gl-times": (
            "Draw times of lavapipe and Mesa's GL, canonical scene, 256×256, debug build of halfway",
            [f"halfway {args}  # {GL_RUNS} times"],
            device(gl=True),
            TIMING,
            table(header, rows),
        )
    }


# The longer fuzz runs the guide quotes: (fuzzer's test, its cases variable, cases, seeds).
FUZZ_LONG = [
    ("fuzz_the_pipeline_with_structured_mutations", "HALFWAY_FUZZ_CASES", 400, [1, 2, 3, 4, 5]),
    ("fuzz_spirv_binaries_with_word_mutations", "HALFWAY_FUZZ_SPIRV_CASES", 400, [1, 2, 3, 4, 5]),
]
# Each run's address space, in KiB: some mutants make naga allocate without bound (seed 5's
# case 229 asks for 4 GiB at once, and a run without a limit grew past 15 GB), and a run
# stopped by the limit is a finding, not a machine out of memory.
FUZZ_MEMORY_KIB = 4_000_000


def fuzz_long():
    """Longer fuzz runs than `cargo test`'s: deterministic (a fixed seed each), but minutes
    long, so not rerun by `--quick`. A run with findings is a figure too: its test fails
    after printing its summary line, which is what is kept; a run that dies before it (the
    memory limit) is a row that says so."""
    # Built first, outside the memory limit, which is for the runs.
    run("cargo test --test cli --no-run")
    rows, commands = [], []
    for test, cases_var, cases, seeds in FUZZ_LONG:
        for seed in seeds:
            command = f"ulimit -v {FUZZ_MEMORY_KIB}; {cases_var}={cases} HALFWAY_FUZZ_SEED={seed} cargo test --test cli {test} -- --nocapture"
            commands.append(command)
            p = subprocess.run(command + " 2>&1", shell=True, cwd=ROOT, capture_output=True, text=True)
            try:
                rows += quick.fuzz_rows(p.stdout)
            except Failure:
                why = "a memory allocation failed" if "memory allocation of" in p.stdout else f"exit {p.returncode}"
                kind = "text (`fuzz.rs`)" if cases_var == "HALFWAY_FUZZ_CASES" else "SPIR-V words (`fuzz_spirv.rs`)"
                rows.append([kind, hex(seed), str(cases), "—", "—", "—", "—", f"the run stopped before its summary: {why}"])
    return {
        "fuzz-long": (
            "Longer fuzz runs (a fixed seed each)",
            commands,
            "halfway's front and back ends, spirv-val, naga, glslangValidator on the CPU: " + device(),
            EXACT + " (not rerun by --quick: minutes long)",
            table(quick.FUZZ_HEADER, rows),
        )
    }


def tune_figure(markdown):
    """What a tune.md says of the result: its settings line, the winner line, each anchor's
    line, and the candidates that were timed (a × floor figure), with the table's header."""
    lines = markdown.splitlines()
    settings = [l for l in lines if l.startswith("Device: ")]
    winner = [l for l in lines if l.startswith("**Winner: ")]
    anchors = [l for l in lines if l.startswith("Against `")]
    header = next((k for k, l in enumerate(lines) if l.startswith("| candidate |")), None)
    if not winner or header is None:
        raise Failure("tune.md has no winner line or no candidate table")
    columns = [c.strip() for c in lines[header].strip("|").split("|")]
    floor = columns.index("× floor")
    timed_rows = []
    for l in lines[header + 2 :]:
        if not l.startswith("|"):
            break
        if l.strip("|").split("|")[floor].strip() not in ("–", ""):
            timed_rows.append(l)
    if not timed_rows:
        raise Failure("tune.md's candidate table has no timed candidate")
    # The device is the figure file's own line; the settings line keeps the budget, size,
    # seed and frames.
    settings = [re.sub(r"^Device: [^;]*; ", "", s) for s in settings]
    return "\n\n".join(settings + winner + anchors + ["\n".join(lines[header : header + 2] + timed_rows)])


TUNE = "tune --budget {budget} --size 1024 --frames 30 --spv spirv-opt={peer}/blinn_phong.vert.spv,{peer}/blinn_phong.frag.spv -o {out}"


def tune():
    """`halfway tune` at 1024×1024 with the glslang + spirv-opt build as its anchor, at a
    budget of 1 LSB and of 0 (about 6 minutes each on 2 cores)."""
    work = tempfile.mkdtemp(prefix="figures-tune.")
    peer = os.path.join(work, "peer")
    figures = {}
    try:
        run(f"scripts/peer-build.sh {peer}", env={"HALFWAY": HALFWAY})
        for budget in (1, 0):
            out = os.path.join(work, f"tune-{budget}")
            halfway(TUNE.format(budget=budget, peer=peer, out=out))
            with open(os.path.join(out, "tune.md")) as f:
                body = tune_figure(f.read())
            figures[f"tune-{budget}"] = (
                f"`halfway tune --budget {budget}` at 1024×1024, the peer build as the anchor",
                ["scripts/peer-build.sh P", "halfway " + TUNE.format(budget=budget, peer="P", out="DIR")],
                device(),
                TIMING + "; the LSB columns are deterministic",
                body,
            )
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return figures
