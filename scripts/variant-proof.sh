#!/usr/bin/env bash
# The variants' forms (shaders/variants/, src/variant/forms.rs) against the `#if HALFWAY_*`
# macros they replaced: for the canonical program and every variant, the image `halfway
# render` draws on lavapipe and every file `halfway emit` writes (SPIR-V, WGSL, MSL, GLSL,
# HLSL; naga's and glslang's front ends) must be the same bytes before and after, and so must
# `halfway translate` of the files on disk. Prints one line per check and exits 1 on any
# difference.
#
# Usage: scripts/variant-proof.sh [REV]   (REV: the commit before the change, default 9aa1fc4)
# HALFWAY_BEFORE_BIN=path skips building REV's binary (it must be built from REV).
# Needs lavapipe (scripts/setup.sh). Set CARGO_TARGET_DIR to share a build cache.
set -euo pipefail
cd "$(dirname "$0")/.."
rev="${1:-9aa1fc4}"
root="$PWD"
target="${CARGO_TARGET_DIR:-$root/target}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$work}"

# REV's tree: its shaders on disk (for `translate`) and, unless given, its binary.
mkdir -p "$work/before-src"
git archive "$rev" | tar -x -C "$work/before-src"
# Both binaries are called `halfway` (their messages name themselves).
mkdir -p "$work/bin-before" "$work/bin-after"
before="$work/bin-before/halfway" after="$work/bin-after/halfway"
if [ -n "${HALFWAY_BEFORE_BIN:-}" ]; then
  cp "$HALFWAY_BEFORE_BIN" "$before"
else
  (cd "$work/before-src" && CARGO_TARGET_DIR="$target" cargo build -q -p halfway-cli)
  cp "$target/debug/halfway" "$before"
fi
cargo build -q -p halfway-cli
cp "$target/debug/halfway" "$after"
# Each binary must embed its own tree's shaders (a build cache shared between checkouts of
# the same workspace can hand one checkout's artifacts to another).
for file in blinn_phong.frag blinn_phong_gouraud.vert blinn_phong.hlsl; do
  "$before" shaders "$file" | cmp -s - "$work/before-src/shaders/$file" ||
    { echo "$before does not embed $rev's shaders/$file" >&2; exit 2; }
  "$after" shaders "$file" | cmp -s - "shaders/$file" ||
    { echo "$after does not embed this tree's shaders/$file (touch src/shaders.rs and rerun)" >&2; exit 2; }
done

# Every choice alone, `--variants all`, and the combinations where two axes' forms meet.
mapfile -t choices < <("$after" variants | awk '/^  [a-z0-9_]+ +[a-z]/ { print $1 }')
mapfile -t all < <("$after" variants | awk '/measures:/ { on = 1; next } on && NF == 1 { print $1 }')
extra=(
  stable+exp2 stable+schlick stable+squaring stable+gamma_sqrt stable+srgb phong+stable+exp2
  fp16_safe+exp2 fp16_safe+schlick fp16_safe+squaring fp16_safe+gamma_sqrt phong+fp16_safe
  rsqrt+exp2+gamma_sqrt no_renorm+schlick+srgb phong+rsqrt+squaring
  gouraud+exp2 gouraud+schlick gouraud+rsqrt gouraud+gamma_sqrt gouraud+srgb gouraud+stable
  gouraud+fp16_safe+squaring gouraud+phong+stable+exp2
  stable+specialized fp16_safe+f16 fp16_safe+schlick+f16 stable+mediump exp2+f16
  squaring+gamma_sqrt+specialized gouraud+stable+specialized
)
variants=(canonical "${choices[@]}" "${all[@]}" "${extra[@]}")
mapfile -t variants < <(printf '%s\n' "${variants[@]}" | awk '!seen[$0]++')

fail=0
# Compares one run of both binaries: its output (a file or a folder, or none where the run
# was refused), its exit status and its stderr (stdout names the output path, which differs).
check() { # label, run name
  local b="$work/before/$2" a="$work/after/$2" same=1
  if [ -e "$b" ] || [ -e "$a" ]; then diff -r -q "$b" "$a" >/dev/null 2>&1 || same=0; fi
  cmp -s "$b.status" "$a.status" && cmp -s "$b.stderr" "$a.stderr" || same=0
  local what="exit 0"
  [ "$(cat "$a.status")" = 0 ] || what="refused, exit $(cat "$a.status")"
  if [ "$same" = 1 ]; then
    echo "same       $1 ($what)"
  else
    echo "DIFFERENT  $1 ($what)"
    fail=1
  fi
}
# Runs the same arguments with both binaries (before in REV's tree, after here); each run's
# output goes into $work/{before,after}/NAME, its exit status and stderr beside it.
both() { # name, args... (OUT in the args is the run's output path)
  local name="$1"
  shift
  for side in before after; do
    local bin="$before" dir="$work/before-src"
    [ "$side" = after ] && bin="$after" dir="$root"
    local out="$work/$side/$name"
    mkdir -p "$(dirname "$out")"
    local args=("${@//OUT/$out}")
    (cd "$dir" && "$bin" "${args[@]}" >"$out.stdout" 2>"$out.stderr"; echo $? >"$out.status") || true
  done
}

for v in "${variants[@]}"; do
  both "render/$v.png" render --variant "$v" -o OUT
  check "render --variant $v" "render/$v.png"
done
for p in blinn_phong_gouraud hlsl; do
  both "render/$p.png" render --shader "$p" -o OUT
  check "render --shader $p" "render/$p.png"
done
both "render/hlsl-stable.png" render --shader hlsl --variant stable -o OUT
check "render --shader hlsl --variant stable" "render/hlsl-stable.png"
# The other runners: wgpu draws the WGSL, GL the original legacy text (the canonical
# programs only) and halfway's GLSL outputs.
for v in canonical gouraud exp2 stable fp16_safe+squaring gouraud+stable; do
  both "render-wgpu/$v.png" render --backend wgpu --variant "$v" -o OUT
  check "render --backend wgpu --variant $v" "render-wgpu/$v.png"
done
for p in blinn_phong blinn_phong_gouraud; do
  both "render-gl/$p.png" render --backend gl --shader "$p" -o OUT
  check "render --backend gl --shader $p" "render-gl/$p.png"
done

# The translations: every source-form variant (the passes are refused by emit and translate,
# before and after alike), both front ends, every stage and target; then the files on disk.
for v in "${variants[@]}"; do
  for via in naga glslang; do
    both "emit-$via/$v" emit --variant "$v" --via "$via" -o OUT
    check "emit --variant $v --via $via ($(ls "$work/after/emit-$via/$v" 2>/dev/null | wc -l) files)" \
      "emit-$via/$v"
  done
  for file in blinn_phong.frag blinn_phong_gouraud.vert; do
    both "translate/$v/$file.spv" translate "shaders/$file" --variant "$v" -o OUT
    check "translate shaders/$file --variant $v" "translate/$v/$file.spv"
  done
done
# The benchmark's floor and a form chosen by -D rather than --variant.
for d in HALFWAY_FLAT=1 HALFWAY_SPEC_SQUARINGS=3 HALFWAY_STABLE=1; do
  both "translate-D/$d.spv" translate shaders/blinn_phong.frag -D "$d" -o OUT
  check "translate shaders/blinn_phong.frag -D $d" "translate-D/$d.spv"
done
echo "$(grep -l '^0$' "$work"/after/render*/*.status | wc -l) renders drawn," \
  "$(grep -l '^0$' "$work"/after/emit-*/*.status | wc -l) emits written," \
  "$(grep -rl '^0$' "$work"/after/translate*/ --include=*.status | wc -l) translations written"
[ "$fail" = 0 ] && echo "every image and every translation is the same, byte for byte"
exit "$fail"
