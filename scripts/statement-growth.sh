#!/usr/bin/env bash
# How translation time grows with the statements of one function (issue 23, item 2): one
# `main` of 10k, 20k, 40k and 80k statements (`a = a * 1.0001 + 0.5;`, the robustness
# README's generator), whole `halfway translate` processes, the best of RUNS runs each, as
# wall time and as CPU time (user + system of the process: steadier on a shared machine).
# Two inputs: legacy GLSL to SPIR-V (halfway's lowering, then naga's GLSL front end) and
# WGSL to WGSL (naga's WGSL front end, halfway's own WGSL check of its output). For each it
# prints the times, the growth exponent between each size and the next (log2 of the time
# ratio: 1 is linear, 2 quadratic) and the least-squares exponent over all four; then
# glslangValidator's time on the 40k GLSL file and halfway's ratio to it (goal: <= 2).
# With HALFWAY_GROWTH_NAGA_CLI=1 and naga's CLI installed (`cargo install naga-cli --version
# 30.0.1`: crates.io's naga, without vendor/patches/naga), it also times naga's CLI on
# halfway's lowered GLSL 450: the growth upstream naga still has (minutes at 80k).
# Not a test: timings depend on the machine; the exponent is what to compare.
# Usage: scripts/statement-growth.sh [RUNS] [PROFILE]   (PROFILE: dev, as the README's
# commands build, or release; default dev)
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-3}"
profile="${2:-dev}"
command -v glslangValidator >/dev/null || { echo "glslangValidator missing (scripts/setup.sh)" >&2; exit 1; }
cargo build -q --profile "$profile" --bin halfway
dir=$([ "$profile" = dev ] && echo debug || echo "$profile")
halfway="${CARGO_TARGET_DIR:-$PWD/target}/$dir/halfway"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$halfway" "$runs" "$work" <<'PY'
import math, os, resource, shutil, subprocess, sys, time
halfway, runs, work = sys.argv[1], int(sys.argv[2]), sys.argv[3]
env = dict(os.environ, XDG_RUNTIME_DIR=work)
def best(command):
    """The least wall time and the least CPU time (user + system) of `runs` runs."""
    walls, cpus = [], []
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True, env=env)
        walls.append(time.perf_counter() - start)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return min(walls), min(cpus)
def exponent(sizes, times):
    xs, ys = [math.log(n) for n in sizes], [math.log(t) for t in times]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
def report(title, sizes, results):
    walls, cpus = [w for w, _ in results], [c for _, c in results]
    print(title)
    for n, (w, c) in zip(sizes, results):
        print(f"{n:8} statements: {w:8.3f} s wall {c:8.3f} s CPU")
    for i in range(len(sizes) - 1):
        r = math.log(sizes[i + 1] / sizes[i])
        print(f"  exponent {sizes[i] // 1000}k -> {sizes[i + 1] // 1000}k: wall {math.log(walls[i + 1] / walls[i]) / r:.2f}, CPU {math.log(cpus[i + 1] / cpus[i]) / r:.2f}")
    print(f"  growth exponent (least squares, {sizes[0] // 1000}k-{sizes[-1] // 1000}k): wall {exponent(sizes, walls):.2f}, CPU {exponent(sizes, cpus):.2f}   (1: linear, 2: quadratic)")
line = "    a = a * 1.0001 + 0.5;\n"
sizes = [10_000, 20_000, 40_000, 80_000]
glsl = []
for n in sizes:
    path = os.path.join(work, f"s{n}.frag")
    with open(path, "w") as f:
        f.write("precision mediump float;\nvoid main() {\n float a = 0.0;\n" + line * n + " gl_FragColor = vec4(a);\n}\n")
    glsl.append(best([halfway, "translate", path, "-o", os.path.join(work, "out.spv")]))
report("legacy GLSL -> SPIR-V (halfway translate s.frag -o out.spv)", sizes, glsl)
wgsl = []
for n in sizes:
    path = os.path.join(work, f"s{n}.wgsl")
    with open(path, "w") as f:
        f.write("@fragment\nfn main() -> @location(0) vec4<f32> {\n    var a: f32 = 0.0;\n" + line * n + "    return vec4<f32>(a);\n}\n")
    wgsl.append(best([halfway, "translate", path, "-o", os.path.join(work, "out.wgsl")]))
report("WGSL -> WGSL (halfway translate s.wgsl -o out.wgsl)", sizes, wgsl)
if os.environ.get("HALFWAY_GROWTH_NAGA_CLI") == "1" and shutil.which("naga"):
    nagas = []
    for n in sizes:
        lowered = os.path.join(work, f"l{n}.frag")
        with open(lowered, "w") as f:
            subprocess.run([halfway, "translate", os.path.join(work, f"s{n}.frag"), "--lowered"], stdout=f, check=True, env=env)
        nagas.append(best(["naga", "--input-kind", "glsl", "--shader-stage", "frag", lowered, os.path.join(work, "naga.spv")]))
    report("naga's CLI (crates.io's naga, unpatched) on the lowered GLSL 450", sizes, nagas)
wall, cpu = best(["glslangValidator", os.path.join(work, "s40000.frag")])
print(f"glslangValidator on the 40k GLSL file: {wall:.3f} s wall {cpu:.3f} s CPU; halfway / glslangValidator: wall {glsl[2][0] / wall:.2f}, CPU {glsl[2][1] / cpu:.2f}   (goal: <= 2)")
PY
