#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, AddressSanitizer + UndefinedBehaviorSanitizer)
# in build-fuzz/ and runs each for SECONDS (default 60):
#   ./scripts/fuzz.sh [SECONDS] [HARNESS ...]     harnesses: c3d trc csv landmarks gltf obj rig_json pc2 baked_rig osc_frame
# Seeds come from facedrive's own writers (fuzz/make_seeds.cpp) plus, where the sample
# folder sits beside the clone, real files. Corpora grow in build-fuzz/corpus/<harness>;
# a crash is saved in build-fuzz/crashes/<harness>/ and fails the run. One summary line
# per harness: executions, coverage (libFuzzer's cov/ft), corpus size.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(c3d trc csv landmarks gltf obj rig_json pc2 baked_rig osc_frame)
./scripts/install_deps.sh fuzz
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DFACEDRIVE_BUILD_FUZZERS=ON -DFACEDRIVE_BUILD_TESTS=OFF -DFACEDRIVE_BUILD_TOOLS=OFF -DFACEDRIVE_BUILD_PYTHON=OFF > build-fuzz.log 2>&1
cmake --build build-fuzz -j "$(nproc)" --target fuzz_make_seeds "${harnesses[@]/#/fuzz_}" >> build-fuzz.log 2>&1 || { tail -30 build-fuzz.log; exit 1; }

seeds=build-fuzz/seeds
rm -rf "$seeds"
build-fuzz/fuzz/fuzz_make_seeds "$seeds"
samples=../shared/data
if [ -d "$samples" ]; then  # real files from other tools, small enough to mutate quickly
  find "$samples" -name '*.c3d' -size -200k -exec cp {} "$seeds/c3d/" \;
  find "$samples" -name '*.trc' -size -200k -exec cp {} "$seeds/trc/" \; 2>/dev/null || true
  find "$samples" -name '*.obj' -size -200k -exec cp {} "$seeds/obj/" \;
  find "$samples" -name 'rig.json' -exec cp {} "$seeds/rig_json/" \;
  find "$samples" -name '*.glb' -size -400k -exec cp {} "$seeds/gltf/" \;  # Face Cap as gltfpack wrote it (meshopt, quantized), LeePerrySmith
fi

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fuzz_one() {  # harness -> its log; the exit status says whether it found something
  local h=$1 crashes=build-fuzz/crashes/$1
  mkdir -p "build-fuzz/corpus/$h" "$crashes"
  build-fuzz/fuzz/fuzz_$h "build-fuzz/corpus/$h" "$seeds/$h" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=262144 -print_final_stats=1 -artifact_prefix="$crashes/" > "build-fuzz/fuzz_$h.log" 2>&1
}
# FUZZ_PARALLEL=1 runs every harness at once (long runs on a shared machine); default one by one.
declare -A pid
for h in "${harnesses[@]}"; do
  if [ "${FUZZ_PARALLEL:-0}" = 1 ]; then fuzz_one "$h" & pid[$h]=$!; else fuzz_one "$h" && pid[$h]=ok || pid[$h]=failed; fi
done
status=0
for h in "${harnesses[@]}"; do
  result=ok
  if [ "${pid[$h]}" = failed ] || { [ "${pid[$h]}" != ok ] && ! wait "${pid[$h]}"; }; then
    result="CRASH (see build-fuzz/fuzz_$h.log and build-fuzz/crashes/$h)"
    status=1
  fi
  log=build-fuzz/fuzz_$h.log
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  cov=$(grep -o 'cov: [0-9]* ft: [0-9]* corp: [0-9]*' "$log" | tail -1 || echo '?')
  printf '%-9s %5ss  %10s executions  %-32s %s\n' "$h" "$seconds" "$runs" "$cov" "$result"
done
exit $status
