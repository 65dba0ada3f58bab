#!/usr/bin/env bash
# Installs facedrive's build and test dependencies from Debian 12 packages, and the
# tests' glTF validator from npm; `install_deps.sh fuzz` adds clang and its fuzzer
# runtime for scripts/fuzz.sh.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libnanoflann-dev
  libvulkan-dev libvulkan-volk-dev glslang-tools spirv-tools
  mesa-vulkan-drivers vulkan-validationlayers
  libgtest-dev nlohmann-json3-dev libcli11-dev libpng-dev zlib1g-dev
)
[ "${1:-}" != fuzz ] || packages+=(clang-14 libclang-rt-14-dev libomp-14-dev)
# Node.js runs the Khronos glTF Validator of the tests (any Node.js >= 18 will do).
command -v npm > /dev/null || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# The glTF validator, at the version tests/gltf/package-lock.json pins.
validator=tests/gltf
cd "$(dirname "$0")/.."
[ -d "$validator/node_modules/gltf-validator" ] || npm ci --prefix "$validator" --no-audit --no-fund --loglevel=error
