"""The timing figures (written, never checked: a time moves between runs) and the corpus
figures (the corpora live outside the repository, at one stated place each)."""

import difflib
import os
import re
import shutil
import sys
import tempfile

from figures_common import (
    EXACT,
    ESSL_CORPUS,
    FIGURES,
    HALFWAY,
    HLSL_CORPUS,
    TIMING,
    Failure,
    device,
    halfway,
    run,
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


# name, quick, function (taking the folder its pictures go to, where it has any)
