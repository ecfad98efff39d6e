#!/usr/bin/env bash
# Installs the Debian packages halfway needs on a fresh machine (Debian 12 "bookworm"):
# lavapipe and the Vulkan loader for the runners, the validation layers for the tests,
# Debian's glslang (static libraries, linked instead of compiled) and the SPIR-V tools the
# tests check outputs with. Safe to run again: it installs only what is missing.
set -euo pipefail

packages=(
  mesa-vulkan-drivers    # lavapipe, the CPU Vulkan driver
  libvulkan1             # the Vulkan loader (ash loads it at run time)
  libvulkan-dev
  vulkan-validationlayers
  vulkan-tools           # vulkaninfo, to see what the loader finds
  glslang-dev            # libglslang*.a, linked by the `glslang` feature
  glslang-tools          # glslangValidator: the tests check GLSL outputs with it
  spirv-tools            # libSPIRV-Tools*.a for glslang, and spirv-val for the tests
  spirv-cross            # the speed comparison's baseline (glslang + spirv-cross)
  g++                    # the small C++ shim for glslang 12's missing entry-point setter
  libegl1                # EGL (glvnd): the GL runner loads libEGL.so.1 at run time
  libegl-mesa0           # Mesa's EGL: the surfaceless platform, no-config contexts
  libgles2               # OpenGL ES (glvnd's libGLESv2)
  libgl1-mesa-dri        # Mesa's DRI drivers: llvmpipe for GL
  fonts-dejavu-core      # DejaVu Sans, the font of `halfway bench`'s plot
  python3                # scripts/figures.py: the figures command and its CI check
  patch                  # the vendored_naga test takes vendor/patches/naga off again
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The Vulkan loader warns when this is unset; halfway's tools set it too.
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
echo "setup: ok ($(dpkg-query -W -f='${Version}' glslang-dev) glslang, $(dpkg-query -W -f='${Version}' mesa-vulkan-drivers) Mesa)"
