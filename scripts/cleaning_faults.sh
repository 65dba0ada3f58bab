#!/usr/bin/env bash
# The measurements of docs/CLEANING.md: tracker faults injected into a clean real take,
#   ./scripts/cleaning_faults.sh DATA    (DATA: the shared data folder, e.g. ../shared/data)
# The Eyebrows take (41 markers, 902 frames at 60 Hz) gets one kind of fault at a time,
# ten of them spread over the take (seeded): spikes of 2-20 mm (one and two frames),
# swaps of neighbouring and distant markers for 1-50 frames, a marker jumping onto
# another for 24 frames, slides that snap back, frozen spans and added jitter. For each:
# the share of faulty samples `facedrive info` flags and of clean samples it flags
# wrongly; then the take repaired by `facedrive convert --clean repair` against the clean
# one (marker error), and the face animated from it against the face animated from the
# clean take (the Face Cap head, biharmonic). build/facedrive must exist.
set -euo pipefail
data=$(cd "${1:?usage: cleaning_faults.sh DATA}" && pwd)
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
exec /usr/bin/python3 - "$PWD/build/facedrive" "$data" "$work" <<'PY'
import json, subprocess, sys
import numpy as np

facedrive, data, work = sys.argv[1:]
take = data + "/animface_eyebrows/Eyebrows.csv"
lines = [l for l in open(take).read().splitlines() if not l.startswith("#")]
header = lines[0]
table = np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
clean = table[:, 2:].reshape(len(table), -1, 3)  # cm
frames, markers, _ = clean.shape
labels = [h[:-2] for h in header.split(",")[2::3]]
rest = clean[0]
distance = np.linalg.norm(rest[:, None] - rest[None], axis=2)
order = np.argsort(distance, axis=1)  # order[m, 1]: nearest other marker

def write(positions, path):
    with open(path, "w") as f:
        f.write(header + "\n")
        for k in range(frames):
            f.write("%d,%.6f," % (table[k, 0], table[k, 1]) + ",".join("%.5f" % v for v in positions[k].ravel()) + "\n")

def run(*args):
    return subprocess.run([facedrive, *args], check=True, capture_output=True, text=True).stdout

def flagged(path):
    info = json.loads(run("info", path, "--json"))["cleaning"]
    mask = np.zeros((frames, markers), bool)
    index = {l: i for i, l in enumerate(labels)}
    for m in info["markers"]:
        for a, b in m["rejected"] + m["frozen"]:
            mask[a:b + 1, index[m["label"]]] = True
    for s in info["swap_spans"]:
        (a, b), = s["frames"]
        mask[a:b + 1, index[s["a"]]] = mask[a:b + 1, index[s["b"]]] = True
    return mask, info

def read_csv(path):
    rows = [l for l in open(path).read().splitlines() if not l.startswith("#")][1:]
    values = [[float(x) if x else np.nan for x in r.split(",")] for r in rows]
    return np.array(values)[:, 2:].reshape(frames, -1, 3)

def read_pc2(path):
    raw = open(path, "rb").read()
    points, samples = np.frombuffer(raw[16:20], "<i4")[0], np.frombuffer(raw[28:32], "<i4")[0]
    return np.frombuffer(raw[32:], "<f4").reshape(samples, points, 3)

rng = np.random.default_rng(2026)
slots = [40 + 85 * i for i in range(10)]  # fault starts: frames apart, so faults never overlap

def direction():
    d = rng.normal(size=3)
    return d / np.linalg.norm(d)

def spikes(size_mm, width):
    def inject(p, bad):
        for k in slots:
            m = rng.integers(markers)
            p[k:k + width, m] += size_mm / 10 * direction()
            bad[k:k + width, m] = True
    return inject

def swaps(neighbouring, length):
    def inject(p, bad):
        for k in slots:
            a = rng.integers(markers)
            b = order[a, 1] if neighbouring else order[a, rng.integers(markers // 2, markers)]
            p[k:k + length, [a, b]] = p[k:k + length, [b, a]]
            bad[k:k + length, [a, b]] = True
    return inject

def onto_another(length):  # the tracker gives a marker's label to another marker
    def inject(p, bad):
        for k in slots:
            a = rng.integers(markers)
            b = order[a, rng.integers(2, 6)]
            p[k:k + length, a] = p[k:k + length, b]
            bad[k:k + length, a] = True
    return inject

def slides(length, size_mm):  # drifts away, snaps back
    def inject(p, bad):
        for k in slots:
            m = rng.integers(markers)
            p[k:k + length, m] += np.linspace(0, size_mm / 10, length + 1)[1:, None] * direction()
            bad[k:k + length, m] = True
    return inject

def frozen(length):
    def inject(p, bad):
        for k in slots:
            m = rng.integers(markers)
            p[k + 1:k + 1 + length, m] = p[k, m]
            bad[k + 1:k + 1 + length, m] = True
    return inject

cases = [("clean take", lambda p, bad: None)]
cases += [("spike %g mm x%d" % (s, w), spikes(s, w)) for w in (1, 2) for s in (2, 3, 5, 10, 20)]
cases += [("swap %s, %d frames" % ("neighbours" if n else "distant", l), swaps(n, l)) for n in (True, False) for l in (1, 5, 20, 50)]
cases += [("onto another, 24 frames", onto_another(24)), ("slide 10 mm over 20", slides(20, 10)), ("slide 30 mm over 20", slides(20, 30))]
cases += [("frozen %d frames" % l, frozen(l)) for l in (10, 30, 60)]

glb = data + "/facecap_arkit/facecap.glb"
run("rig", "--mesh", glb, "--mocap", take, "--out", work + "/rig.json", "--quiet")
run("animate", "--rig", work + "/rig.json", "--mocap", take, "--out", work + "/clean.pc2", "--quiet", "--method", "biharmonic")
face = read_pc2(work + "/clean.pc2")
size = np.linalg.norm(face[0].max(0) - face[0].min(0))

def face_error(path, clean_mode):
    run("animate", "--rig", work + "/rig.json", "--mocap", path, "--out", work + "/f.pc2", "--quiet", "--method", "biharmonic", "--clean", clean_mode)
    return np.abs(read_pc2(work + "/f.pc2") - face).max() / size

print("%-26s %8s %8s %9s %9s %11s %11s" % ("fault", "caught", "false", "marker", "marker", "face max", "face max"))
print("%-26s %8s %8s %9s %9s %11s %11s" % ("", "", "rejects", "as is mm", "repair mm", "as is", "repaired"))
for name, inject in cases:
    p, bad = clean.copy(), np.zeros((frames, markers), bool)
    inject(p, bad)
    path = work + "/take.csv"
    write(p, path)
    mask, info = flagged(path)
    caught = (mask & bad).sum() / max(1, bad.sum())
    false = (mask & ~bad).sum() / (~bad).sum()
    run("convert", path, work + "/repaired.csv", "--clean", "repair", "--mocap-units", "cm")
    repaired = read_csv(work + "/repaired.csv")
    # The repaired take's samples against the clean one (those it keeps), the faulty take's as is.
    kept = ~np.isnan(repaired[..., 0])
    as_is = np.linalg.norm(p - clean, axis=2).max() * 10
    after = np.linalg.norm(repaired - clean, axis=2)[kept].max() * 10
    print("%-26s %7.1f%% %7.3f%% %9.2f %9.2f %11.4f %11.4f" % (name, 100 * caught if bad.any() else float("nan"), 100 * false, as_is, after,
                                                        face_error(path, "none"), face_error(path, "repair")), flush=True)
# Jitter: Gaussian noise on every marker, the figure info reports and repair's smoothing.
for sigma in (0.3, 0.5, 1.0):
    p = clean + rng.normal(scale=sigma / 10, size=clean.shape)
    path = work + "/take.csv"
    write(p, path)
    _, info = flagged(path)
    jitter = np.median([m["jitter_mm"] for m in info["markers"]])
    run("convert", path, work + "/repaired.csv", "--clean", "repair", "--mocap-units", "cm")
    repaired = read_csv(work + "/repaired.csv")
    print("jitter %.1f mm: reported %.2f mm (median marker); marker RMS error as is %.2f mm, repaired %.2f mm; face max as is %.4f, repaired %.4f" % (
        sigma, jitter, np.sqrt(((p - clean) ** 2).sum(2).mean()) * 10, np.sqrt(np.nanmean(((repaired - clean) ** 2).sum(2))) * 10,
        face_error(path, "none"), face_error(path, "repair")), flush=True)
print("face max: the largest vertex distance from the face animated from the clean take, over every frame, as a fraction of the face's size (%.3g)" % size)
PY
