#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine: dependencies, build, ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh tests
./scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
