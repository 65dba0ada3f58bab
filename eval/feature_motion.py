#!/usr/bin/env python3
"""How far each feature vertex of a rig moves from the rest mesh over a point cache:
median, 95th percentile and maximum over the frames, in mesh units. Shows where a take
moves the face (docs/CLI.md, `--stabilize auto`), where there is no ground truth.

    build/facedrive animate --rig RIG.json --mocap TAKE.csv --out take.pc2
    /usr/bin/python3 eval/feature_motion.py RIG.json take.pc2 [--features Chin,ForeHead_M]
"""
import argparse
import json
import math
import os
import struct


def obj_vertices(path):
    with open(path) as f:
        return [tuple(map(float, l.split()[1:4])) for l in f if l.startswith("v ")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rig")
    parser.add_argument("pc2")
    parser.add_argument("--features", help="comma-separated names (default: all)")
    args = parser.parse_args()
    rig = json.load(open(args.rig))
    rest = obj_vertices(os.path.join(os.path.dirname(os.path.abspath(args.rig)), rig["mesh"]))
    with open(args.pc2, "rb") as f:
        data = f.read()
    _, _, count, _, _, frames = struct.unpack_from("<12siiffi", data)
    if count != len(rest):
        raise SystemExit(f"{args.pc2}: {count} vertices, the rig's mesh has {len(rest)}")
    names = args.features.split(",") if args.features else list(rig["features"])
    for name in names:
        v = rig["features"][name]
        moves = sorted(math.dist(struct.unpack_from("<3f", data, 32 + 12 * (count * k + v)), rest[v]) for k in range(frames))
        print(f"{name:20s} median {moves[len(moves) // 2]:.3f}  p95 {moves[int(0.95 * (len(moves) - 1))]:.3f}  max {moves[-1]:.3f}")


if __name__ == "__main__":
    main()
