#!/usr/bin/env bash
# The measurements of docs/FIDELITY.md "The face's own expressions", in one go:
#   ./scripts/fidelity_blendshapes.sh DATA    (DATA: the shared data folder, e.g. ../shared/data)
# 1. facecap_dev with the Face Cap head's own 52 ARKit shapes (facecap.glb, matched to
#    face.obj by position): every method against truth.pc2, and the solved weights against
#    the weights the file recorded;
# 2. the same face with five shapes unrelated to the motion (Gaussian bumps): the prior
#    must not make it worse than biharmonic alone;
# 3. the real Eyebrows take rigged onto facecap.glb, no truth: leave one marker out.
# The rigs are written to a temporary folder; build/facedrive must exist.
set -euo pipefail
data=$(cd "${1:?usage: fidelity_blendshapes.sh DATA}" && pwd)
cd "$(dirname "$0")/.."
facedrive=$PWD/build/facedrive
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
dev=$data/facecap_dev glb=$data/facecap_arkit/facecap.glb
/usr/bin/python3 - "$dev" "$glb" "$work" <<'PY'
import json, math, os, sys
dev, glb, work = sys.argv[1:]
rig = json.load(open(os.path.join(dev, "rig.json")))
rig["mesh"] = os.path.join(dev, rig["mesh"])
json.dump(dict(rig, blendshapes=glb), open(os.path.join(work, "rig_shapes.json"), "w"))
# Five bumps of motion spread over the face's box, each along its own direction.
lines = open(rig["mesh"]).read().splitlines()
vertices = [[float(x) for x in l.split()[1:4]] for l in lines if l.startswith("v ")]
lo = [min(v[c] for v in vertices) for c in range(3)]
hi = [max(v[c] for v in vertices) for c in range(3)]
size = math.dist(lo, hi)
os.makedirs(os.path.join(work, "unrelated"))
for k in range(5):
    at = [(k + 0.5) / 5, math.fmod(0.37 + 0.61 * k, 1.0), 0.5]
    center = [lo[c] + at[c] * (hi[c] - lo[c]) for c in range(3)]
    d = [math.sin(1.3 * k), math.cos(0.7 * k), 0.5]
    d = [x / math.hypot(*d) for x in d]
    it = iter(vertices)
    with open(os.path.join(work, "unrelated", "bump%d.obj" % k), "w") as f:
        for l in lines:
            if l.startswith("v "):
                v = next(it)
                g = 0.05 * size * math.exp(-(math.dist(v, center) / (0.35 * size)) ** 2)
                l = "v %.7g %.7g %.7g" % tuple(v[c] + g * d[c] for c in range(3))
            f.write(l + "\n")
json.dump(dict(rig, blendshapes=os.path.join(work, "unrelated")), open(os.path.join(work, "rig_unrelated.json"), "w"))
PY
set -x
"$facedrive" eval --rig "$work/rig_shapes.json" --mocap "$dev/markers.csv" --truth "$dev/truth.pc2" --truth-weights "$glb"
"$facedrive" eval --rig "$work/rig_unrelated.json" --mocap "$dev/markers.csv" --truth "$dev/truth.pc2" --method biharmonic
"$facedrive" eval --rig "$work/rig_unrelated.json" --mocap "$dev/markers.csv" --truth "$dev/truth.pc2" --method blendshapes
"$facedrive" rig --mesh "$glb" --mocap "$data/animface_eyebrows/Eyebrows.csv" --out "$work/eyebrows.json" --quiet
"$facedrive" eval --rig "$work/eyebrows.json" --mocap "$data/animface_eyebrows/Eyebrows.csv" --leave-one-out --retarget spatial
