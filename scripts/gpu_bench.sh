#!/usr/bin/env bash
# Everything a short call on a machine with a real GPU should measure, in one go (a few
# minutes): the Vulkan tests on the first GPU the loader offers (validation layer on),
# then `facedrive bench` for every method, CPU against that device, at 100k and 1M
# vertices (biharmonic and blendshapes at 100k only: their precompute is minutes at 1M;
# blendshapes-only, the blend of 52 procedural shapes alone, at 1M too), and a batch of
# faces against the same faces recorded one by one (issue "Many faces per frame": on
# lavapipe the batch pays for its loads through buffer addresses), and the live latency
# table (scripts/live_latency.sh: its vulkan rows on the GPU). Builds first when
# build/facedrive is missing (the GPU machine may have no network: carry build/ there).
# Prints the device names and the tables, and keeps them in $OUT (or ./gpu_bench).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${OUT:-gpu_bench}"
mkdir -p "$out"
if [ ! -x build/facedrive ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j "$(nproc)"
fi
build/facedrive info --vulkan | tee "$out/devices.txt"
build/tests/facedrive_vulkan_tests --gtest_brief=1 2>&1 | tee "$out/vulkan_tests.txt"
run() {  # label, bench arguments...
  local label=$1
  shift
  echo "== $label: facedrive bench $*" | tee -a "$out/bench.txt"
  build/facedrive bench --backend all --frames 50 "$@" | tee -a "$out/bench.txt"
}
: > "$out/bench.txt"
run "rbf, positions" --vertices 100000,1000000 --method rbf --no-normals
run "hybrid, positions" --vertices 100000,1000000 --method hybrid --no-normals
run "hybrid, with normals" --vertices 100000,1000000 --method hybrid
run "biharmonic, positions" --vertices 100000 --method biharmonic --no-normals
run "biharmonic, compact tables, positions" --vertices 100000 --method biharmonic --no-normals --compact-tables
run "blendshapes-only, 52 shapes, positions (aim at 1M: <= 100 us)" --vertices 100000,1000000 --method blendshapes-only --no-normals
run "blendshapes, 52 shapes and the residual" --vertices 100000 --method blendshapes
run "many faces: 200 x 2k, batched against separate" --faces 200 --vertices 2000 --method hybrid
run "many faces: 40 x 15k, batched against separate" --faces 40 --vertices 15000 --method hybrid
echo "== live latency: scripts/live_latency.sh" | tee "$out/live_latency.txt"
./scripts/live_latency.sh | tee -a "$out/live_latency.txt"  # its faces in build/live_latency
