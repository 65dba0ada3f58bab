#!/usr/bin/env bash
# A whole `facedrive live` process's allocations per frame (docs/BENCHMARKS.md): every
# malloc, calloc and realloc of the process, facedrive's and every library's, counted by
# a preloaded library (bench/malloc_counter.c), in runs of 50 and 150 frames of the demo
# face; the difference over the 100 frames between them. The CPU backend recording a PC2,
# the Vulkan backend, and --window (under xvfb-run, where installed).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/facedrive
counter=build/bench/libfacedrive_malloc_counter.so
dir=${1:-build/live_allocations}
[ -f "$dir/rig.json" ] || "$bin" demo --quiet --frames 200 --out "$dir"
port=47600
count() {  # frames, live options...: the process's allocation count
  local frames=$1
  shift
  port=$((port + 1))
  local wrap=()
  [[ " $* " == *" --window "* ]] && wrap=(xvfb-run -a -n 211)
  "${wrap[@]}" env LD_PRELOAD="$PWD/$counter" "$bin" live --rig "$dir/rig.json" --listen "udp://127.0.0.1:$port" --frames "$frames" --timeout 20 \
    --quiet --out "$dir/live.pc2" "$@" 2> "$dir/count.txt" &
  local live=$!
  sleep 4  # the device and the window start
  "$bin" stream "$dir/capture.csv" --to "udp://127.0.0.1:$port" --rate 120 > /dev/null
  wait "$live"
  grep -o 'malloc counter: [0-9]*' "$dir/count.txt" | tail -1 | grep -o '[0-9]*$'
}
echo "setup allocations_50_frames allocations_150_frames per_frame"
for setup in "cpu" "vulkan" "window"; do
  options=()
  case $setup in
    vulkan) options=(--backend vulkan) ;;
    window) command -v xvfb-run > /dev/null || continue; options=(--window) ;;
  esac
  a=$(count 50 "${options[@]}") b=$(count 150 "${options[@]}")
  echo "$setup $a $b $(( (b - a) / 100 ))"
done
