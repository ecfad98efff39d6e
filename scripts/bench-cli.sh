#!/usr/bin/env bash
# Whole-process translation speed, side by side in one hyperfine run: `blinn_phong.frag` to
# MSL 2.1 by
#   1. halfway (legacy GLSL → halfway's lowering → naga → MSL),
#   2. naga's CLI (naga-cli 30.0.1) on the equivalent GLSL 450 (halfway's lowered source),
#   3. glslangValidator -V, then spirv-cross --msl, on that GLSL 450.
# hyperfine runs each without a shell (-N), after warm-up runs, and prints the ratios. Then
# halfway and naga run again interleaved, pair by pair (a slow stretch of the machine lands
# on both), with the median of the pairs' ratios; and `halfway emit` (all 36 outputs: six
# canonical stages in six targets).
# Needs: `cargo install naga-cli --version 30.0.1`, `apt-get install hyperfine`, and
# scripts/setup.sh (glslang, spirv-cross). Usage: scripts/bench-cli.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-200}"
for tool in naga hyperfine glslangValidator spirv-cross; do
  command -v "$tool" >/dev/null || { echo "$tool missing (see the header of $0)" >&2; exit 1; }
done
cargo build --release -q --bin halfway
halfway="$PWD/target/release/halfway"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$halfway" shaders blinn_phong.frag > "$work/blinn_phong.frag"
"$halfway" translate "$work/blinn_phong.frag" --lowered > "$work/lowered.frag"
cd "$work"
hyperfine -N --warmup 20 --runs "$runs" --export-json "$work/times.json" \
  -n halfway "$halfway translate blinn_phong.frag -o h.metal" \
  -n naga "naga --input-kind glsl --shader-stage frag --metal-version 2.1 lowered.frag n.metal" \
  -n glslang+spirv-cross "bash -c 'glslangValidator -V -o g.spv lowered.frag >/dev/null && spirv-cross --msl g.spv --output g.metal'" \
  >/dev/null
python3 - "$work/times.json" <<'PY'
import json, sys
r = {x["command"]: x for x in json.load(open(sys.argv[1]))["results"]}
h, n, g = (r[k]["median"] * 1e3 for k in ("halfway", "naga", "glslang+spirv-cross"))
print(f"median of {r['halfway']['times'].__len__()} runs, whole process, blinn_phong.frag -> MSL 2.1")
print(f"  halfway translate:              {h:7.2f} ms")
print(f"  naga (naga-cli 30.0.1):         {n:7.2f} ms")
print(f"  glslangValidator + spirv-cross: {g:7.2f} ms")
print(f"  halfway / naga:                 {h / n:7.2f}   (goal: <= 1.5)")
print(f"  glslang+spirv-cross / halfway:  {g / h:7.2f}   (goal: >= 20)")
PY
python3 - "$halfway" "$runs" <<'PY'
import os, statistics, subprocess, sys, time
halfway, runs = sys.argv[1], int(sys.argv[2])
ours = [halfway, "translate", "blinn_phong.frag", "-o", "h.metal"]
naga = ["naga", "--input-kind", "glsl", "--shader-stage", "frag", "--metal-version", "2.1", "lowered.frag", "n.metal"]
emit = [halfway, "emit", "-o", "emitted"]
def seconds(command):
    start = time.perf_counter()
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.perf_counter() - start
for _ in range(20):
    seconds(ours), seconds(naga)
pairs = [(seconds(ours), seconds(naga)) for _ in range(runs)]
ratios = [h / n for h, n in pairs]
q1, _, q3 = statistics.quantiles(ratios, n=4)
print(f"interleaved, {runs} pairs: halfway / naga median {statistics.median(ratios):.2f} (quartiles {q1:.2f}, {q3:.2f}; goal: <= 1.25)")
print("  (each time includes Python's process spawn, the same on both sides, which narrows the ratio)")
emits = [seconds(emit) for _ in range(30)]
outputs = len([n for n in os.listdir("emitted") if not n.endswith(".json")])
print(f"halfway emit ({outputs} outputs), median of 30: {statistics.median(emits) * 1e3:.1f} ms (goal: <= 25)")
PY
