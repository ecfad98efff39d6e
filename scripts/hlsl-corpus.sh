#!/usr/bin/env bash
# The HLSL goal of issue 11 measured on a directory of HLSL shaders (e.g. a sample of
# glslang's own `Test/hlsl.*` files): of the shaders that the baseline translates to valid
# WGSL, how many does halfway translate to valid WGSL, and does halfway ever crash.
#
# Usage: scripts/hlsl-corpus.sh DIR [LIST]
#   DIR   holds the shaders; the stage comes from the extension (.vert .frag .comp; other
#         extensions are skipped: halfway has no geometry or tessellation stages).
#   LIST  optional lines `FILE ENTRY` (glslang's gtests/Hlsl.FromFile.cpp names each test file
#         with its entry point). A file not in LIST takes the first of main,
#         PixelShaderFunction, VertexShaderFunction, ComputeShaderFunction, ShaderFunction,
#         CSMain that it defines.
#   HALFWAY (environment) the halfway binary, default target/debug/halfway (build it first).
#
# For each shader:
#   baseline  glslangValidator -D -V -S STAGE -e ENTRY with the register shifts halfway uses
#             (--ssb 16 --stb 32 --suavb 160 --sib 160, as tests/support/tools.rs), then naga
#             reads the SPIR-V and writes WGSL (`halfway translate base.spv`, halfway's SPIR-V
#             input: what naga-cli does), and the WGSL is read back (`halfway validate`).
#   halfway   halfway translate FILE --lang hlsl --stage STAGE --entry ENTRY -o out.wgsl,
#             then `halfway validate out.wgsl`.
# Every command runs under `timeout 60`: a hang counts with the crashes (any exit status of
# halfway other than 0 or 1), and so does a file written with exit 1. Prints the counts, the
# goal's ratio, halfway's extra ones, each halfway failure grouped by its first error
# message, the crashes, and the time taken. Exits 1 when halfway crashed, 2 when DIR is
# missing or holds no shader (a corpus run never passes on nothing; the corpus the
# documentation quotes: docs/figures/corpus/README.md).
set -u
dir=${1:?usage: scripts/hlsl-corpus.sh DIR [LIST]}
list=${2:-}
[ -d "$dir" ] || { echo "hlsl-corpus: no folder $dir (docs/figures/corpus/README.md says what the corpus is)" >&2; exit 2; }
[ -z "$list" ] || [ -f "$list" ] || { echo "hlsl-corpus: no entry-point list $list" >&2; exit 2; }
halfway=${HALFWAY:-target/debug/halfway}
[ -x "$halfway" ] || { echo "no halfway binary at $halfway (cargo build, or set HALFWAY)" >&2; exit 2; }
command -v glslangValidator >/dev/null || { echo "glslangValidator missing (scripts/setup.sh)" >&2; exit 2; }
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
start=$(date +%s.%N)

entry_of() { # FILE -> entry point
    local name e
    name=$(basename "$1")
    if [ -n "$list" ]; then
        e=$(awk -v n="$name" '$1 == n { print $2; exit }' "$list")
        [ -n "$e" ] && { echo "$e"; return; }
    fi
    for e in main PixelShaderFunction VertexShaderFunction ComputeShaderFunction ShaderFunction CSMain; do
        grep -Eq "(^|[^A-Za-z0-9_])$e[[:space:]]*\(" "$1" && { echo "$e"; return; }
    done
    echo main
}

total=0 base_ok=0 both=0 half_ok=0
base_only=() extra=() crashes=() base_crashes=()
: > "$work/failures"
for f in "$dir"/*; do
    case "$f" in
        *.vert) stage=vert ;;
        *.frag) stage=frag ;;
        *.comp) stage=comp ;;
        *) continue ;;
    esac
    name=$(basename "$f")
    entry=$(entry_of "$f")
    total=$((total + 1))
    rm -f "$work"/base.spv "$work"/base.wgsl "$work"/out.wgsl

    b=0
    # In a subshell, so that the shell's own "Segmentation fault" line stays out of the report.
    (timeout 60 glslangValidator -D -V -S "$stage" -e "$entry" --ssb 16 --stb 32 --suavb 160 --sib 160 \
        -o "$work/base.spv" "$f" > "$work/base.log" 2>&1; exit $?) 2> /dev/null
    rc=$?
    # glslangValidator exits 1 to 3 for usage, compile and link errors; 124 is a hang, 128+N
    # a signal.
    if [ $rc -ge 124 ]; then
        base_crashes+=("$name (glslangValidator exit $rc)")
    elif [ $rc -eq 0 ] &&
        timeout 60 "$halfway" translate "$work/base.spv" --stage "$stage" -o "$work/base.wgsl" > /dev/null 2>&1 &&
        timeout 60 "$halfway" validate "$work/base.wgsl" > /dev/null 2>&1; then
        b=1
    fi

    h=0
    timeout 60 "$halfway" translate "$f" --lang hlsl --stage "$stage" --entry "$entry" -o "$work/out.wgsl" \
        > "$work/half.log" 2>&1
    rc=$?
    if [ $rc -gt 1 ]; then
        crashes+=("$name (halfway translate exit $rc)")
    elif [ $rc -eq 0 ]; then
        timeout 60 "$halfway" validate "$work/out.wgsl" > "$work/val.log" 2>&1
        vrc=$?
        if [ $vrc -eq 0 ]; then
            h=1
        elif [ $vrc -gt 1 ]; then
            crashes+=("$name (halfway validate exit $vrc)")
        else
            echo "written WGSL does not validate: $(grep -m1 -i error "$work/val.log")|$name" >> "$work/failures"
        fi
    else
        [ -e "$work/out.wgsl" ] && crashes+=("$name (halfway exit 1 but out.wgsl written)")
        msg=$(grep -m1 -E 'error' "$work/half.log" | sed -E 's/^[^ ]*(:[0-9]+:[0-9]+)?: //')
        echo "${msg:-no message}|$name" >> "$work/failures"
    fi

    [ $b = 1 ] && base_ok=$((base_ok + 1))
    [ $h = 1 ] && half_ok=$((half_ok + 1))
    if [ $b = 1 ] && [ $h = 1 ]; then both=$((both + 1)); fi
    if [ $b = 1 ] && [ $h = 0 ]; then base_only+=("$name"); fi
    if [ $b = 0 ] && [ $h = 1 ]; then extra+=("$name"); fi
done
end=$(date +%s.%N)
if [ "$total" -eq 0 ]; then
    echo "hlsl-corpus: $dir holds no .vert/.frag/.comp file: nothing to measure" >&2
    exit 2
fi

echo "shaders: $total (vertex, fragment, compute) in $dir"
echo "baseline (glslangValidator + naga) gives valid WGSL: $base_ok"
if [ "$base_ok" -gt 0 ]; then
    awk -v a="$both" -v b="$base_ok" 'BEGIN { printf "halfway gives valid WGSL for %d of those %d: %.1f%% (goal: at least 95%%)\n", a, b, 100 * a / b }'
fi
echo "halfway gives valid WGSL in all: $half_ok; extra (baseline fails, halfway succeeds): ${#extra[@]}"
for n in "${extra[@]}"; do echo "  + $n"; done
echo "baseline succeeds, halfway fails: ${#base_only[@]}"
for n in "${base_only[@]}"; do echo "  - $n"; done
echo "halfway failures by message (exit 1):"
cut -d'|' -f1 "$work/failures" | sort | uniq -c | sort -rn | while read -r count msg; do
    echo "  $count  $msg"
    awk -F'|' -v m="$msg" '$1 == m { printf "       %s\n", $2 }' "$work/failures"
done
echo "halfway crashes, hangs (exit status other than 0/1) or files written with exit 1: ${#crashes[@]}"
for n in "${crashes[@]}"; do echo "  ! $n"; done
echo "glslangValidator crashes (baseline, for information): ${#base_crashes[@]}"
for n in "${base_crashes[@]}"; do echo "  ! $n"; done
awk -v s="$start" -v e="$end" 'BEGIN { printf "time: %.1f s\n", e - s }'
[ ${#crashes[@]} -eq 0 ]
