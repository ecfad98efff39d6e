"""The CPU-time figures: translation time in the size of one function, the in-process
criterion benchmarks and `perf stat`'s CPU time of whole processes. Timing figures: written,
never checked, and to be quoted only from a run on an idle machine."""

import os
import re
import shutil
import tempfile

from figures_common import ROOT, TIMING, Failure, device, run, table


def statement_growth():
    """The script's whole output, as it prints it: what it times (halfway, naga's CLI, the
    WGSL front end where it has one) is the script's to say, not this job's."""
    command = "scripts/statement-growth.sh 3 release"
    output = run(command).strip()
    if not output:
        raise Failure(f"`{command}` printed nothing")
    return {
        "statement-growth": (
            "Translation time in the size of one function (10k–80k statements), release build",
            [command],
            device(),
            TIMING + "; the growth exponent is what to compare between runs",
            "```text\n" + output + "\n```",
        )
    }


# criterion's estimate line: the benchmark's name (or nothing, where the name was too long
# and is on the line before), then `time: [low estimate high]`.
ESTIMATE = re.compile(r"^(.*?)\s*time:\s+\[(\S+ \S+) (\S+ \S+) (\S+ \S+)\]")


def criterion_rows(output, bench):
    rows = []
    previous = ""
    for line in output.splitlines():
        m = ESTIMATE.match(line)
        if m:
            name = m.group(1).strip() or previous
            rows.append([bench, f"`{name}`", m.group(3), f"{m.group(2)} – {m.group(4)}"])
        elif line.strip() and not line.startswith(" "):
            previous = line.strip()
    if not rows:
        raise Failure(f"`cargo bench --bench {bench}` printed no criterion estimate")
    return rows


def cargo_bench():
    """The core's criterion benchmarks (benches/): in-process translation, and the build
    script's compile on one thread against two."""
    commands = [
        "cargo bench -p halfway-benches --bench translate",
        "cargo bench -p halfway-benches --profile dev --bench build",
    ]
    rows = []
    for command in commands:
        bench = command.split("--bench ")[1]
        rows += criterion_rows(run(command + " 2>/dev/null"), bench)
    return {
        "cargo-bench": (
            "In-process translation and the build script's compile (criterion)",
            commands,
            device(),
            TIMING,
            table(["bench", "benchmark", "estimate", "95% interval"], rows),
        )
    }


# `perf stat -x,`'s task-clock line: msec, unit, event, its variance with -r.
TASK_CLOCK = re.compile(r"^([0-9.]+),msec,task-clock")
PERF_RUNS = 30


def task_clock(command, cwd):
    """The mean CPU time of `command` over PERF_RUNS runs, in ms (perf writes to stderr)."""
    out = run(f"perf stat -r {PERF_RUNS} -x, -e task-clock -- {command} 2>&1 >/dev/null", cwd=cwd)
    for line in out.splitlines():
        m = TASK_CLOCK.match(line.strip())
        if m:
            return float(m.group(1))
    raise Failure(f"perf stat printed no task-clock line for `{command}`:\n{out.strip()[-500:]}")


def cpu_time():
    """CPU time (not wall time: the machine's other work does not land in it) of the
    whole-process commands scripts/bench-cli.sh times, on its inputs."""
    for tool in ("perf", "naga"):
        if not shutil.which(tool):
            raise Failure(f"{tool} is missing (perf: apt-get install linux-perf; naga: cargo install naga-cli --version 30.0.1)")
    run("cargo build --release -q --bin halfway")
    halfway = os.path.join(os.environ.get("CARGO_TARGET_DIR") or os.path.join(ROOT, "target"), "release", "halfway")
    work = tempfile.mkdtemp(prefix="figures-cpu.")
    try:
        run(f"{halfway} shaders blinn_phong.frag > blinn_phong.frag", cwd=work)
        run(f"{halfway} translate blinn_phong.frag --lowered > lowered.frag", cwd=work)
        steps = [
            ("halfway translate blinn_phong.frag -o h.metal", f"{halfway} translate blinn_phong.frag -o h.metal"),
            (
                "naga --input-kind glsl --shader-stage frag --metal-version 2.1 lowered.frag n.metal",
                "naga --input-kind glsl --shader-stage frag --metal-version 2.1 lowered.frag n.metal",
            ),
            ("halfway emit -o emitted", f"{halfway} emit -o emitted"),
        ]
        rows = [[f"`{shown}`", f"{task_clock(command, work):.2f} ms"] for shown, command in steps]
    finally:
        shutil.rmtree(work, ignore_errors=True)
    h, n = (float(r[1].split()[0]) for r in rows[:2])
    rows.append(["halfway translate / naga", f"{h / n:.2f}"])
    return {
        "cpu-time": (
            "CPU time of whole processes: blinn_phong.frag → MSL 2.1 by halfway and naga's CLI, and `halfway emit`",
            [f"perf stat -r {PERF_RUNS} -x, -e task-clock -- COMMAND  # for each row, in a folder of bench-cli.sh's inputs; halfway is target/release/halfway"],
            device(),
            TIMING + "; CPU time moves less than wall time, but still with the machine's caches and frequency",
            table(["command", f"task-clock, mean of {PERF_RUNS}"], rows),
        )
    }
