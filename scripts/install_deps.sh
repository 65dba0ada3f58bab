#!/usr/bin/env bash
# Installs facedrive's build and test dependencies from Debian 12 packages;
# `install_deps.sh fuzz` adds clang and its fuzzer runtime for scripts/fuzz.sh.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libnanoflann-dev
  libvulkan-dev libvulkan-volk-dev glslang-tools spirv-tools
  mesa-vulkan-drivers vulkan-validationlayers
  libgtest-dev nlohmann-json3-dev libcli11-dev libpng-dev
)
[ "${1:-}" != fuzz ] || packages+=(clang-14 libclang-rt-14-dev libomp-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
