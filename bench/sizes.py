#!/usr/bin/python3
# Copyright (c) 2026 the skelhex authors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Quality, fidelity and cost of `skelhex mesh` against the size of the mesh.

Runs CACTUS, DINOPET, ARMADILLO, BIG BUDDY and two synthetic shapes at the default size, at
about 8 and about 64 times its hex count (and CACTUS at about a million hexes), and every model
that has a mesh of the paper in reference_hex/lmps16/ at that mesh's hex count, beside that
mesh's own figures. Every output is measured by `hexcheck --surface`; the table (hexes, min /
mean SJ, mean and Hausdorff distance, time, hexes per second, peak RSS and its part beyond the
surface's) goes to bench/sizes.md, every raw number to bench/sizes.json.

The size is set with `--hexes N` when `skelhex mesh --help` lists it, else with the nearest
`-l` (each level is 8 times the hexes of the one below). Python 3 standard library only:

    /usr/bin/python3 bench/sizes.py                          # every row (long: minutes)
    /usr/bin/python3 bench/sizes.py --rows cactus:8x,torus   # some rows, e.g. to check
    /usr/bin/python3 bench/sizes.py --rows 'lmps16:*' --out /tmp/sizes

A row name is MODEL:SIZE (SIZE one of default, 8x, 64x, 1M, lmps16); a bare MODEL selects its
rows, `lmps16:*` the rows at the reference meshes' counts. One program runs at a time, under
`nice`.
"""

from __future__ import annotations

import argparse
import datetime
import fnmatch
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_models as rm  # noqa: E402  (run_measured, machine_info, REFERENCES)

REPO = rm.REPO

# (name, surface, skeleton) relative to the data folder.
MODELS = {
    "cactus": ("surfaces/cactus.obj", "skeletons/cactus.skel"),
    "dinopet": ("surfaces/dinopet.obj", "skeletons/dinopet.skel"),
    "armadillo": ("surfaces/armadillo.obj", "skeletons/armadillo.skel"),
    "big_buddy": ("surfaces/big_buddy.obj", "skeletons/big_buddy.skel"),
    "dinosaur": ("surfaces/dinosaur.obj", "skeletons/dinosaur.skel"),
    "santa": ("surfaces/derived/santa_in_skel_frame.obj", "skeletons/santa_edited.skel"),
    "block": ("surfaces/derived/block_hexboundary.obj", "skeletons/block.skel"),
    "rockerarm": ("surfaces/rockerarm.obj", None),
    "clef": ("surfaces/derived/clef_hexboundary.obj", None),
    "torus": ("synthetic/torus.obj", "synthetic/torus.skel"),
    "tree3": ("synthetic/tree3.obj", "synthetic/tree3.skel"),
}
SIZED_MODELS = ("cactus", "dinopet", "armadillo", "big_buddy", "torus", "tree3")
FACTORS = {"default": 1, "8x": 8, "64x": 64}
MILLION = ("cactus", 1_000_000)
DEFAULT_LEVEL = 2

# The issue's targets on cost.
TARGET_GROWTH = 1.5         # time per hex at 64x over time per hex at 8x
TARGET_RATE = 10_000        # hexes per second, for meshes of at least RATE_FROM hexes
RATE_FROM = 100_000
TARGET_KB_PER_HEX = 1.0     # peak RSS beyond the surface's, per hex
MILLION_SECONDS = 120
MILLION_MB = 2048


def log(msg: str) -> None:
    print(f"[{datetime.datetime.now().strftime('%H:%M:%S')}] {msg}", file=sys.stderr, flush=True)


class Runner:
    def __init__(self, args):
        self.args = args
        self.work: Path = args.work
        self.skelhex = self.work / "skelhex"
        shutil.copy2(args.skelhex, self.skelhex)
        help_text = rm.capture([str(self.skelhex), "mesh", "--help"])
        self.has_hexes = "--hexes" in help_text
        self.default_hexes: dict[str, int] = {}
        self.surface_kb: dict[str, int] = {}

    def hexcheck(self, mesh: Path, surface: Path | None, tag: str) -> dict:
        cmd = [self.args.python, str(self.args.hexcheck), str(mesh), "--json", "-", "-q",
               "--min-sj", "0"]
        if surface is not None:
            cmd += ["--surface", str(surface)]
        env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
        r = rm.run_measured(cmd, self.work / f"{tag}.hexcheck", self.args.nice,
                            self.args.timeout, env)
        try:
            rep = json.loads(Path(r["stdout"]).read_text())
        except (OSError, ValueError):
            return {"error": f"hexcheck rc {r['rc']}: {rm.tail(r['stderr'], 3)}"}
        sj = rep.get("scaled_jacobian", {})
        out = {"hexes": rep.get("mesh", {}).get("hexahedra"), "min_sj": sj.get("min"),
               "mean_sj": sj.get("mean"), "inverted": sj.get("inverted"),
               "valid": rep.get("valid")}
        fid = rep.get("fidelity")
        if fid:
            h2s, s2h = fid.get("hex_to_surface", {}), fid.get("surface_to_hex", {})
            out["mean_rel"] = max(h2s.get("mean_rel", 0.0), s2h.get("mean_rel", 0.0))
            out["hausdorff_rel"] = fid.get("hausdorff_rel")
        return out

    def surface_peak_kb(self, model: str) -> int | None:
        """Peak RSS of reading the surface, repairing it and building its index (`check`)."""
        if model not in self.surface_kb:
            surface, skeleton = MODELS[model]
            cmd = [str(self.skelhex), "-q", "check", str(self.args.data / surface)]
            if skeleton:
                cmd.append(str(self.args.data / skeleton))
            r = rm.run_measured(cmd, self.work / f"{model}.surface", self.args.nice,
                                self.args.timeout)
            self.surface_kb[model] = r["peak_rss_kb"]
        return self.surface_kb[model]

    def size_arguments(self, model: str, target: int | None) -> tuple[list[str], str]:
        """The arguments that ask for about `target` hexes (None: the default size)."""
        if target is None:
            return [], "default"
        if self.has_hexes:
            return ["--hexes", str(target)], f"--hexes {target}"
        base = self.default_hexes.get(model)
        if not base:
            return [], "default"
        level = DEFAULT_LEVEL + round(math.log(target / base, 8))
        level = min(max(level, 0), 5)
        return ["-l", str(level)], f"-l {level}"

    def run(self, model: str, size: str, target: int | None, reference: dict | None = None):
        surface_rel, skeleton_rel = MODELS[model]
        surface = self.args.data / surface_rel
        tag = f"{model}-{size}"
        size_args, asked = self.size_arguments(model, target)
        out = self.work / f"{tag}.mesh"
        cmd = [str(self.skelhex), "-q", "mesh", str(surface)]
        if skeleton_rel:
            cmd.append(str(self.args.data / skeleton_rel))
        cmd += ["-o", str(out), "--stats", str(self.work / f"{tag}.json")] + size_args
        walls, peaks, rc = [], [], None
        for i in range(self.args.repeat):
            log(f"{tag}: skelhex mesh {asked} (run {i + 1}/{self.args.repeat})")
            r = rm.run_measured(cmd, self.work / f"{tag}.run{i}", self.args.nice,
                                self.args.timeout)
            rc = r["rc"]
            walls.append(r["wall_s"])
            peaks.append(r["peak_rss_kb"])
            if rc not in (0, 4):
                break
        row = {"model": model, "size": size, "target": target, "asked": asked, "rc": rc,
               "cmd": cmd, "wall_s": statistics.median(walls), "walls": walls,
               "peak_rss_kb": max(p for p in peaks if p is not None) if peaks else None,
               "surface_rss_kb": self.surface_peak_kb(model), "reference": reference}
        if rc in (0, 4) and out.exists():
            log(f"{tag}: hexcheck")
            row["hexcheck"] = self.hexcheck(out, surface, tag)
            hexes = row["hexcheck"].get("hexes")
            if size == "default" and hexes:
                self.default_hexes[model] = hexes
            if not self.args.keep_meshes:
                out.unlink()
        else:
            row["error"] = f"rc {rc}: {rm.tail(self.work / f'{tag}.run0.err', 3)}"
        return row


def lmps16_references(args) -> list[tuple[str, str, Path | None]]:
    """(model, file, surface for the distance or None) of every mesh in reference_hex/lmps16/."""
    refs = []
    for rel, model, _method, surface_rel, _note in rm.REFERENCES:
        if rel.startswith("lmps16/") and model in MODELS:
            surface = args.data / surface_rel if surface_rel else None
            refs.append((model, rel, surface))
    return refs


def selected(name: str, patterns: list[str]) -> bool:
    if not patterns:
        return True
    model = name.split(":")[0]
    return any(fnmatch.fnmatch(name, p) or p == model for p in patterns)


def pct(v):
    return "–" if v is None else f"{100 * v:.3f} %"


def num(v, spec=".3f"):
    return "–" if v is None else format(v, spec)


def derived(row: dict) -> dict:
    hc = row.get("hexcheck", {})
    hexes = hc.get("hexes")
    wall = row.get("wall_s")
    d = {"hexes": hexes, "rate": hexes / wall if hexes and wall else None}
    peak, base = row.get("peak_rss_kb"), row.get("surface_rss_kb")
    d["peak_mb"] = peak / 1024 if peak else None
    d["kb_per_hex"] = (peak - base) / hexes if peak and base and hexes else None
    return d


def checks(rows: list[dict]) -> list[str]:
    """The cost targets, one line each."""
    lines = []
    by = {(r["model"], r["size"]): r for r in rows}
    for model in SIZED_MODELS:
        a, b = by.get((model, "8x")), by.get((model, "64x"))
        if not a or not b:
            continue
        da, db = derived(a), derived(b)
        if da["hexes"] and db["hexes"]:
            growth = (b["wall_s"] / db["hexes"]) / (a["wall_s"] / da["hexes"])
            lines.append(f"{model}: time per hex at 64x / at 8x = {growth:.2f} "
                         f"({'ok' if growth <= TARGET_GROWTH else 'MISSED'}, target "
                         f"<= {TARGET_GROWTH})")
    for r in rows:
        d = derived(r)
        name = f"{r['model']}:{r['size']}"
        if d["hexes"] and d["hexes"] >= RATE_FROM and d["rate"]:
            ok = d["rate"] >= TARGET_RATE
            lines.append(f"{name}: {d['rate']:.0f} hexes/s ({'ok' if ok else 'MISSED'}, target "
                         f">= {TARGET_RATE} from {RATE_FROM} hexes)")
        if d["kb_per_hex"] is not None and d["hexes"] >= RATE_FROM:
            ok = d["kb_per_hex"] <= TARGET_KB_PER_HEX
            lines.append(f"{name}: {d['kb_per_hex']:.2f} KB per hex beyond the surface "
                         f"({'ok' if ok else 'MISSED'}, target <= {TARGET_KB_PER_HEX})")
        if r["size"] == "1M" and d["peak_mb"]:
            ok = r["wall_s"] <= MILLION_SECONDS and d["peak_mb"] <= MILLION_MB
            lines.append(f"{name}: {d['hexes']} hexes in {r['wall_s']:.1f} s, "
                         f"{d['peak_mb']:.0f} MB ({'ok' if ok else 'MISSED'}, target "
                         f"<= {MILLION_SECONDS} s and {MILLION_MB} MB)")
        hc = r.get("hexcheck", {})
        if hc and not hc.get("valid"):
            lines.append(f"{name}: INVALID by hexcheck --min-sj 0")
    return lines


def write_markdown(path: Path, res: dict) -> None:
    m = res["machine"]
    out = [
        "# Sizes: quality, fidelity and cost against the mesh's size",
        "",
        f"Made by `{res['command']}` on {m['date_utc']}, commit `{m['git_commit'][:12]}` "
        f"({m['nproc']} cores, {m['cpu_model']}, load {m['loadavg_at_start'][0]:.1f} at the "
        f"start). Sizes set by {'`--hexes`' if res['has_hexes'] else 'the nearest `-l`'}. "
        "Quality and distances are hexcheck's on the written mesh against the input surface "
        "(distances relative to its bounding-box diagonal); time is the median wall time of "
        f"{res['repeat']} run(s) under `nice`, peak RSS the largest (`wait4`); beyond surface: "
        "peak RSS less that of `skelhex check` on the same inputs, per hex. Each 'lmps16' row "
        "is meshed at the count of the paper's mesh, whose own figures follow it.",
        "",
        "| model | size | asked | hexes | min / mean SJ | mean distance | Hausdorff | time | "
        "hexes/s | peak RSS | beyond surface, per hex |",
        "|---|---|---|---:|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in res["rows"]:
        hc = r.get("hexcheck", {})
        d = derived(r)
        if "error" in r:
            out.append(f"| {r['model']} | {r['size']} | {r['asked']} | {r['error']} |"
                       " | | | | | | |")
            continue
        out.append(
            f"| {r['model']} | {r['size']} | {r['asked']} | {d['hexes']} | "
            f"{num(hc.get('min_sj'))} / {num(hc.get('mean_sj'))} | {pct(hc.get('mean_rel'))} | "
            f"{pct(hc.get('hausdorff_rel'))} | {r['wall_s']:.1f} s | {num(d['rate'], '.0f')} | "
            f"{num(d['peak_mb'], '.0f')} MB | {num(d['kb_per_hex'], '.2f')} KB |")
        ref = r.get("reference")
        if ref:
            rh = ref.get("hexcheck", {})
            out.append(
                f"| {r['model']} | paper's mesh | `{ref['file']}` | {rh.get('hexes')} | "
                f"{num(rh.get('min_sj'))} / {num(rh.get('mean_sj'))} | {pct(rh.get('mean_rel'))} |"
                f" {pct(rh.get('hausdorff_rel'))} | | | | |")
    out += ["", "## Cost targets", ""] + [f"- {line}" for line in res["checks"]] + [""]
    path.write_text("\n".join(out))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", type=Path, default=REPO.parent / "shared" / "data")
    ap.add_argument("--skelhex", type=Path, default=REPO / "build" / "skelhex")
    ap.add_argument("--hexcheck", type=Path, default=REPO.parent / "shared" / "tools" / "hexcheck")
    ap.add_argument("--python", default="/usr/bin/python3", help="interpreter for hexcheck")
    ap.add_argument("--rows", default="", help="comma-separated MODEL:SIZE patterns (all rows)")
    ap.add_argument("--repeat", type=int, default=1, help="runs per row; the median time")
    ap.add_argument("--work", type=Path, default=None, help="folder for outputs and logs")
    ap.add_argument("--keep-meshes", action="store_true")
    ap.add_argument("--out", type=Path, default=REPO / "bench", help="folder of sizes.md/json")
    ap.add_argument("--nice", type=int, default=10)
    ap.add_argument("--timeout", type=float, default=1800)
    args = ap.parse_args()
    if not args.data.is_dir():
        print(f"sizes.py: no data folder at {args.data}; nothing to do", file=sys.stderr)
        return 0
    if not args.skelhex.exists() or not args.hexcheck.exists():
        print(f"sizes.py: needs {args.skelhex} and {args.hexcheck}", file=sys.stderr)
        return 1
    args.work = args.work or Path(tempfile.mkdtemp(prefix="skelhex-sizes-"))
    args.work.mkdir(parents=True, exist_ok=True)
    log(f"work folder {args.work}")
    patterns = [p for p in args.rows.split(",") if p]
    runner = Runner(args)
    rows = []

    def default_count(model):
        if model not in runner.default_hexes:
            row = runner.run(model, "default", None)
            if selected(f"{model}:default", patterns):
                rows.append(row)
        return runner.default_hexes.get(model)

    for model in SIZED_MODELS:
        wanted = [s for s in FACTORS if selected(f"{model}:{s}", patterns)]
        if model == MILLION[0] and selected(f"{model}:1M", patterns):
            wanted.append("1M")
        if not wanted:
            continue
        base = default_count(model)
        for size in wanted:
            if size == "default":
                continue
            target = MILLION[1] if size == "1M" else (base or 0) * FACTORS[size]
            rows.append(runner.run(model, size, target))
    for model, rel, surface in lmps16_references(args):
        size = "lmps16" + ("-graded" if "graded" in rel else "")
        if not selected(f"{model}:{size}", patterns) and not selected(f"lmps16:{size}", patterns)\
                and "lmps16:*" not in patterns:
            continue
        ref_mesh = args.data / "reference_hex" / rel
        log(f"{model}: hexcheck of {rel}")
        ref = {"file": rel, "hexcheck": runner.hexcheck(ref_mesh, surface, f"ref-{model}-{size}")}
        target = ref["hexcheck"].get("hexes")
        if not runner.has_hexes:
            default_count(model)
        rows.append(runner.run(model, size, target, ref))

    res = {"command": "/usr/bin/python3 bench/sizes.py" + (f" --rows {args.rows}" if args.rows
                                                           else ""),
           "machine": rm.machine_info(runner.skelhex, args.skelhex), "has_hexes": runner.has_hexes,
           "repeat": args.repeat, "rows": rows}
    res["checks"] = checks(rows)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "sizes.json").write_text(json.dumps(res, indent=1, default=str))
    write_markdown(args.out / "sizes.md", res)
    for line in res["checks"]:
        log(line)
    log(f"wrote {args.out / 'sizes.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
