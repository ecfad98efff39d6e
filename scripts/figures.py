#!/usr/bin/env python3
"""Every table and figure the documentation quotes, regenerated into docs/figures/.

Run through scripts/figures.sh (which builds halfway first); see its header for the modes.
Each job runs one or a few commands and writes one file per table (NAME.md: the commands,
the device, the date, the load, the noise it is read with, then the table between
`<!-- table -->` markers) and its pictures (PNG). The documentation quotes a table between
`<!-- figure: NAME -->` and `<!-- end figure -->`; `write` copies each file's table there,
and `check` fails where a quoted block differs from its file, and where a quick job's rerun
gives numbers other than the committed file's (quick jobs are deterministic on one device:
their noise is none, so every cell must match). The jobs are in figures_quick.py,
figures_gl.py, figures_timed.py, figures_cpu.py and figures_build.py, what they share in
figures_common.py.
"""

import argparse
import datetime
import difflib
import os
import re
import shutil
import struct
import sys
import tempfile

import figures_build as build
import figures_cpu as cpu
import figures_gl as gl
import figures_quick as quick
import figures_timed as timed
from figures_common import DOCS, FIGURE_BLOCK, FIGURES, PICTURE_DIR, ROOT, TABLE_END, TABLE_START, Failure

# Every job: its name, whether it is quick (deterministic, rerun by `check`), and what it
# runs (given the folder its pictures go to).
JOBS = [
    ("accuracy", True, lambda out: quick.accuracy()),
    ("gl-canonical", True, lambda out: quick.gl_canonical()),
    ("f16-gpu", True, lambda out: quick.f16_gpu()),
    ("stress", True, quick.stress_totals),
    ("reference-precision", True, lambda out: quick.reference_precision()),
    ("f16-model", True, lambda out: quick.f16_model()),
    ("f16-render", True, lambda out: quick.f16_render()),
    ("exponent", True, quick.exponent),
    ("hlsl-corpus-repo", True, lambda out: quick.hlsl_corpus_repo()),
    ("specialize-counts", True, lambda out: quick.specialize_counts()),
    ("specialize-matrix", True, lambda out: quick.specialize_matrix()),
    ("gl-constructs", True, lambda out: quick.gl_constructs()),
    ("fuzz", True, lambda out: quick.fuzz()),
    ("pairs", True, lambda out: gl.pairs()),
    ("texture-lod", True, lambda out: gl.texture_lod()),
    ("bench", False, timed.bench),
    ("bench-axes", False, timed.bench_axes),
    ("stability-cost", False, lambda out: timed.cost("blinn_phong")),
    ("stability-cost-hlsl", False, lambda out: timed.cost("hlsl")),
    ("specialize-gpu", False, lambda out: timed.specialize_gpu()),
    ("bench-cli", False, lambda out: timed.bench_cli()),
    ("gl-times", False, lambda out: timed.gl_times()),
    ("tune", False, lambda out: timed.tune()),
    ("cpu-time", False, lambda out: cpu.cpu_time()),
    ("cargo-bench", False, lambda out: cpu.cargo_bench()),
    ("statement-growth", False, lambda out: cpu.statement_growth()),
    ("fuzz-long", False, lambda out: timed.fuzz_long()),
    ("build-times", False, lambda out: build.build_times()),
    ("ci-time", False, lambda out: build.ci_time()),
    ("essl-corpus", False, lambda out: timed.essl_corpus()),
    ("hlsl-corpus", False, lambda out: timed.hlsl_corpus()),
]


# The machine's load when the run began: a timing figure measured under load says so.
LOAD = "1-minute load average {:.1f} on {} CPUs when the run began".format(os.getloadavg()[0], os.cpu_count())


def render_file(title, commands, where, noise, body):
    when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    cmds = "\n".join(f"  - `{c}`" for c in commands)
    return (
        f"# {title}\n\n"
        f"- regenerate: `scripts/figures.sh --only {{job}}` (every figure: `scripts/figures.sh`)\n"
        f"- commands (`halfway` is target/debug/halfway):\n{cmds}\n"
        f"- device: {where}\n"
        f"- date: {when}\n"
        f"- load: {LOAD}\n"
        f"- noise: {noise}\n\n"
        f"{TABLE_START}\n{body}\n{TABLE_END}\n"
    )


def table_of(text, path):
    start, end = text.find(TABLE_START), text.find(TABLE_END)
    if start < 0 or end < 0:
        raise Failure(f"{path} has no {TABLE_START} … {TABLE_END} section")
    return text[start + len(TABLE_START) : end].strip("\n")


def field(text, name):
    m = re.search(rf"^- {name}: (.*)$", text, re.M)
    return m.group(1) if m else "?"


def quoted_blocks():
    """Every `<!-- figure: NAME -->` block of the documentation: (doc, name, content)."""
    for doc in DOCS:
        with open(doc) as f:
            text = f.read()
        for m in FIGURE_BLOCK.finditer(text):
            yield doc, m.group(2), m.group(3).strip("\n")


def sync_docs():
    """Copies each figure file's table into every block that quotes it; a block whose file is
    missing is left as it is (check_docs names it)."""
    for doc in DOCS:
        with open(doc) as f:
            text = f.read()

        def replace(m):
            path = os.path.join(FIGURES, m.group(2) + ".md")
            if not os.path.exists(path):
                return m.group(0)
            with open(path) as f:
                body = table_of(f.read(), path)
            return f"{m.group(1)}{body}\n{m.group(4)}"

        new = FIGURE_BLOCK.sub(replace, text)
        if new != text:
            with open(doc, "w") as f:
                f.write(new)


def check_docs():
    problems = []
    for doc, name, content in quoted_blocks():
        path = os.path.join(FIGURES, name + ".md")
        rel = os.path.relpath(doc, ROOT)
        if not os.path.exists(path):
            problems.append(f"{rel} quotes the figure {name}, which docs/figures/ does not hold")
            continue
        with open(path) as f:
            want = table_of(f.read(), path)
        if content != want:
            diff = "\n".join(difflib.unified_diff(want.splitlines(), content.splitlines(), f"docs/figures/{name}.md", rel, lineterm=""))
            problems.append(f"{rel} quotes {name} with other numbers than docs/figures/{name}.md (scripts/figures.sh --quick --write copies them):\n{diff}")
    return problems


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        raise Failure(f"{path} is not a PNG")
    return struct.unpack(">II", head[16:24])


# The pictures each quick job draws, with the size it draws them at (crates/run: the
# exponent plot, stress::map_figure).
PICTURES = {
    "exponent": [("exponent.png", (900, 600))],
    "stress": [
        (f"stress-maps/{v}.{plane}.{model}.png", (900, 640))
        for v in ["canonical", "stable", "fp16_safe"]
        for plane in ["light", "shininess"]
        for model in ["gpu", "f16"]
    ],
}


def check_pictures(out, jobs):
    """Each picture the jobs drew is a PNG of its size (no pixel is compared: a plot's pixels
    move with the font and the library, not with the numbers)."""
    problems = []
    for job in jobs:
        for name, size in PICTURES.get(job, []):
            path = os.path.join(out, name)
            if not os.path.exists(path):
                problems.append(f"{job}: {name} was not drawn")
                continue
            try:
                got = png_size(path)
            except Failure as e:
                problems.append(f"{job}: {e}")
                continue
            if got != size:
                problems.append(f"{job}: {name} is {got[0]}×{got[1]}, not {size[0]}×{size[1]}")
    return problems


def compare_tables(name, committed, fresh):
    """The cells where a rerun differs from the committed table, as messages."""
    a, b = committed.splitlines(), fresh.splitlines()
    if len(a) != len(b):
        return [f"{name}: the committed table has {len(a)} lines, the rerun {len(b)}"]
    out = []
    header = [c.strip() for c in a[0].strip("|").split("|")] if a and a[0].startswith("|") else []
    for la, lb in zip(a, b):
        if la == lb:
            continue
        ca, cb = la.strip("|").split("|"), lb.strip("|").split("|")
        if la.startswith("|") and len(ca) == len(cb):
            for k, (x, y) in enumerate(zip(ca, cb)):
                if x.strip() != y.strip():
                    col = header[k] if k < len(header) else str(k)
                    out.append(f"{name}: row '{ca[0].strip()} | {ca[1].strip() if len(ca) > 1 else ''}', column '{col}': docs/figures/{name}.md says {x.strip()}, the rerun gives {y.strip()}")
        else:
            out.append(f"{name}: docs/figures/{name}.md says\n    {la}\n  the rerun gives\n    {lb}")
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mode", choices=["write", "check", "sync"])
    parser.add_argument("--quick", action="store_true", help="only the quick, deterministic jobs")
    parser.add_argument("--only", action="append", default=[], help="only this job (repeatable)")
    args = parser.parse_args()
    if args.mode == "sync":
        # Only the documentation's blocks, from the files as they are.
        sync_docs()
        problems = check_docs()
        if problems:
            sys.exit("figures: FAILED\n- " + "\n- ".join(problems))
        print("figures: sync ok", file=sys.stderr)
        return
    names = [j[0] for j in JOBS]
    for n in args.only:
        if n not in names:
            sys.exit(f"figures: no job {n}; the jobs: {', '.join(names)}")
    jobs = [j for j in JOBS if (not args.only or j[0] in args.only) and (not args.quick or j[1])]
    if args.mode == "check" and any(not quick for _, quick, _ in jobs):
        sys.exit("figures: check reruns the quick jobs only (timing and corpus figures have no fixed value)")
    out = PICTURE_DIR if args.mode == "write" else tempfile.mkdtemp(prefix="figures.")
    os.makedirs(out, exist_ok=True)
    problems = []
    for name, _, job in jobs:
        print(f"figures: {name}", file=sys.stderr)
        try:
            figures = job(out)
        except Failure as e:
            problems.append(f"{name}: {e}")
            continue
        for fig, (title, commands, where, noise, body) in figures.items():
            text = render_file(title, commands, where, noise, body).replace("{job}", name)
            path = os.path.join(FIGURES, fig + ".md")
            if args.mode == "write":
                with open(path, "w") as f:
                    f.write(text)
                continue
            if not os.path.exists(path):
                problems.append(f"{fig}: docs/figures/{fig}.md is missing (scripts/figures.sh --quick --write makes it)")
                continue
            with open(path) as f:
                committed = f.read()
            diffs = compare_tables(fig, table_of(committed, path), body)
            if diffs and field(committed, "device") != where:
                diffs.append(f"{fig}: (measured on {field(committed, 'device')}; this run: {where})")
            problems += diffs
    if args.mode == "check":
        problems += check_pictures(out, [j[0] for j in jobs])
        shutil.rmtree(out)
    else:
        sync_docs()
    problems += check_docs()
    if problems:
        print("figures: FAILED\n- " + "\n- ".join(problems), file=sys.stderr)
        sys.exit(1)
    print(f"figures: {args.mode} ok ({', '.join(j[0] for j in jobs)})", file=sys.stderr)


if __name__ == "__main__":
    main()
