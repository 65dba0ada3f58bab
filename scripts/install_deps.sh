#!/usr/bin/env bash
# Installs facedrive's build dependencies from Debian 12 packages (pybind11 and Debian's
# python3 with numpy for the Python module, Dask for `facedrive batch`; dlib with its 68-point face model and FFmpeg's
# libraries for videos; Qt 6 Quick for facedrive-qt) and the web viewer's three.js from npm
# (embedded in the binary for `facedrive view`). `install_deps.sh tests` adds what the
# tests run beside facedrive: the Khronos glTF Validator (npm), headless Chromium (the
# viewer's test), pytest, matplotlib, venv and setuptools (the Python module's tests, the
# README's example, the offline pip install), Blender (the glTF import and the add-on's tests), Xvfb (the live
# window's tests), clang-format (the layout check), gltfpack (a glTF as real tools pack it), ffmpeg (videos encoded for the video tests),
# Mono (the C interface called from C#);
# `install_deps.sh fuzz` adds clang and its fuzzer runtime for scripts/fuzz.sh.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libnanoflann-dev
  libvulkan-dev libvulkan-volk-dev glslang-tools spirv-tools
  mesa-vulkan-drivers vulkan-validationlayers
  libgtest-dev nlohmann-json3-dev libcli11-dev libpng-dev zlib1g-dev liblo-dev libglfw3-dev
  libtinygltf-dev libmeshoptimizer-dev
  pybind11-dev python3-dev python3-numpy python3-dask python3-distributed
  libdlib-dev libdlib-data libavformat-dev libavcodec-dev libswscale-dev libavutil-dev libavdevice-dev
  qt6-base-dev qt6-declarative-dev qml6-module-qtquick qml6-module-qtquick-controls qml6-module-qtquick-layouts
  qml6-module-qtquick-templates qml6-module-qtquick-window qml6-module-qtqml-workerscript
)
tests=false
for mode in "$@"; do
  case "$mode" in
    fuzz) packages+=(clang-14 libclang-rt-14-dev libomp-14-dev) ;;
    tests) tests=true; packages+=(chromium blender python3-pytest python3-matplotlib python3-venv python3-setuptools xvfb xauth clang-format gltfpack ffmpeg mono-mcs mono-runtime) ;;
    *) echo "usage: install_deps.sh [tests] [fuzz]" >&2; exit 2 ;;
  esac
done
# npm fetches three.js and the validator; Node.js runs the validator (any Node.js >= 18).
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
# three.js and the glTF validator, at the versions their package-lock.json files pin.
cd "$(dirname "$0")/.."
[ -d host/viewer/node_modules/three ] || npm ci --prefix host/viewer --no-audit --no-fund --loglevel=error
! $tests || [ -d tests/gltf/node_modules/gltf-validator ] || npm ci --prefix tests/gltf --no-audit --no-fund --loglevel=error
