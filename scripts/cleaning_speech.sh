#!/usr/bin/env bash
# The fast-speech measurements of docs/CLEANING.md: clean captures of a real performance at
# every rate, which cleaning must leave alone,
#   ./scripts/cleaning_speech.sh DATA    (DATA: the shared data folder, e.g. ../shared/data)
# facecap_dev's true skin (truth.pc2: a recorded ARKit performance at 30 Hz) is sampled at
# the rig's 60 features and 12 points of the mouth's edge (the inner lips), resampled in
# time (Catmull-Rom) to 24, 30, 60 and 120 Hz and played faster, and written as captures
# in cm. For each: the largest step a marker makes between frames, and what `facedrive
# info` (the whole-take cleaner, no rig) flags. build/facedrive must exist.
set -euo pipefail
data=$(cd "${1:?usage: cleaning_speech.sh DATA}" && pwd)
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
exec /usr/bin/python3 - "$PWD/build/facedrive" "$data/facecap_dev" "$work" <<'PY'
import json, subprocess, sys
from collections import Counter
import numpy as np

facedrive, data, work = sys.argv[1:]
raw = open(data + "/truth.pc2", "rb").read()
points, samples = np.frombuffer(raw[16:20], "<i4")[0], np.frombuffer(raw[28:32], "<i4")[0]
truth = np.frombuffer(raw[32:], "<f4").reshape(samples, points, 3).astype(float)
features = json.load(open(data + "/rig.json"))["features"]
faces = [[int(t.split("/")[0]) - 1 for t in l.split()[1:]] for l in open(data + "/face.obj") if l.startswith("f ")]
edges = Counter(tuple(sorted((f[i], f[(i + 1) % 3]))) for f in faces for i in range(3))
around = {}
for (a, b), count in edges.items():
    if count == 1: around.setdefault(a, []).append(b), around.setdefault(b, []).append(a)
loops, seen = [], set()  # the boundary loops; the mouth's is the second longest (the neck's the longest)
for start in around:
    if start in seen: continue
    loop, previous = [start], None
    while True:
        step = [v for v in around[loop[-1]] if v != previous][0]
        if step == start: break
        previous = loop[-1]
        loop.append(step)
    seen.update(loop)
    loops.append(loop)
length = lambda loop: sum(np.linalg.norm(truth[0, loop[i]] - truth[0, loop[i - 1]]) for i in range(len(loop)))
mouth = sorted(loops, key=length)[-2]
labels, vertices = list(features), list(features.values())
for i in range(0, len(mouth), len(mouth) // 12): labels.append("LIP%d" % i), vertices.append(mouth[i])
track = truth[:, vertices]

def resample(rate, speed):
    frames = int((samples - 1) / 30.0 / speed * rate) + 1
    out = []
    for k in range(frames):
        t = k / rate * speed * 30.0
        i = min(int(t), samples - 2)
        u = t - i
        p0, p1, p2, p3 = (track[min(max(j, 0), samples - 1)] for j in (i - 1, i, i + 1, i + 2))
        out.append(0.5 * (2 * p1 + (p2 - p0) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u + (3 * p1 - p0 - 3 * p2 + p3) * u ** 3))
    return np.array(out)

print("%-6s %-6s %7s %13s   %s" % ("rate", "pace", "frames", "fastest step", "what info flags"))
for rate, speed in [(24, 1), (30, 1), (60, 1), (120, 1), (30, 1.5), (30, 2), (60, 2), (120, 2)]:
    p = resample(rate, speed)
    path = work + "/take.csv"
    with open(path, "w") as f:
        f.write("frame,time_s," + ",".join("%s_%s" % (l, c) for l in labels for c in "XYZ") + "\n")
        for k in range(len(p)):
            f.write("%d,%.6f," % (k, k / rate) + ",".join("%.5f" % v for v in p[k].ravel()) + "\n")
    info = json.loads(subprocess.run([facedrive, "info", path, "--json", "--mocap-units", "cm"], check=True, capture_output=True, text=True).stdout)
    c = info["cleaning"]
    found = "%d rejected, %d frozen samples, %d swaps, %d unresolved jumps" % (c["rejected_samples"], c["frozen_samples"], c["swaps"], c["unresolved_jumps"])
    step = np.linalg.norm(np.diff(p, axis=0), axis=2).max() * 10
    print("%3d Hz %5gx %7d %10.1f mm   %s" % (rate, speed, len(p), step, found), flush=True)
PY
