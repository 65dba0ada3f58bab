#!/usr/bin/env python3
"""Rigs with a random subset of a rig's features, and the capture columns they keep: the
generalisation check of docs/FIDELITY.md (the features left out become ordinary vertices,
judged against the truth like every other).

    /usr/bin/python3 eval/feature_subsets.py ../shared/data/facecap_dev OUT [--keep 45] [--seeds 0,1,2]
    build/facedrive eval --rig OUT/rig0.json --mocap OUT/markers0.csv \\
        --truth ../shared/data/facecap_dev/truth.pc2 --method all --stabilize none
"""
import argparse
import json
import os
import random


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data", help="folder with rig.json, markers.csv and the mesh")
    parser.add_argument("out")
    parser.add_argument("--keep", type=int, default=45)
    parser.add_argument("--seeds", default="0,1,2")
    args = parser.parse_args()
    rig = json.load(open(os.path.join(args.data, "rig.json")))
    names = sorted(rig["features"])
    lines = open(os.path.join(args.data, "markers.csv")).read().splitlines()
    comments = [l for l in lines if l.startswith("#")]
    rows = [l for l in lines if not l.startswith("#")]
    header = rows[0].split(",")
    os.makedirs(args.out, exist_ok=True)
    for seed in (int(s) for s in args.seeds.split(",")):
        random.seed(seed)
        keep = set(random.sample(names, args.keep))
        subset = dict(rig)
        subset["features"] = {k: v for k, v in rig["features"].items() if k in keep}
        subset["mesh"] = os.path.abspath(os.path.join(args.data, rig["mesh"]))
        subset["stabilize"] = [s for s in rig.get("stabilize", []) if s in keep]
        json.dump(subset, open(os.path.join(args.out, f"rig{seed}.json"), "w"), indent=1)
        columns = [i for i, h in enumerate(header) if i < 2 or h.rsplit("_", 1)[0] in keep]
        with open(os.path.join(args.out, f"markers{seed}.csv"), "w") as f:
            for c in comments:
                f.write(c + "\n")
            for row in rows:
                fields = row.split(",")
                f.write(",".join(fields[i] for i in columns) + "\n")
        print(f"seed {seed}: kept {len(subset['features'])} features -> rig{seed}.json, markers{seed}.csv")


if __name__ == "__main__":
    main()
