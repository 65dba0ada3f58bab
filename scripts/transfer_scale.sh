#!/usr/bin/env bash
# What `facedrive transfer` costs as the head grows: Face Cap's 52 ARKit shapes onto
# LeePerrySmith as it comes (9k vertices) and split once (37k) and twice (148k) by edge
# midpoints; wall time and peak memory (GNU time) of each.
#   ./scripts/transfer_scale.sh ../shared/data
set -euo pipefail
data=${1:?usage: transfer_scale.sh DATA_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 - "$data/leeperrysmith/LeePerrySmith.obj" "$work" <<'PY'
import sys
import numpy as np
src, work = sys.argv[1:3]
v = np.array([[float(x) for x in l.split()[1:4]] for l in open(src) if l.startswith("v ")])
f = np.array([[int(x.split("/")[0]) - 1 for x in l.split()[1:4]] for l in open(src) if l.startswith("f ")])
for level in (1, 2):
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    unique, index = np.unique(edges, axis=0, return_inverse=True)
    mid = len(v) + index.reshape(3, -1).T  # per triangle: ab, bc, ca
    v = np.vstack([v, 0.5 * (v[unique[:, 0]] + v[unique[:, 1]])])
    a, b, c = f.T
    ab, bc, ca = mid.T
    f = np.vstack([np.stack([a, ab, ca], 1), np.stack([ab, b, bc], 1), np.stack([ca, bc, c], 1), np.stack([ab, bc, ca], 1)])
    with open(f"{work}/lps_{level}.obj", "w") as out:
        out.writelines(f"v {x!r} {y!r} {z!r}\n" for x, y, z in v)
        out.writelines(f"f {i + 1} {j + 1} {k + 1}\n" for i, j, k in f)
PY
for head in "$data/leeperrysmith/LeePerrySmith.obj" "$work/lps_1.obj" "$work/lps_2.obj"; do
  /usr/bin/time -f "  peak memory %M KB, wall %e s" build/facedrive transfer --template "$data/facecap_arkit/facecap.glb" --mesh "$head" \
    --out "$work/out.glb" 2>&1 | grep -E "facedrive transfer|fit:|covered:|peak memory"
done
