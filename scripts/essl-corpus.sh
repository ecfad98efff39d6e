#!/usr/bin/env bash
# Measures halfway's ESSL 1.00 lowering on a corpus of legacy shaders.
#
#   scripts/essl-corpus.sh DIR [FAILURES.txt]
#
# DIR holds .vert/.frag files (searched recursively), e.g. a sample of the OpenGL ES
# conformance shaders of KhronosGroup/WebGL (sdk/tests/conformance/ogles/GL/<function>/),
# kept outside this repository. A shader counts as valid ESSL 1.00 when Debian's
# glslangValidator accepts it as it stands (no #version means ESSL 1.00 for both tools);
# the corpus has deliberate negative tests, which this leaves out. Each valid shader is
# translated to SPIR-V by halfway twice, through naga's GLSL front end (the default, and the
# only path of the naga-only build) and through glslang (`--via glslang`); a translation
# passes when halfway exits 0 and spirv-val accepts the file. Each valid shader also goes
# back out as GLSL ES 1.00 (`-o out.essl100.frag`, the naga path's module): it comes back when
# halfway exits 0 and glslangValidator accepts the file as ES 1.00; where it does not, halfway's
# refusal says why. The report gives the pass
# rate of each path and the failures grouped by halfway's message (names in backticks and
# numbers folded, so that one class is one line); FAILURES.txt, when given, gets every failure
# with its file.
#
# HALFWAY names the binary to run (default: target/debug/halfway, built first). A DIR that is
# missing, or holds no shader or no valid one, is an error (exit 2): a corpus run never
# passes on nothing. The corpus the documentation quotes: docs/figures/corpus/README.md.
set -euo pipefail

dir=${1:?usage: scripts/essl-corpus.sh DIR [FAILURES.txt]}
failures_out=${2:-}
[[ -d $dir ]] || { echo "essl-corpus: no folder $dir (docs/figures/corpus/README.md says what the corpus is)" >&2; exit 2; }
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
if [[ -z ${HALFWAY:-} ]]; then
    cargo build -q --bin halfway
    HALFWAY=target/debug/halfway
fi
for tool in glslangValidator spirv-val; do
    command -v "$tool" >/dev/null || { echo "essl-corpus: $tool is missing (scripts/setup.sh installs it)" >&2; exit 2; }
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

total=0 valid=0
declare -A pass=([naga]=0 [glslang]=0 [essl100]=0)
: >"$tmp/failures"
while IFS= read -r -d '' file; do
    total=$((total + 1))
    glslangValidator "$file" >/dev/null 2>&1 || continue
    valid=$((valid + 1))
    for via in naga glslang; do
        out="$tmp/out.spv"
        rm -f "$out"
        if "$HALFWAY" translate "$file" --via "$via" --to spv -o "$out" >"$tmp/log" 2>&1; then
            if spirv-val "$out" >"$tmp/val" 2>&1; then
                pass[$via]=$((pass[$via] + 1))
                continue
            fi
            message="exit 0 but spirv-val rejects: $(head -n 1 "$tmp/val")"
        else
            message=$(grep -m 1 -E 'error' "$tmp/log" || head -n 1 "$tmp/log")
            message=${message#*error: }
        fi
        printf '%s\t%s\t%s\n' "$via" "$file" "$message" >>"$tmp/failures"
    done
    out="$tmp/out.essl100.${file##*.}"
    rm -f "$out"
    if "$HALFWAY" translate "$file" -o "$out" >"$tmp/log" 2>&1; then
        if glslangValidator "$out" >"$tmp/val" 2>&1; then
            pass[essl100]=$((pass[essl100] + 1))
            continue
        fi
        message="exit 0 but glslangValidator rejects: $(grep -m 1 ERROR "$tmp/val" || head -n 1 "$tmp/val")"
    else
        message=$(grep -m 1 -E 'error' "$tmp/log" || head -n 1 "$tmp/log")
        message=${message#*error: }
    fi
    printf '%s\t%s\t%s\n' essl100 "$file" "$message" >>"$tmp/failures"
done < <(find "$dir" -type f \( -name '*.vert' -o -name '*.frag' \) -print0 | sort -z)

if ((total == 0 || valid == 0)); then
    echo "essl-corpus: $dir holds $total .vert/.frag files, $valid of them valid ESSL 1.00: nothing to measure" >&2
    exit 2
fi
echo "ESSL 1.00 corpus: $dir"
echo "  shaders: $total, valid ESSL 1.00 (glslangValidator): $valid"
for via in naga glslang; do
    if ((valid > 0)); then
        rate=$(awk -v p="${pass[$via]}" -v v="$valid" 'BEGIN { printf "%.1f", 100 * p / v }')
    else
        rate=0
    fi
    echo "  --via $via: ${pass[$via]}/$valid spirv-val-clean SPIR-V ($rate%)"
done
if ((valid > 0)); then
    rate=$(awk -v p="${pass[essl100]}" -v v="$valid" 'BEGIN { printf "%.1f", 100 * p / v }')
    echo "  back out as GLSL ES 1.00: ${pass[essl100]}/$valid glslangValidator-clean ($rate%)"
fi
for via in naga glslang essl100; do
    if grep -q "^$via	" "$tmp/failures"; then
        echo
        echo "Failures through $via, grouped by message:"
        grep "^$via	" "$tmp/failures" | cut -f 3 \
            | sed -E 's/`[^`]*`/`…`/g; s/[0-9]+/N/g' | sort | uniq -c | sort -rn
    fi
done
if [[ -n $failures_out ]]; then
    cp "$tmp/failures" "$failures_out"
fi
