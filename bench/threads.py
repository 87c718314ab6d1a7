#!/usr/bin/env python3
# Copyright (c) 2026 the skelhex authors
# SPDX-License-Identifier: GPL-3.0-or-later
"""1 thread against 2 threads, per stage, of `skelhex mesh` on a few models of ../shared/data.
The runs of the two thread counts alternate, so that a change in the machine's
load hits both; the table gives the median of each stage's seconds (from --stats) and the ratio.
Also checks that the written meshes are byte-identical whatever the thread count."""

import argparse
import hashlib
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MODELS = {
    "cactus": ("surfaces/cactus.obj", "skeletons/cactus.skel"),
    "dinopet": ("surfaces/dinopet.obj", "skeletons/dinopet.skel"),
    "big_buddy": ("surfaces/big_buddy.obj", "skeletons/big_buddy.skel"),
}
STAGES = ["projection", "untangling", "optimisation", "quality", "total"]


def run(skelhex: Path, data: Path, model: str, threads: int, work: Path):
    surface, skeleton = MODELS[model]
    mesh = work / f"{model}.{threads}.mesh"
    stats = work / f"{model}.{threads}.json"
    subprocess.run([str(skelhex), "mesh", str(data / surface), str(data / skeleton), "-o", str(mesh),
                    "--stats", str(stats), "--threads", str(threads)],
                   check=True, capture_output=True)
    report = json.loads(stats.read_text())
    seconds = {s["name"]: s["seconds"] for s in report["stages"]}
    seconds["total"] = report["seconds_total"]
    return seconds, hashlib.sha256(mesh.read_bytes()).hexdigest()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--skelhex", type=Path, default=ROOT / "build" / "skelhex")
    ap.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    ap.add_argument("--models", default="cactus,dinopet")
    ap.add_argument("--runs", type=int, default=5, help="runs per thread count and model")
    args = ap.parse_args()
    if not args.data.is_dir():
        print(f"no data folder {args.data}: nothing to measure")
        return 0
    print("| model | stage | 1 thread s | 2 threads s | 1 / 2 |")
    print("|---|---|---|---|---|")
    identical = True
    with tempfile.TemporaryDirectory() as tmp:
        for model in args.models.split(","):
            times = {1: [], 2: []}
            hashes = set()
            for _ in range(args.runs):
                for threads in (1, 2):
                    seconds, digest = run(args.skelhex, args.data, model, threads, Path(tmp))
                    times[threads].append(seconds)
                    hashes.add(digest)
            identical = identical and len(hashes) == 1
            for stage in STAGES:
                one = statistics.median(t[stage] for t in times[1])
                two = statistics.median(t[stage] for t in times[2])
                print(f"| {model} | {stage} | {one:.3f} | {two:.3f} | {one / two:.2f} |")
    print(f"\nmeshes identical across thread counts: {'yes' if identical else 'NO'}")
    return 0 if identical else 1


if __name__ == "__main__":
    sys.exit(main())
