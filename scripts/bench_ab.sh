#!/usr/bin/env bash
# A/B of two (or more) facedrive binaries on one machine in one session, the way
# docs/BENCHMARKS.md compares a change: the runs alternate (binary, with normals, without),
# REPS times, and the medians of each run's per-frame median are printed, with the
# with/without-normals ratio and every run's value (noisy machines: look at the spread).
#   ./scripts/bench_ab.sh BACKEND METHOD REPS BINARY...     e.g. cpu hybrid 9 /tmp/old build/facedrive
#   VERTICES=N (default 100000), FRAMES=N (default 40), EXTRA="more bench options"
# BACKEND cpu reads frame_ms_med; vulkan reads device_ms. OMP_NUM_THREADS=1 for one thread.
set -euo pipefail
backend=$1 method=$2 reps=$3
shift 3
for _ in $(seq "$reps"); do
  for binary in "$@"; do
    for normals in with without; do
      options=()
      [ "$normals" = without ] && options+=(--no-normals)
      # shellcheck disable=SC2086  # EXTRA is a list of options
      line=$("$binary" bench --backend "$backend" --vertices "${VERTICES:-100000}" --method "$method" --frames "${FRAMES:-40}" \
        "${options[@]}" ${EXTRA:-} | grep -E "^$backend ")
      if [ "$backend" = cpu ]; then value=$(awk '{print $(NF-3)}' <<< "$line"); else value=$(awk '{print $(NF-1)}' <<< "$line"); fi
      echo "$binary $normals $value"
    done
  done
done | python3 -c '
import collections, statistics, sys
runs = collections.defaultdict(list)
for line in sys.stdin:
    binary, normals, value = line.split()
    runs[(binary, normals)].append(float(value))
for binary in dict.fromkeys(b for b, _ in runs):
    w, wo = runs[(binary, "with")], runs[(binary, "without")]
    print("%s: with normals %.3f ms, without %.3f ms, ratio %.2f   runs: %s / %s"
          % (binary, statistics.median(w), statistics.median(wo), statistics.median(w) / statistics.median(wo),
             " ".join("%.3f" % x for x in sorted(w)), " ".join("%.3f" % x for x in sorted(wo))))
'
