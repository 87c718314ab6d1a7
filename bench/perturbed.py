#!/usr/bin/python3
# Copyright (c) 2026 the skelhex authors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Robustness of `skelhex mesh` to noise in the given skeleton.

Every model of ../shared/data that comes with a skeleton (the 7 real pairs and the 8 synthetic
shapes) is meshed once as given and once per seed with its skeleton perturbed: every radius
scaled by a factor drawn in [1 - a, 1 + a] and every node moved by up to a / 10 of its radius
along each axis (a = --amplitude, default 0.1). A published skeleton is no more exact than that,
so a result that holds only for the exact file is luck. The script reports, per model, the
validity of every run (exit code and skelhex's own report, which agrees with hexcheck; see
run_models.py) and the spread of the minimum and mean scaled Jacobian and of the distance to the
surface over the seeds. It exits with 1 when some run is invalid.

    /usr/bin/python3 bench/perturbed.py [--seeds 1,2,3] [--amplitude 0.1] [--models cactus,...]

Python 3 standard library only; deterministic (the perturbation of a seed is the same on every
machine). Writes a Markdown table to stdout, or to --out.
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

MODELS = [
    ("armadillo", "surfaces/armadillo.obj", "skeletons/armadillo.skel"),
    ("big_buddy", "surfaces/big_buddy.obj", "skeletons/big_buddy.skel"),
    ("cactus", "surfaces/cactus.obj", "skeletons/cactus.skel"),
    ("dinopet", "surfaces/dinopet.obj", "skeletons/dinopet.skel"),
    ("dinosaur", "surfaces/dinosaur.obj", "skeletons/dinosaur.skel"),
    ("santa", "surfaces/derived/santa_in_skel_frame.obj", "skeletons/santa_edited.skel"),
    ("block", "surfaces/derived/block_hexboundary.obj", "skeletons/block.skel"),
] + [
    (s, f"synthetic/{s}.obj", f"synthetic/{s}.skel")
    for s in ("star3", "star4", "star6", "torus", "pretzel2", "tree3", "humanoid", "cone")
]


def perturb(text: str, seed: int, amplitude: float) -> str:
    """The .skel text with every node line's position and radius perturbed."""
    rng = random.Random(seed)
    out = []
    for line in text.splitlines():
        fields = line.split()
        if len(fields) >= 6 and fields[0].isdigit():
            x, y, z, r = (float(f) for f in fields[1:5])
            shift = [amplitude / 10 * r * rng.uniform(-1, 1) for _ in range(3)]
            r *= 1 + amplitude * rng.uniform(-1, 1)
            fields[1:5] = [f"{v:.9g}" for v in (x + shift[0], y + shift[1], z + shift[2], r)]
            line = " ".join(fields)
        out.append(line)
    return "\n".join(out) + "\n"


def mesh(skelhex: Path, surface: Path, skeleton: Path, work: Path, tag: str) -> dict:
    out, stats = work / f"{tag}.mesh", work / f"{tag}.json"
    run = subprocess.run([str(skelhex), "-q", "mesh", str(surface), str(skeleton), "-o", str(out),
                          "--stats", str(stats)], capture_output=True, text=True)
    record = {"rc": run.returncode}
    if stats.exists():
        s = json.loads(stats.read_text())
        record.update(valid=bool(s["valid"]), min_sj=s["scaled_jacobian"]["min"],
                      mean_sj=s["scaled_jacobian"]["mean"],
                      mean_dist=100 * s["distance"]["mean_rel"],
                      hausdorff=100 * s["distance"]["hausdorff_rel"],
                      seconds=s["seconds_total"])
    else:
        record.update(valid=False, error=run.stderr.strip().splitlines()[-1:])
    return record


def spread(values: list[float], spec: str) -> str:
    return f"{min(values):{spec}} / {statistics.median(values):{spec}} / {max(values):{spec}}"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=REPO.parent / "shared" / "data")
    ap.add_argument("--skelhex", type=Path, default=REPO / "build" / "skelhex")
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--amplitude", type=float, default=0.1)
    ap.add_argument("--models", default="", help="comma-separated subset")
    ap.add_argument("--out", type=Path, default=None, help="write the table here")
    args = ap.parse_args()
    if not args.data.is_dir():
        print(f"skipped: {args.data} not found")
        return 0
    seeds = [int(s) for s in args.seeds.split(",") if s]
    chosen = set(m for m in args.models.split(",") if m)
    lines = [f"Perturbed skeletons: radii x [1 - {args.amplitude}, 1 + {args.amplitude}], nodes "
             f"moved by up to {args.amplitude / 10} r per axis; seeds {args.seeds}. Per model: "
             "as given, then min / median / max over the seeds.", "",
             "| model | runs valid | min SJ as given | min SJ | mean SJ | mean dist % | "
             "Hausdorff % | seconds |", "|---|---|---|---|---|---|---|---|"]
    all_valid = True
    with tempfile.TemporaryDirectory(prefix="skelhex_perturbed_") as tmp:
        work = Path(tmp)
        for name, surface, skeleton in MODELS:
            if chosen and name not in chosen:
                continue
            given = mesh(args.skelhex, args.data / surface, args.data / skeleton, work, name)
            runs = []
            for seed in seeds:
                noisy = work / f"{name}.{seed}.skel"
                noisy.write_text(perturb((args.data / skeleton).read_text(), seed, args.amplitude))
                runs.append(mesh(args.skelhex, args.data / surface, noisy, work, f"{name}.{seed}"))
            ok = [r for r in runs if r["rc"] == 0 and r["valid"]]
            all_valid = all_valid and len(ok) == len(runs) and given["rc"] == 0
            print(f"{name}: {len(ok)}/{len(runs)} valid", file=sys.stderr)
            if not ok:
                lines.append(f"| {name} | 0 / {len(runs)} | | | | | | |")
                continue
            lines.append(
                f"| {name} | {len(ok)} / {len(runs)} | {given.get('min_sj', float('nan')):.3f} | "
                f"{spread([r['min_sj'] for r in ok], '.3f')} | "
                f"{spread([r['mean_sj'] for r in ok], '.3f')} | "
                f"{spread([r['mean_dist'] for r in ok], '.3f')} | "
                f"{spread([r['hausdorff'] for r in ok], '.2f')} | "
                f"{spread([r['seconds'] for r in ok], '.2f')} |")
    table = "\n".join(lines) + "\n"
    if args.out:
        args.out.write_text(table)
    print(table)
    return 0 if all_valid else 1


if __name__ == "__main__":
    sys.exit(main())
