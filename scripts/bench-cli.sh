#!/usr/bin/env bash
# Whole-process translation speed, side by side in one run: `blinn_phong.frag` to MSL by
#   1. halfway (legacy GLSL → lowering → naga → MSL),
#   2. naga's CLI (naga-cli 30.0.1) on the equivalent GLSL 450 (halfway's lowered source),
#   3. glslangValidator -V, then spirv-cross --msl, on that GLSL 450.
# Each command runs RUNS times, interleaved; the script prints medians and ratios.
# Needs: `cargo install naga-cli --version 30.0.1` (for `naga`), scripts/setup.sh (glslang,
# spirv-cross). Usage: scripts/bench-cli.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-30}"
command -v naga >/dev/null || { echo "naga CLI missing: cargo install naga-cli --version 30.0.1" >&2; exit 1; }
cargo build --release -q --bin halfway
halfway=target/release/halfway
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
$halfway shaders blinn_phong.frag > "$work/blinn_phong.frag"
$halfway translate "$work/blinn_phong.frag" --lowered > "$work/lowered.frag"

now() { date +%s%N; }
declare -A samples
for ((i = 0; i < runs; i++)); do
  t=$(now); $halfway translate "$work/blinn_phong.frag" -o "$work/h.metal"; samples[halfway]+="$(( $(now) - t )) "
  t=$(now); naga --input-kind glsl --shader-stage frag --metal-version 2.1 "$work/lowered.frag" "$work/n.metal" >/dev/null; samples[naga]+="$(( $(now) - t )) "
  t=$(now); glslangValidator -V -o "$work/g.spv" "$work/lowered.frag" >/dev/null && spirv-cross --msl "$work/g.spv" --output "$work/g.metal"; samples[glslang]+="$(( $(now) - t )) "
done
median() { tr ' ' '\n' | grep -v '^$' | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
h=$(echo "${samples[halfway]}" | median); n=$(echo "${samples[naga]}" | median); g=$(echo "${samples[glslang]}" | median)
printf 'median of %d runs, whole process, blinn_phong.frag -> MSL\n' "$runs"
printf '  halfway translate:              %6.2f ms\n' "$(echo "$h/1000000" | bc -l)"
printf '  naga (naga-cli 30.0.1):         %6.2f ms\n' "$(echo "$n/1000000" | bc -l)"
printf '  glslangValidator + spirv-cross: %6.2f ms\n' "$(echo "$g/1000000" | bc -l)"
printf '  halfway / naga:                 %6.2f  (goal: <= 1.5)\n' "$(echo "$h/$n" | bc -l)"
printf '  glslang+spirv-cross / halfway:  %6.2f  (goal: >= 20)\n' "$(echo "$g/$h" | bc -l)"
