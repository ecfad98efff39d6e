#!/usr/bin/env bash
# The peer build of the canonical pair, as a user makes it without halfway: the GLSL 450 that
# halfway lowers the WebGL1 shaders to (`halfway translate F --lowered`, which glslang cannot
# make from the legacy source itself), compiled by glslangValidator -V and optimised by
# spirv-opt -O. It is the anchor `halfway bench --spv` and `halfway tune --spv` time beside
# halfway's own programs:
#
#   scripts/peer-build.sh OUT            # writes OUT/blinn_phong.{vert,frag}.spv (-O) and
#                                        # OUT/blinn_phong.{vert,frag}.O0.spv (no spirv-opt)
#   halfway bench --variants canonical,specialized \
#       --spv spirv-opt=OUT/blinn_phong.vert.spv,OUT/blinn_phong.frag.spv
#
# Two edits make it draw the image halfway's programs draw on Vulkan, and nothing else:
# - the fragment stage's uniform block moves to binding 1 (lowered one stage at a time, both
#   blocks are at binding 0; halfway's pair lowering merges them into one block instead);
# - the vertex stage negates gl_Position.y, as naga's SPIR-V writer does
#   (ADJUST_COORDINATE_SPACE; glslangValidator's --invert-y does not do it for GLSL here).
#
# HALFWAY names the binary (default: target/release/halfway, built first).
set -euo pipefail
out=${1:?usage: scripts/peer-build.sh OUT}
if [[ -z ${HALFWAY:-} ]]; then
    cargo build -q --release --bin halfway
    HALFWAY=target/release/halfway
fi
for tool in glslangValidator spirv-opt spirv-val; do
    command -v "$tool" >/dev/null || { echo "peer-build: $tool is missing (scripts/setup.sh installs it)" >&2; exit 2; }
done
mkdir -p "$out"
"$HALFWAY" translate shaders/blinn_phong.vert --lowered \
    | sed 's|^    gl_Position.z = (gl_Position.z + gl_Position.w) \* 0.5;$|&\n    gl_Position.y = -gl_Position.y;|' \
    > "$out/blinn_phong.vert"
"$HALFWAY" translate shaders/blinn_phong.frag --lowered \
    | sed 's|set = 0, binding = 0) uniform|set = 0, binding = 1) uniform|' \
    > "$out/blinn_phong.frag"
grep -q 'gl_Position.y = -gl_Position.y;' "$out/blinn_phong.vert" || { echo "peer-build: the lowered vertex shader changed; update the y flip" >&2; exit 1; }
grep -q 'binding = 1) uniform' "$out/blinn_phong.frag" || { echo "peer-build: the lowered fragment shader changed; update the binding" >&2; exit 1; }
for stage in vert frag; do
    glslangValidator -V "$out/blinn_phong.$stage" -o "$out/blinn_phong.$stage.O0.spv" >/dev/null
    spirv-opt -O "$out/blinn_phong.$stage.O0.spv" -o "$out/blinn_phong.$stage.spv"
    spirv-val --target-env vulkan1.0 "$out/blinn_phong.$stage.spv"
done
echo "peer-build: $out/blinn_phong.{vert,frag}.spv (glslangValidator -V, spirv-opt -O)"
