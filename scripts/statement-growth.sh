#!/usr/bin/env bash
# How translation time grows with the statements of one function (issue 23, item 2): one
# legacy GLSL `main` of 10k, 20k, 40k and 80k statements (`a = a * 1.0001 + 0.5;`, the
# robustness README's generator), `halfway translate FILE -o out.spv`, whole process, the
# best of RUNS runs each. Prints each time, the growth exponent between each size and the
# next (log2 of the time ratio: 1 is linear, 2 quadratic) and the least-squares exponent over
# all four, then glslangValidator's time on the 40k file and the ratio to it (goal: <= 2).
# Where naga's CLI is installed (`cargo install naga-cli --version 30.0.1`), it reads
# halfway's lowered GLSL 450 of each file too: the growth that is naga's own (its typifier
# walks the whole expression arena for each new expression), apart from halfway's lowering.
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
import math, os, subprocess, sys, time
halfway, runs, work = sys.argv[1], int(sys.argv[2]), sys.argv[3]
env = dict(os.environ, XDG_RUNTIME_DIR=work)
def best(command):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True, env=env)
        times.append(time.perf_counter() - start)
    return min(times)
line = "    a = a * 1.0001 + 0.5;\n"
sizes = [10_000, 20_000, 40_000, 80_000]
times = []
for n in sizes:
    path = os.path.join(work, f"s{n}.frag")
    with open(path, "w") as f:
        f.write("precision mediump float;\nvoid main() {\n float a = 0.0;\n" + line * n + " gl_FragColor = vec4(a);\n}\n")
    times.append(best([halfway, "translate", path, "-o", os.path.join(work, "out.spv")]))
    print(f"{n:6} statements: {times[-1]:8.3f} s")
for (n1, t1), (n2, t2) in zip(zip(sizes, times), zip(sizes[1:], times[1:])):
    print(f"  exponent {n1 // 1000}k -> {n2 // 1000}k: {math.log(t2 / t1) / math.log(n2 / n1):.2f}")
xs, ys = [math.log(n) for n in sizes], [math.log(t) for t in times]
mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
print(f"growth exponent (least squares, 10k-80k): {slope:.2f}   (1: linear, 2: quadratic)")
import shutil
if shutil.which("naga"):
    nagas = []
    for n in sizes:
        lowered = os.path.join(work, f"l{n}.frag")
        with open(lowered, "w") as f:
            subprocess.run([halfway, "translate", os.path.join(work, f"s{n}.frag"), "--lowered"], stdout=f, check=True, env=env)
        nagas.append(best(["naga", "--input-kind", "glsl", "--shader-stage", "frag", lowered, os.path.join(work, "naga.spv")]))
        print(f"naga CLI on the lowered {n // 1000}k: {nagas[-1]:8.3f} s")
    for (n1, t1), (n2, t2) in zip(zip(sizes, nagas), zip(sizes[1:], nagas[1:])):
        print(f"  naga's exponent {n1 // 1000}k -> {n2 // 1000}k: {math.log(t2 / t1) / math.log(n2 / n1):.2f}")
glslang = best(["glslangValidator", os.path.join(work, "s40000.frag")])
print(f"glslangValidator on the 40k file: {glslang:.3f} s; halfway / glslangValidator: {times[2] / glslang:.1f}   (goal: <= 2)")
PY
