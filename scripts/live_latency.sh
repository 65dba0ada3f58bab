#!/usr/bin/env bash
# Live latency from a datagram's arrival to the vertices written (docs/BENCHMARKS.md): the
# demo face (5k vertices), an 11k (a scanned head's size) and a 100k-vertex face, the CPU
# backend by default (1 thread or every core, the faster on the first frames), on one (`--threads 1`),
# the Vulkan backend, 60 and 120 Hz, `stream` into `live` on the loopback. Faces are made
# once into DIR (default build/live_latency):
#   ./scripts/live_latency.sh [DIR]     FRAMES=N frames per run (default 200)
#                                       WINDOW=1 also --window under xvfb-run (its own latency)
#                                       SPIN=1 also the CPU backend's threads spinning between frames
# Run it on a quiet machine: the two processes share its cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/facedrive
dir=${1:-build/live_latency}
frames=${FRAMES:-200}
make_face() {  # name, demo options: the face baked, so that live starts in milliseconds
  [ -f "$dir/$1/face.fdrig" ] && return
  "$bin" demo --quiet --frames 8 --out "$dir/$1" "${@:2}"
  "$bin" bake --rig "$dir/$1/rig.json" --out "$dir/$1/face.fdrig" > /dev/null
}
make_face demo
make_face scan --vertices 11000
make_face large --vertices 100000
field() { grep -o "\"$1\":[^,}]*" "$2" | cut -d: -f2; }
# setup: name, then live's options (the window's row reports the window's own latency)
setups=("cpu" "cpu-1-thread --threads 1" "vulkan --backend vulkan")
[ "${SPIN:-0}" = 1 ] && setups+=("cpu-spinning")
[ "${WINDOW:-0}" = 1 ] && setups+=("window --window --threads 1")
port=47300
echo "face vertices setup rate_hz applied p50_ms p99_ms"
for face in demo scan large; do
  vertices=$(grep -c '^v ' "$dir/$face/face.obj")
  for setup in "${setups[@]}"; do
    read -r name options <<< "$setup"
    wrap=(env) latency=latency_ms
    [ "$name" = cpu-spinning ] && wrap=(env OMP_WAIT_POLICY=active)
    [ "$name" = window ] && wrap=(xvfb-run -a -n 223) latency=window_latency_ms
    for rate in 60 120; do
      port=$((port + 1))
      # shellcheck disable=SC2086  # the options split into words
      "${wrap[@]}" "$bin" live --rig "$dir/$face/face.fdrig" --listen "udp://127.0.0.1:$port" --frames "$frames" --timeout 20 $options \
        --json --quiet > "$dir/run.json" &
      live=$!
      sleep 3  # the baked rig loads, the device (and the window) start
      "$bin" stream "$dir/$face/capture.csv" --to "udp://127.0.0.1:$port" --rate "$rate" --loop > /dev/null &
      stream=$!
      wait "$live"
      kill "$stream" 2> /dev/null; wait "$stream" 2> /dev/null || true
      echo "$face $vertices $name $rate $(field applied "$dir/run.json") $(field ${latency}_p50 "$dir/run.json") $(field ${latency}_p99 "$dir/run.json")"
    done
  done
done
