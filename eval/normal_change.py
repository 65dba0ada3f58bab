#!/usr/bin/env python3
"""How far a point cache turns the mesh's vertex normals away from the rest normals: the
lighting error of a glTF export without normal targets (a viewer lights the moving face
with the rest normals). Angles in degrees over every vertex of every frame: median, 95th
and 99th percentile, maximum; and the share of vertex-frames beyond 5 and 10 degrees.
Area-weighted normals of the triangles as the OBJ gives them (numpy).

    build/facedrive animate --rig RIG.json --mocap TAKE.csv --out take.pc2
    /usr/bin/python3 eval/normal_change.py MESH.obj take.pc2
"""
import sys

import numpy as np


def read_obj(path):
    vertices, triangles = [], []
    with open(path) as f:
        for line in f:
            fields = line.split()
            if not fields:
                continue
            if fields[0] == "v":
                vertices.append([float(x) for x in fields[1:4]])
            elif fields[0] == "f":
                corners = [int(c.split("/")[0]) for c in fields[1:]]
                corners = [c - 1 if c > 0 else len(vertices) + c for c in corners]
                triangles += [[corners[0], corners[i], corners[i + 1]] for i in range(1, len(corners) - 1)]
    return np.array(vertices), np.array(triangles)


def read_pc2(path):
    with open(path, "rb") as f:
        header = np.frombuffer(f.read(32), dtype="<i4", count=8, offset=0)
        points, samples = int(header[4]), int(header[7])  # after the 12-byte signature: version, points, start, rate, samples
        return np.frombuffer(f.read(), dtype="<f4").reshape(samples, points, 3).astype(np.float64)


def normals(positions, triangles):
    a, b, c = (positions[triangles[:, k]] for k in range(3))
    face = np.cross(b - a, c - a)
    n = np.zeros_like(positions)
    for k in range(3):
        np.add.at(n, triangles[:, k], face)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.where(length > 0, length, 1)


def main():
    vertices, triangles = read_obj(sys.argv[1])
    frames = read_pc2(sys.argv[2])
    rest = normals(vertices, triangles)
    angles = np.concatenate([np.degrees(np.arccos(np.clip(np.sum(normals(f, triangles) * rest, axis=1), -1, 1))) for f in frames])
    p = np.percentile(angles, [50, 95, 99])
    print(f"{len(frames)} frames, {len(vertices)} vertices: normal change (degrees) median {p[0]:.2f}, p95 {p[1]:.2f}, p99 {p[2]:.2f}, "
          f"max {angles.max():.1f}; beyond 5: {100 * np.mean(angles > 5):.2f}%, beyond 10: {100 * np.mean(angles > 10):.2f}%")


if __name__ == "__main__":
    main()
