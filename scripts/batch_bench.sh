#!/usr/bin/env bash
# The batch measurements of docs/BATCH.md: a library of takes animated by `facedrive batch`
# on one worker and on two (a LocalCluster on this machine, one evaluator thread per take),
# against the same takes run one `facedrive animate` after another,
#   ./scripts/batch_bench.sh DATA [TAKES]    (DATA: the shared data folder; TAKES: 100)
# The takes are facecap_dev's two captures (head-local and posed, 335 frames at 30 Hz)
# copied and resampled in time (linearly) to 24, 30, 48 and 60 Hz, on its baked rig (the
# biharmonic default). A second run over the same folder shows what skipping costs.
# build/facedrive must exist.
set -euo pipefail
data=$(cd "${1:?usage: batch_bench.sh DATA [TAKES]}" && pwd)
count=${2:-100}
cd "$(dirname "$0")/.."
cli=$PWD/build/facedrive
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cli" bake --rig "$data/facecap_dev/rig.json" --out "$work/face.fdrig" --quiet
/usr/bin/python3 - "$data/facecap_dev" "$work/takes" "$count" <<'PY'
import os, sys
import numpy as np
data, takes, count = sys.argv[1], sys.argv[2], int(sys.argv[3])
os.makedirs(takes)
for n in range(count):
    source = ("markers.csv", "markers_posed.csv")[n % 2]
    lines = [l for l in open(os.path.join(data, source)) if not l.startswith("#")]
    header, rows = lines[0].strip(), np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
    rate = (24, 30, 48, 60)[(n // 2) % 4]
    times = np.arange(0, rows[-1, 1] + 1e-9, 1.0 / rate)
    columns = [np.interp(times, rows[:, 1], rows[:, c]) for c in range(2, rows.shape[1])]
    with open(os.path.join(takes, f"take_{n:03d}.csv"), "w") as f:
        f.write(header + "\n")
        for i, t in enumerate(times):
            f.write(f"{i},{t:.6f}," + ",".join(f"{c[i]:.5f}" for c in columns) + "\n")
PY
echo "facedrive batch: $count takes of facecap_dev (1,919 vertices; 268-670 frames each) on $(nproc) cores, $(uname -m)"
for workers in 1 2; do
  start=$(date +%s.%N)
  "$cli" batch "$work/takes" --rig "$work/face.fdrig" --out "$work/out$workers" --workers $workers --threads 1 --quiet -- --retarget none \
    > "$work/summary$workers.json" || true
  end=$(date +%s.%N)
  /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(f'  {sys.argv[2]} worker(s): {s[\"done\"]} done, {s[\"failed\"]} failed, {float(sys.argv[3]):.1f} s in all, {s[\"frames_per_second\"]:.0f} frames/s')" \
    "$work/summary$workers.json" $workers "$(echo "$end - $start" | bc)"
done
start=$(date +%s.%N)
"$cli" batch "$work/takes" --rig "$work/face.fdrig" --out "$work/out1" --workers 1 --quiet -- --retarget none > "$work/again.json" || true
end=$(date +%s.%N)
/usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(f'  run again: {s[\"skipped\"]} skipped, {float(sys.argv[2]):.1f} s')" "$work/again.json" "$(echo "$end - $start" | bc)"
start=$(date +%s.%N)
for take in "$work"/takes/*.csv; do
  OMP_NUM_THREADS=1 "$cli" animate --rig "$work/face.fdrig" --mocap "$take" --out "$work/alone.pc2" --quiet --retarget none
done
end=$(date +%s.%N)
echo "  one animate after another (1 thread): $(echo "$end - $start" | bc) s"
/usr/bin/python3 -c "
import sys; one, alone, n = (float(x) for x in sys.argv[1:])
print(f'  overhead per take on one worker against plain animate: {1e3 * (one - alone) / n:.0f} ms')" \
  "$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['seconds'])" "$work/summary1.json")" "$(echo "$end - $start" | bc)" "$count"
echo "  the two-worker run's summary: $(cat "$work/summary2.json")"
