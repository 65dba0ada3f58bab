#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: dependencies, build, then `facedrive demo`
# on the built-in face and performance (extra arguments go to `facedrive demo`).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh > build.log 2>&1 || { tail -50 build.log; exit 1; }
build/facedrive demo "$@"
