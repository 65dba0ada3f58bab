#!/usr/bin/env python3
"""The peer users reach for: scipy's RBFInterpolator (multiquadric) on the same
per-frame problem as facedrive's `rbf` method (fit 60 feature displacements, evaluate
the displacement of every vertex), against `facedrive bench --method rbf` on the same
sizes, on the same machine, in one run.

    /usr/bin/python3 bench/scipy_peer.py [--vertices 10000,100000] [--features 60]
        [--frames 5] [--facedrive build/facedrive]

Needs numpy and scipy (Debian: python3-numpy python3-scipy). The vertices are points on
a face-sized ellipsoid cap, the features spread among them; the problem size, not the
shape, sets the cost of both. Positions only (no normals) on both sides."""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np
import scipy
from scipy.interpolate import RBFInterpolator


def face_points(count, rng):
    """Points on the front half of an ellipsoid 15 x 20 x 10 cm."""
    theta = rng.uniform(0.0, np.pi, count)
    phi = np.arccos(rng.uniform(-1.0, 1.0, count))
    return np.column_stack((7.5 * np.cos(theta) * np.sin(phi), 10.0 * np.cos(phi), 5.0 * np.sin(theta) * np.sin(phi)))


def scipy_frame_ms(vertices, features, frames, rng):
    """Median milliseconds of one frame: fit the feature displacements, evaluate all vertices."""
    centres = vertices[rng.choice(len(vertices), features, replace=False)]
    spacing = np.median(np.sort(np.linalg.norm(centres[:, None] - centres[None], axis=2), axis=1)[:, 1])
    times = []
    for _ in range(frames):
        displacement = rng.normal(0.0, 0.3, (features, 3))
        start = time.perf_counter()
        RBFInterpolator(centres, displacement, kernel="multiquadric", epsilon=1.0 / spacing)(vertices)
        times.append(1e3 * (time.perf_counter() - start))
    return statistics.median(times)


def facedrive_frame_ms(binary, vertices, features, frames):
    out = subprocess.run([binary, "bench", "--backend", "cpu", "--method", "rbf", "--no-normals", "--json",
                          "--vertices", str(vertices), "--features", str(features), "--frames", str(frames)],
                         check=True, capture_output=True, text=True).stdout
    row = json.loads(out.strip().splitlines()[-1])
    return row["frame_ms_median"], row["vertices"], row["threads"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vertices", default="10000,100000")
    parser.add_argument("--features", type=int, default=60)
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--facedrive", default=os.path.join(os.path.dirname(__file__), "..", "build", "facedrive"))
    args = parser.parse_args()
    if not os.path.exists(args.facedrive):
        sys.exit(f"{args.facedrive}: not found; build first (./scripts/build.sh) or pass --facedrive")
    rng = np.random.default_rng(1)
    print(f"scipy {scipy.__version__}, numpy {np.__version__}, {os.cpu_count()} CPUs; "
          f"facedrive: `bench --backend cpu --method rbf --no-normals`")
    print(f"{'vertices':>9} {'features':>8} {'scipy ms':>10} {'facedrive ms':>13} {'threads':>7} {'ratio':>8}")
    for requested in (int(v) for v in args.vertices.split(",")):
        ours, vertices, threads = facedrive_frame_ms(args.facedrive, requested, args.features, max(20, args.frames))
        theirs = scipy_frame_ms(face_points(vertices, rng), args.features, args.frames, rng)
        print(f"{vertices:>9} {args.features:>8} {theirs:>10.2f} {ours:>13.3f} {threads:>7} {theirs / ours:>7.0f}x")


if __name__ == "__main__":
    main()
