#!/usr/bin/env bash
# Installs dependencies, then configures and builds facedrive into build/ (Release).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
