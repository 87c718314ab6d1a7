#!/usr/bin/python3
# Copyright (c) 2026 the skelhex authors
# SPDX-License-Identifier: GPL-3.0-or-later
"""End-to-end benchmark of `skelhex mesh` on every model of ../shared/data.

For each model it runs `skelhex mesh SURFACE [SKELETON] -o OUT.mesh --stats OUT.json`, takes the
median wall time (total and per stage) and the peak RSS over the runs, measures the output with
the independent checker `hexcheck` and with `skelhex quality` (and flags any disagreement on the
minimum scaled Jacobian or on the inverted count), recomputes the figures of the reference meshes
in reference_hex/ with hexcheck, and writes bench/results.json and bench/results.md.

Python 3 standard library only. Run it with /usr/bin/python3 from anywhere:

    /usr/bin/python3 bench/run_models.py                 # full run (several minutes)
    /usr/bin/python3 bench/run_models.py --quick         # one run per model
    /usr/bin/python3 bench/run_models.py --models cactus,torus --quick --no-references

Only one program runs at a time (skelhex, then hexcheck, then skelhex quality), under `nice`.
"""

from __future__ import annotations

import argparse
import datetime
import hashlib
import json
import os
import platform
import re
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

# ------------------------------------------------------------------------------------------------
# The paper's figures. Livesu, Muntoni, Puppo, Scateni, "Skeleton-driven Adaptive Hexahedral
# Meshing of Tubular Shapes", Pacific Graphics 2016 (CGF 35(7)), text in ../shared/paper/:
# Table 1, rows "Ours": input triangles, output hexahedra, average / minimum scaled Jacobian,
# average distance from the input surface (Metro). The table has no time column; the only
# times the paper gives are in Section 7 ("The running times of our method vary from 1.5 seconds
# for a simple shape like CACTUS to approximately 1 minute for a complex shape like WARRIOR",
# single-threaded, MacBook Air 1.7 GHz Core i5, 4 GB) -> PAPER_TIME_ANCHORS.
# ROCKERARM: the extracted text of the table prints ".90/.06" on the clean row but ".917.10"
# (probably ".91/.16") on its garbled copy; the published rockerarm.mesh has .911/.156. The
# clean row is used here as printed.
PAPER_TABLE1 = {
    #  model        tris     hexes   avg SJ  min SJ  avg dist
    "ARMADILLO": (331000, 4000, 0.88, 0.21, 3.7e-5),
    "BIG BUDDY": (27000, 15000, 0.90, 0.32, 4.5e-5),
    "BLOCK": (5000, 4000, 0.81, 0.36, 8.7e-6),
    "CACTUS": (11000, 4000, 0.92, 0.52, 2.1e-6),
    "CLEF": (3000, 2000, 0.86, 0.29, 2.9e-5),
    "DINOPET": (9000, 18000, 0.92, 0.18, 5.3e-5),
    "DINOSAUR": (47000, 9000, 0.91, 0.41, 4.7e-5),
    "FERTILITY": (33000, 20000, 0.90, 0.50, 2.6e-5),
    "OCTOPUS": (66000, 5000, 0.88, 0.11, 4.4e-4),
    "ROCKERARM": (20000, 19000, 0.90, 0.06, 6.2e-5),
    "SANTA": (13000, 26000, 0.94, 0.37, 2.2e-4),
    "BLOOD VESSEL": (60000, 5000, 0.88, 0.32, 9.0e-4),
    "WARRIOR": (27000, 19000, 0.90, 0.29, 8.7e-5),
}
# (model, seconds) from Section 7 of the paper, see above.
PAPER_TIME_ANCHORS = (("CACTUS", 1.5), ("WARRIOR", 60.0))

# The project's targets (checked per model; see results.md for the time budget).
TARGET_AVG_SJ = 0.85
TARGET_MEAN_DIST_REL = 0.003      # 0.3 % of the surface's bbox diagonal
TARGET_HAUSDORFF_REL = 0.03       # 3 %
TARGET_TIME_FRACTION = 0.2        # at most 1/5 of the paper's time
TARGET_PEAK_RSS_KB = 1024 * 1024  # 1 GiB
SJ_TOLERANCE = 1e-6               # hexcheck vs skelhex quality

# ------------------------------------------------------------------------------------------------
# Models: (name, surface, skeleton or None for automatic extraction, Table 1 row or None, group).
# Paths relative to the data folder; see its README, "Ready-made test cases".
MODELS = [
    ("armadillo", "surfaces/armadillo.obj", "skeletons/armadillo.skel", "ARMADILLO", "real"),
    ("big_buddy", "surfaces/big_buddy.obj", "skeletons/big_buddy.skel", "BIG BUDDY", "real"),
    ("cactus", "surfaces/cactus.obj", "skeletons/cactus.skel", "CACTUS", "real"),
    ("dinopet", "surfaces/dinopet.obj", "skeletons/dinopet.skel", "DINOPET", "real"),
    ("dinosaur", "surfaces/dinosaur.obj", "skeletons/dinosaur.skel", "DINOSAUR", "real"),
    ("santa", "surfaces/derived/santa_in_skel_frame.obj", "skeletons/santa_edited.skel", "SANTA",
     "real"),
    ("block", "surfaces/derived/block_hexboundary.obj", "skeletons/block.skel", "BLOCK", "real"),
] + [
    (s, f"synthetic/{s}.obj", f"synthetic/{s}.skel", None, "synthetic")
    for s in ("star3", "star4", "star6", "torus", "pretzel2", "tree3", "humanoid", "cone")
] + [
    ("rockerarm", "surfaces/rockerarm.obj", None, "ROCKERARM", "extracted"),
    ("clef", "surfaces/derived/clef_hexboundary.obj", None, "CLEF", "extracted"),
]

# Reference meshes: (file under reference_hex/, model, method, surface for the distance or None,
# note). The surface is given only where the data README says the mesh is in the frame of that
# surface; the other meshes are reported with SJ only.
REFERENCES = [
    ("lmps16/armadillo.mesh", "armadillo", "LMPS16", "surfaces/armadillo.obj",
     "same frame as armadillo.obj (fit scale 0.995, < 2 deg)"),
    ("lmps16/big_buddy.mesh", "big_buddy", "LMPS16", None, "other frame (121.709 p + t)"),
    ("lmps16/block.mesh", "block", "LMPS16", "surfaces/derived/block_hexboundary.obj",
     "frame of block.skel; the surface is this mesh's own boundary, so the distance is ~0 by "
     "construction"),
    ("lmps16/cactus.mesh", "cactus", "LMPS16", None, "other frame (axes permuted)"),
    ("lmps16/clef.mesh", "clef", "LMPS16", "surfaces/derived/clef_hexboundary.obj",
     "the surface is this mesh's own boundary, so the distance is ~0 by construction"),
    ("lmps16/dinopet.mesh", "dinopet", "LMPS16", "surfaces/dinopet.obj",
     "same frame as dinopet.obj"),
    ("lmps16/dinopet_graded.mesh", "dinopet", "LMPS16 graded", None,
     "other frame (21.174 p + t); has NaN vertices and tangled hexes"),
    ("lmps16/dinosaur.mesh", "dinosaur", "LMPS16", None, "other frame (45.824 p + t)"),
    ("lmps16/dinosaur_graded.mesh", "dinosaur", "LMPS16 graded", None,
     "other frame (21.060 p + t)"),
    ("lmps16/rockerarm.mesh", "rockerarm", "LMPS16", None, "other frame (axes permuted, ~4 deg)"),
    ("lmps16/santa.mesh", "santa", "LMPS16", None, "1000 x the frame of santa_edited.skel"),
    ("competitors/rockerarm_li12.mesh", "rockerarm", "Li et al. 2012 (frame field)", None,
     "own frame"),
    ("competitors/rockerarm_huang14.mesh", "rockerarm", "Huang et al. 2014 (l1 polycube)", None,
     "own frame"),
    ("competitors/rockerarm_fang16.mesh", "rockerarm", "Fang et al. 2016 (polycube)", None,
     "own frame"),
    ("competitors/rockerarm_fu16.mesh", "rockerarm", "Fu et al. 2016 (polycube)", None,
     "own frame"),
    ("competitors/rockerarm_gao16.mesh", "rockerarm", "Gao et al. 2016 (gen. sweeping)", None,
     "own frame"),
    ("competitors/armadillo_livesu15.mesh", "armadillo", "PolyCut + Livesu et al. 2015", None,
     "own frame"),
    ("competitors/block_livesu15.mesh", "block", "PolyCut + Livesu et al. 2015", None,
     "own frame"),
]

VARIANTS = {"default": [], "no-scaling": ["--no-resolution-scaling"], "extracted": []}
# Variants that leave the skeleton out, so that skelhex extracts one: run on the models that have
# a skeleton only (the others are extracted in every variant).
EXTRACTING_VARIANTS = {"extracted"}


# ------------------------------------------------------------------------------------------------
def log(msg: str) -> None:
    print(f"[{datetime.datetime.now().strftime('%H:%M:%S')}] {msg}", file=sys.stderr, flush=True)


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def capture(cmd: list[str], cwd: Path | None = None) -> str:
    try:
        return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=60).stdout
    except (OSError, subprocess.SubprocessError):
        return ""


def run_measured(cmd: list[str], log_prefix: Path, nice: int, timeout: float,
                 env: dict | None = None) -> dict:
    """Runs cmd under `nice`, stdout/stderr to log_prefix.{out,err}; returns rc, wall time and the
    child's own peak RSS (os.wait4, kB)."""
    out_path, err_path = Path(f"{log_prefix}.out"), Path(f"{log_prefix}.err")
    load = os.getloadavg()[0]
    with open(out_path, "wb") as out, open(err_path, "wb") as err:
        t0 = time.perf_counter()
        proc = subprocess.Popen(cmd, stdout=out, stderr=err, env=env,
                                preexec_fn=(lambda: os.nice(nice)) if nice else None)
        rusage = None
        deadline = t0 + timeout
        timed_out = False
        while True:
            pid, status, rusage = os.wait4(proc.pid, os.WNOHANG)
            if pid == proc.pid:
                break
            if time.perf_counter() > deadline:
                proc.kill()
                timed_out = True
                pid, status, rusage = os.wait4(proc.pid, 0)
                break
            time.sleep(0.01)
        wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    return {
        "cmd": cmd, "rc": proc.returncode, "timed_out": timed_out, "wall_s": wall,
        "peak_rss_kb": rusage.ru_maxrss if rusage else None, "loadavg_1min_before": load,
        "stdout": str(out_path), "stderr": str(err_path),
    }


def tail(path: str, n: int = 8) -> str:
    try:
        return "\n".join(Path(path).read_text(errors="replace").splitlines()[-n:])
    except OSError:
        return ""


def count_triangles(path: Path) -> int | None:
    """Triangles of an OBJ (polygons fanned) or OFF surface."""
    try:
        if path.suffix.lower() == ".obj":
            n = 0
            with open(path, errors="replace") as f:
                for line in f:
                    if line.startswith("f "):
                        n += max(0, len(line.split()) - 3)
            return n
        if path.suffix.lower() == ".off":
            with open(path, errors="replace") as f:
                words = []
                for line in f:
                    line = line.split("#")[0]
                    words += line.split()
                    if len(words) >= 4:
                        break
            return int(words[2]) if words[0].upper().endswith("OFF") else int(words[1])
    except (OSError, ValueError, IndexError):
        return None
    return None


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def machine_info(skelhex: Path, build_skelhex: Path) -> dict:
    cpu = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem_kb = None
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal"):
                mem_kb = int(line.split()[1])
    except (OSError, ValueError):
        pass
    dirty = capture(["git", "status", "--porcelain", "--untracked-files=no"], cwd=REPO).strip()
    st = build_skelhex.stat()
    return {
        "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC"),
        "hostname": platform.node(),
        "nproc": os.cpu_count(),
        "cpu_model": cpu,
        "mem_total_mb": round(mem_kb / 1024) if mem_kb else None,
        "kernel": platform.release(),
        "python": platform.python_version(),
        "loadavg_at_start": os.getloadavg(),
        "skelhex_version": capture([str(skelhex), "--version"]).strip(),
        "skelhex_binary": str(build_skelhex),
        "skelhex_binary_mtime_utc": datetime.datetime.fromtimestamp(
            st.st_mtime, datetime.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC"),
        "skelhex_binary_sha256": sha256(skelhex),
        "git_commit": capture(["git", "rev-parse", "HEAD"], cwd=REPO).strip(),
        "git_commit_subject": capture(["git", "log", "-1", "--format=%s"], cwd=REPO).strip(),
        "git_tracked_files_modified": len(dirty.splitlines()) if dirty else 0,
    }


# ------------------------------------------------------------------------------------------------
class Bench:
    def __init__(self, args):
        self.args = args
        self.data = args.data
        self.work = args.work
        self.notes: list[str] = []
        self.bugs: list[str] = []

    # -- external measurements -------------------------------------------------------------
    def hexcheck(self, mesh: Path, surface: Path | None, tag: str) -> dict:
        if not self.args.hexcheck.exists():
            return {"error": f"hexcheck not found at {self.args.hexcheck}"}
        cmd = [self.args.python, str(self.args.hexcheck), str(mesh), "--json", "-", "-q",
               "--samples", str(self.args.samples)]
        if surface is not None:
            cmd += ["--surface", str(surface)]
        env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
        r = run_measured(cmd, self.work / f"{tag}.hexcheck", self.args.nice, self.args.timeout, env)
        res = {"rc": r["rc"], "wall_s": r["wall_s"], "cmd": cmd}
        try:
            rep = json.loads(Path(r["stdout"]).read_text())
        except (OSError, ValueError) as e:
            res["error"] = f"hexcheck rc {r['rc']}, no JSON ({e}): {tail(r['stderr'], 3)}"
            return res
        sj = rep.get("scaled_jacobian", {})
        res.update({
            "hexes": rep.get("mesh", {}).get("hexahedra"),
            "vertices": rep.get("mesh", {}).get("vertices"),
            "min_sj": sj.get("min"), "avg_sj": sj.get("mean"), "inverted": sj.get("inverted"),
            "negative": sj.get("negative"), "degenerate": sj.get("degenerate"),
            "valid": rep.get("valid"), "errors": rep.get("errors", []),
            "warnings": rep.get("warnings", []),
            "boundary_genus": rep.get("topology", {}).get("boundary", {}).get("genus"),
            "components": rep.get("topology", {}).get("components"),
        })
        fid = rep.get("fidelity")
        if fid:
            h2s, s2h = fid.get("hex_to_surface", {}), fid.get("surface_to_hex", {})
            res.update({
                "surface_triangles": fid.get("surface_triangles"),
                "mean_rel_hex_to_surface": h2s.get("mean_rel"),
                "mean_rel_surface_to_hex": s2h.get("mean_rel"),
                # the larger of the two one-sided means, as skelhex quality's mean_rel
                "mean_rel": max(h2s.get("mean_rel", 0.0), s2h.get("mean_rel", 0.0)),
                "hausdorff_rel": fid.get("hausdorff_rel"),
                "volume_rel_difference": fid.get("volume_rel_difference"),
            })
        return res

    def skelhex_quality(self, mesh: Path, surface: Path | None, tag: str) -> dict:
        out = self.work / f"{tag}.quality.json"
        cmd = [str(self.args.skelhex_copy), "quality", str(mesh), "--json", str(out)]
        if surface is not None:
            cmd += ["--surface", str(surface), "--samples", str(self.args.samples)]
        r = run_measured(cmd, self.work / f"{tag}.quality", self.args.nice, self.args.timeout)
        res = {"rc": r["rc"], "wall_s": r["wall_s"], "cmd": cmd}
        if r["rc"] < 0:
            self.bugs.append(f"`skelhex quality` on {mesh.name} died with signal {-r['rc']}: "
                             f"{tail(r['stderr'], 3)}")
        try:
            rep = json.loads(out.read_text())
        except (OSError, ValueError) as e:
            res["error"] = f"skelhex quality rc {r['rc']}, no JSON ({e}): {tail(r['stderr'], 3)}"
            return res
        sj = rep.get("scaled_jacobian", {})
        dist = rep.get("distance", {})
        res.update({
            "hexes": rep.get("hexes"), "min_sj": sj.get("min"), "avg_sj": sj.get("mean"),
            "inverted": sj.get("inverted"), "valid": rep.get("valid"),
            "mean_rel": dist.get("mean_rel"), "hausdorff_rel": dist.get("hausdorff_rel"),
            "max_edge_ratio": rep.get("edges", {}).get("max_edge_ratio"),
        })
        return res

    @staticmethod
    def compare(hc: dict, q: dict) -> list[str]:
        """Disagreements between hexcheck and skelhex quality (min SJ > 1e-6, inverted, hexes)."""
        if "min_sj" not in hc or "min_sj" not in q:
            return ["cannot compare: " + (hc.get("error") or q.get("error") or "missing data")]
        out = []
        a, b = hc.get("min_sj"), q.get("min_sj")
        if a is None or b is None or not abs(a - b) <= SJ_TOLERANCE:
            out.append(f"min SJ hexcheck {a} vs skelhex quality {b}")
        if hc.get("inverted") != q.get("inverted"):
            out.append(f"inverted hexcheck {hc.get('inverted')} vs skelhex quality "
                       f"{q.get('inverted')}")
        if hc.get("hexes") != q.get("hexes"):
            out.append(f"hexes hexcheck {hc.get('hexes')} vs skelhex quality {q.get('hexes')}")
        if hc.get("valid") != q.get("valid"):
            out.append(f"valid hexcheck {hc.get('valid')} vs skelhex quality {q.get('valid')} "
                       f"(hexcheck errors: {hc.get('errors')}, warnings: {hc.get('warnings')})")
        return out

    # -- one model ------------------------------------------------------------------------
    def run_model(self, name, surface_rel, skeleton_rel, paper_key, group, variant) -> dict:
        if variant in EXTRACTING_VARIANTS:
            skeleton_rel = None
        surface = self.data / surface_rel
        skeleton = self.data / skeleton_rel if skeleton_rel else None
        n_runs = (self.args.repeat if name in self.args.timing_models else self.args.repeat_others)
        tag = f"{name}.{variant}"
        out_mesh, out_stats = self.work / f"{tag}.mesh", self.work / f"{tag}.stats.json"
        cmd = [str(self.args.skelhex_copy), "mesh", str(surface)]
        if skeleton:
            cmd.append(str(skeleton))
        cmd += ["-o", str(out_mesh), "--stats", str(out_stats)] + VARIANTS[variant]
        rec = {
            "model": name, "variant": variant, "group": group, "paper_row": paper_key,
            "surface": surface_rel, "skeleton": skeleton_rel,
            "input_triangles": count_triangles(surface), "runs": [],
        }
        for i in range(n_runs):
            for p in (out_mesh, out_stats):
                p.unlink(missing_ok=True)
            log(f"{tag}: run {i + 1}/{n_runs}")
            r = run_measured(cmd, self.work / f"{tag}.run{i}", self.args.nice, self.args.timeout)
            try:
                r["stats"] = json.loads(out_stats.read_text())
            except (OSError, ValueError):
                r["stats"] = None
            # rc 4 = written, but some hex has SJ <= --min-sj (default 0): still measured.
            if r["rc"] not in (0, 4) or r["timed_out"] or not out_mesh.exists():
                r["stderr_tail"] = tail(r["stderr"])
                if r["rc"] < 0:
                    self.bugs.append(f"`skelhex mesh` on {tag} died with signal {-r['rc']}: "
                                     f"{tail(r['stderr'], 3)}")
            rec["runs"].append(r)
            log(f"{tag}: rc {r['rc']}, {r['wall_s']:.2f} s, {r['peak_rss_kb'] / 1024:.0f} MB")
            if r["rc"] not in (0, 4) or r["timed_out"]:
                break
        rec["cmd"] = cmd
        ok_runs = [r for r in rec["runs"] if r["rc"] in (0, 4) and not r["timed_out"]]
        rec["ok"] = bool(ok_runs) and out_mesh.exists()
        if not rec["ok"]:
            last = rec["runs"][-1]
            rec["failure"] = ("timed out" if last["timed_out"] else f"rc {last['rc']}") + \
                ": " + tail(last["stderr"], 4)
            return rec
        # timing: medians over the successful runs
        rec["wall_s_median"] = median([r["wall_s"] for r in ok_runs])
        rec["wall_s_all"] = [r["wall_s"] for r in ok_runs]
        rec["stats_seconds_total_median"] = median(
            [(r["stats"] or {}).get("seconds_total") for r in ok_runs])
        rec["peak_rss_kb_max"] = max(r["peak_rss_kb"] or 0 for r in ok_runs)
        stage_names: list[str] = []
        for r in ok_runs:
            for s in (r["stats"] or {}).get("stages", []):
                if s.get("name") not in stage_names:
                    stage_names.append(s.get("name"))
        rec["stages"] = []
        for sn in stage_names:
            secs = [next((s.get("seconds") for s in (r["stats"] or {}).get("stages", [])
                          if s.get("name") == sn), None) for r in ok_runs]
            mems = [next((s.get("peak_rss_mb") for s in (r["stats"] or {}).get("stages", [])
                          if s.get("name") == sn), None) for r in ok_runs]
            summ = next((s.get("summary") for s in (ok_runs[-1]["stats"] or {}).get("stages", [])
                         if s.get("name") == sn), None)
            rec["stages"].append({"name": sn, "seconds_median": median(secs),
                                  "peak_rss_mb_max": max([m for m in mems if m is not None],
                                                         default=None),
                                  "summary": summ})
        st = ok_runs[-1]["stats"] or {}
        sj = st.get("scaled_jacobian", {})
        rec["stats_last_run"] = {
            "hexes": st.get("hexes"), "points": st.get("points"), "min_sj": sj.get("min"),
            "avg_sj": sj.get("mean"), "inverted": sj.get("inverted"), "valid": st.get("valid"),
            "mean_rel": st.get("distance", {}).get("mean_rel"),
            "hausdorff_rel": st.get("distance", {}).get("hausdorff_rel"),
            "skeleton": st.get("skeleton"), "structure": st.get("structure"),
        }
        # determinism across repeated runs
        sigs = {((r["stats"] or {}).get("hexes"),
                 (r["stats"] or {}).get("scaled_jacobian", {}).get("min")) for r in ok_runs}
        rec["deterministic"] = len(sigs) == 1
        if not rec["deterministic"]:
            self.notes.append(f"{tag}: repeated runs gave different outputs {sorted(sigs)}")
        if st and st.get("stages") is None:
            self.bugs.append(f"{tag}: the stats JSON has no stages list")
        # measurements of the (last) output
        log(f"{tag}: hexcheck")
        rec["hexcheck"] = self.hexcheck(out_mesh, surface, tag)
        log(f"{tag}: skelhex quality")
        rec["quality"] = self.skelhex_quality(out_mesh, surface, tag)
        rec["disagreements"] = self.compare(rec["hexcheck"], rec["quality"])
        # the mesher's own --stats against hexcheck (file written with finite precision)
        hc = rec["hexcheck"]
        rec["stats_vs_hexcheck"] = []
        if "min_sj" in hc and sj.get("min") is not None and hc["min_sj"] is not None:
            if abs(sj["min"] - hc["min_sj"]) > SJ_TOLERANCE:
                rec["stats_vs_hexcheck"].append(
                    f"min SJ --stats {sj['min']} vs hexcheck {hc['min_sj']}")
            if sj.get("inverted") != hc.get("inverted"):
                rec["stats_vs_hexcheck"].append(
                    f"inverted --stats {sj.get('inverted')} vs hexcheck {hc.get('inverted')}")
            if st.get("hexes") != hc.get("hexes"):
                rec["stats_vs_hexcheck"].append(
                    f"hexes --stats {st.get('hexes')} vs hexcheck {hc.get('hexes')}")
        if not self.args.keep_meshes:
            out_mesh.unlink(missing_ok=True)
        return rec

    def run_reference(self, rel, model, method, surface_rel, note) -> dict:
        mesh = self.data / "reference_hex" / rel
        surface = self.data / surface_rel if surface_rel else None
        tag = "ref." + rel.replace("/", ".").removesuffix(".mesh")
        log(f"reference {rel}")
        rec = {"file": rel, "model": model, "method": method, "surface": surface_rel,
               "frame_note": note}
        rec["hexcheck"] = self.hexcheck(mesh, surface, tag)
        rec["quality"] = self.skelhex_quality(mesh, None, tag)  # SJ cross-check only
        rec["disagreements"] = self.compare(rec["hexcheck"], rec["quality"])
        return rec


# ------------------------------------------------------------------------------------------------
def interpolate_paper_time(size: float | None, basis: str) -> float | None:
    """The paper's time for a model of this size: linear between its two reported times (CACTUS
    1.5 s, WARRIOR ~60 s) in the Table 1 size (output hexes or input triangles), clamped to
    [1.5 s, 60 s] since the paper says its times vary between these two."""
    if size is None:
        return None
    idx = 1 if basis == "hexes" else 0
    (m0, t0), (m1, t1) = PAPER_TIME_ANCHORS
    s0, s1 = PAPER_TABLE1[m0][idx], PAPER_TABLE1[m1][idx]
    t = t0 + (size - s0) * (t1 - t0) / (s1 - s0)
    return min(max(t, t0), t1)


def evaluate_targets(rec: dict, basis: str) -> dict:
    hc = rec.get("hexcheck", {})
    paper = PAPER_TABLE1.get(rec["paper_row"]) if rec["paper_row"] else None
    if paper:
        size = paper[1] if basis == "hexes" else paper[0]
        size_src = f"Table 1 {'hexes' if basis == 'hexes' else 'triangles'}"
    else:
        size = hc.get("hexes") if basis == "hexes" else rec.get("input_triangles")
        size_src = f"our {'output hexes' if basis == 'hexes' else 'input triangles'}"
    paper_time = interpolate_paper_time(size, basis)
    budget = paper_time * TARGET_TIME_FRACTION if paper_time else None

    def chk(value, ok):
        return None if value is None else bool(ok)

    t = {
        "min_sj_ge_paper": chk(hc.get("min_sj") if paper else None,
                               paper and hc.get("min_sj") is not None
                               and hc["min_sj"] >= paper[3]),
        "avg_sj_ge_0.85": chk(hc.get("avg_sj"), (hc.get("avg_sj") or 0) >= TARGET_AVG_SJ),
        "mean_dist_le_0.3pct": chk(hc.get("mean_rel"),
                                   (hc.get("mean_rel") or 1) <= TARGET_MEAN_DIST_REL),
        "hausdorff_le_3pct": chk(hc.get("hausdorff_rel"),
                                 (hc.get("hausdorff_rel") or 1) <= TARGET_HAUSDORFF_REL),
        "valid": chk(hc.get("valid"), hc.get("valid")),
        "time_le_budget": chk(rec.get("wall_s_median") if budget else None,
                              budget and (rec.get("wall_s_median") or 1e9) <= budget),
        "peak_rss_lt_1GiB": chk(rec.get("peak_rss_kb_max"),
                                (rec.get("peak_rss_kb_max") or 1e12) < TARGET_PEAK_RSS_KB),
    }
    checked = [v for v in t.values() if v is not None]
    return {"checks": t, "all_pass": bool(checked) and all(checked),
            "paper_time_estimate_s": paper_time, "time_budget_s": budget,
            "time_budget_size": size, "time_budget_size_source": size_src}


# ------------------------------------------------------------------------------------------------
def fmt(v, spec=".3f", none="–"):
    if v is None:
        return none
    if isinstance(v, bool):
        return "yes" if v else "no"
    return format(v, spec)


def pct(v):
    return fmt(v * 100 if v is not None else None, ".3f")


def pf(v):
    return "–" if v is None else ("pass" if v else "**FAIL**")


def kilo(n):
    if n is None:
        return "–"
    return f"{n / 1000:.0f}K" if n >= 1000 else str(n)


def merge_stage_orders(lists: list[list[str]]) -> list[str]:
    """Union of stage-name lists that keeps the pipeline order: a new name goes right after the
    name that precedes it in its own list."""
    out: list[str] = []
    for names in lists:
        prev = None
        for n in names:
            if n not in out:
                out.insert(out.index(prev) + 1 if prev in out else 0, n)
            prev = n
    return out


def write_markdown(path: Path, res: dict) -> None:
    m, a = res["machine"], res["settings"]
    L = []
    L.append("# skelhex end-to-end benchmark on ../shared/data\n")
    L.append(f"Generated by `bench/run_models.py` on {m['date_utc']} with:\n")
    L.append(f"    {res['command']}\n")
    L.append(
        f"Machine: {m['cpu_model']}, {m['nproc']} cores (shared with other builds; 1-min load "
        f"average {m['loadavg_at_start'][0]:.2f} at start, "
        f"{m.get('loadavg_at_end', [float('nan')])[0]:.2f} at the end), "
        f"{m['mem_total_mb']} MB RAM, "
        f"Linux {m['kernel']}. `{m['skelhex_version']}`, binary `{m['skelhex_binary']}` built "
        f"{m['skelhex_binary_mtime_utc']} (sha256 {m['skelhex_binary_sha256'][:12]}), "
        "repository at "
        f"commit {m['git_commit'][:10]} (\"{m['git_commit_subject']}\"), "
        f"{m['git_tracked_files_modified']} tracked files modified in the working tree at the time "
        "(the binary may include uncommitted work). The binary was copied before the first run "
        "so that every run used the same one.\n")
    rep_models = ", ".join(a["timing_models"])
    L.append(
        f"Runs per model: {a['repeat']} for {rep_models}, {a['repeat_others']} for the others "
        "(the timing model is repeated; the others are run fewer times to keep the full run short "
        "on a shared 2-core machine). Times are medians of the wall time of "
        "`skelhex mesh` (end to end: reading, meshing, its own quality report, writing), under "
        f"`nice -n {a['nice']}`; peak RSS is the maximum over the runs (`wait4` of the process). "
        "Quality and distance columns are hexcheck's, on the written `.mesh` against the input "
        f"surface ({a['samples']} samples per side); \"mean dist\" is the larger of the two "
        "one-sided mean distances, both distances are relative to the bbox diagonal of the "
        "surface.\n")
    for n in res["notes"]:
        L.append(f"- Note: {n}")
    if res["notes"]:
        L.append("")

    # main table
    L.append("## Results per model\n")
    L.append("| model | variant | skeleton | input tris | hexes | min SJ | avg SJ | inverted | "
             "largest edge ratio | mean dist % | Hausdorff % | valid | time s (runs) | "
             "peak RSS MB | paper Table 1: hexes, min/avg SJ | "
             "LMPS16 mesh (recomputed): hexes, min/avg SJ (largest edge ratio) | "
             "other meshes (recomputed): hexes, min/avg SJ (largest edge ratio) |")
    L.append("|" + "---|" * 17)
    refs_by_model: dict[str, list] = {}
    for r in res["references"]:
        refs_by_model.setdefault(r["model"], []).append(r)

    def ref_cell(refs):
        cells = []
        for r in refs:
            hc = r["hexcheck"]
            if "min_sj" not in hc:
                cells.append(f"{r['file']}: error")
                continue
            s = f"{kilo(hc['hexes'])} {hc['min_sj']:.3f}/{hc['avg_sj']:.3f}"
            ratio = r.get("quality", {}).get("max_edge_ratio")
            if ratio is not None:
                s += f" (edge ratio {ratio:.0f})"
            if hc.get("inverted"):
                s += f" ({hc['inverted']} inv.)"
            cells.append(s)
        return "; ".join(cells) if cells else "–"

    for rec in res["models"]:
        paper = PAPER_TABLE1.get(rec["paper_row"]) if rec["paper_row"] else None
        pcell = (f"{kilo(paper[1])}, {paper[3]:.2f}/{paper[2]:.2f}" if paper else "–")
        refs = refs_by_model.get(rec["model"], [])
        own = [r for r in refs if r["method"] == "LMPS16"]
        other = [r for r in refs if r["method"] != "LMPS16"]
        others_cell = "; ".join(
            f"{r['method']}: {ref_cell([r])}" for r in other) if other else "–"
        skel = "extracted" if rec["skeleton"] is None else "given"
        if not rec.get("ok"):
            why = " ".join(rec.get("failure", "").split())[:120].replace("|", "/")
            L.append(f"| {rec['model']} | {rec['variant']} | {skel} | {rec['input_triangles']} | "
                     f"**failed**: {why} |" +
                     " |" * 11 + f" {pcell} | {ref_cell(own)} | {others_cell} |")
            continue
        hc = rec["hexcheck"]
        nruns = len(rec["wall_s_all"])
        L.append(
            f"| {rec['model']} | {rec['variant']} | {skel} | {rec['input_triangles']} | "
            f"{fmt(hc.get('hexes'), 'd')} | {fmt(hc.get('min_sj'))} | {fmt(hc.get('avg_sj'))} | "
            f"{fmt(hc.get('inverted'), 'd')} | "
            f"{fmt(rec.get('quality', {}).get('max_edge_ratio'), '.1f')} | "
            f"{pct(hc.get('mean_rel'))} | "
            f"{pct(hc.get('hausdorff_rel'))} | {fmt(hc.get('valid'))} | "
            f"{rec['wall_s_median']:.2f} ({nruns}) | {rec['peak_rss_kb_max'] / 1024:.0f} | "
            f"{pcell} | {ref_cell(own)} | {others_cell} |")
    L.append("")
    reps = [f"{rec['model']} ({rec['variant']}): " +
            ", ".join(f"{t:.2f}" for t in rec["wall_s_all"])
            for rec in res["models"] if rec.get("ok") and len(rec["wall_s_all"]) > 1]
    if reps:
        L.append("Wall times of every run of the repeated models, s: " + "; ".join(reps) + ".\n")
    L.append("Table 1 of the paper prints avg/min SJ; shown here as min/avg like the other "
             "columns. The paper's average distances (Table 1, absolute, Metro) are in "
             "results.json; they "
             "are not comparable with the relative distances above.\n")

    # targets
    L.append("## Targets\n")
    L.append(
        f"min SJ >= the paper's (Table 1; models of the paper only), avg SJ >= {TARGET_AVG_SJ}, "
        f"mean dist <= {TARGET_MEAN_DIST_REL * 100:.1f} %, Hausdorff <= "
        f"{TARGET_HAUSDORFF_REL * 100:.0f} %, hexcheck valid, time <= 1/5 of the paper's time, "
        "peak RSS < 1 GiB. The paper reports only two times (Sec. 7: 1.5 s for CACTUS, about "
        "1 minute for WARRIOR); the paper's time for another model is interpolated linearly "
        f"between these two in the {a['time_basis']} of Table 1 (CACTUS "
        f"{kilo(PAPER_TABLE1['CACTUS'][1 if a['time_basis'] == 'hexes' else 0])}, WARRIOR "
        f"{kilo(PAPER_TABLE1['WARRIOR'][1 if a['time_basis'] == 'hexes' else 0])}) and clamped "
        "to [1.5 s, 60 s], the range the paper states; for models not in Table 1 our own "
        f"{'output hex count' if a['time_basis'] == 'hexes' else 'input triangle count'} is "
        "used. So the CACTUS budget is 0.3 s.\n")
    L.append("| model | variant | min SJ >= paper | avg SJ >= .85 | mean <= .3 % | "
             "Hausdorff <= 3 % | valid | time (budget s) | RSS < 1 GiB | all |")
    L.append("|" + "---|" * 10)
    for rec in res["models"]:
        if not rec.get("ok"):
            L.append(f"| {rec['model']} | {rec['variant']} |" + " **FAIL** |" * 8)
            continue
        t = rec["targets"]
        c = t["checks"]
        paper = PAPER_TABLE1.get(rec["paper_row"]) if rec["paper_row"] else None
        minsj = pf(c["min_sj_ge_paper"]) + (f" ({paper[3]:.2f})" if paper else "")
        L.append(
            f"| {rec['model']} | {rec['variant']} | {minsj} | {pf(c['avg_sj_ge_0.85'])} | "
            f"{pf(c['mean_dist_le_0.3pct'])} | {pf(c['hausdorff_le_3pct'])} | {pf(c['valid'])} | "
            f"{pf(c['time_le_budget'])} ({fmt(t['time_budget_s'], '.2f')}) | "
            f"{pf(c['peak_rss_lt_1GiB'])} | {pf(t['all_pass'])} |")
    L.append("")

    # stages
    stage_names = merge_stage_orders([[s["name"] for s in rec.get("stages", [])]
                                      for rec in res["models"]])
    L.append("## Time per stage (median seconds, from `--stats`)\n")
    L.append("`seconds_total` is the mesher's own total; \"wall - quality\" leaves out its final "
             "quality report (SJ, topology and the sampled distance to the surface), which "
             "`skelhex mesh` always computes.\n")
    L.append("| model | variant | " + " | ".join(stage_names) +
             " | seconds_total | wall | wall - quality |")
    L.append("|" + "---|" * (len(stage_names) + 5))
    for rec in res["models"]:
        if not rec.get("ok"):
            continue
        by = {s["name"]: s["seconds_median"] for s in rec["stages"]}
        tot = rec.get("stats_seconds_total_median")
        L.append(f"| {rec['model']} | {rec['variant']} | " +
                 " | ".join(fmt(by.get(n), ".3f") for n in stage_names) +
                 f" | {fmt(tot, '.2f')} | {rec['wall_s_median']:.2f} | "
                 f"{fmt(rec['wall_s_median'] - by['quality'] if 'quality' in by else None, '.2f')}"
                 " |")
    L.append("")

    # cross-check
    L.append("## hexcheck vs `skelhex quality`\n")
    L.append(f"Disagreement = |min SJ difference| > {SJ_TOLERANCE:g}, or a different inverted "
             "count, hex count or validity verdict. Outputs are measured by both with the "
             "surface; reference meshes by "
             "`skelhex quality` without the surface (SJ only).\n")
    dis = [(rec["model"] + " (" + rec["variant"] + ")", d) for rec in res["models"]
           for d in rec.get("disagreements", [])]
    dis += [("reference " + r["file"], d) for r in res["references"] for d in r["disagreements"]]
    if dis:
        for who, d in dis:
            L.append(f"- **{who}**: {d}")
    else:
        L.append("No disagreement on any output or reference mesh.")
    sd = [(rec["model"], d) for rec in res["models"] for d in rec.get("stats_vs_hexcheck", [])]
    if sd:
        L.append("\n`skelhex mesh --stats` vs hexcheck on the written file:")
        for who, d in sd:
            L.append(f"- {who}: {d}")
    dd = []
    for rec in res["models"]:
        hc, q = rec.get("hexcheck", {}), rec.get("quality", {})
        if hc.get("mean_rel") is not None and q.get("mean_rel") is not None:
            dd.append(f"{rec['model']} {hc['mean_rel'] * 100:.3f}/{q['mean_rel'] * 100:.3f}, "
                      f"{hc['hausdorff_rel'] * 100:.2f}/{q['hausdorff_rel'] * 100:.2f}")
    if dd:
        L.append("\nDistances, hexcheck/skelhex quality (mean %, Hausdorff %; both sampled, so "
                 "small differences are expected): " + "; ".join(dd) + ".")
    L.append("")

    # references
    L.append("## Reference meshes (recomputed with hexcheck)\n")
    L.append("Distances only where the data README says the mesh is in the frame of the "
             "surface; otherwise SJ only.\n")
    L.append("| file | model | method | hexes | min SJ | avg SJ | inverted | valid | "
             "mean dist % | Hausdorff % | frame / note |")
    L.append("|" + "---|" * 11)
    for r in res["references"]:
        hc = r["hexcheck"]
        if "min_sj" not in hc:
            L.append(f"| {r['file']} | {r['model']} | {r['method']} | error: "
                     f"{hc.get('error', '')} |" + " |" * 7)
            continue
        L.append(
            f"| {r['file']} | {r['model']} | {r['method']} | {hc['hexes']} | "
            f"{fmt(hc['min_sj'])} | {fmt(hc['avg_sj'])} | {hc['inverted']} | "
            f"{fmt(hc['valid'])} | {pct(hc.get('mean_rel'))} | {pct(hc.get('hausdorff_rel'))} | "
            f"{r['frame_note']} |")
    L.append("")
    if res["bugs"]:
        L.append("## Problems noticed\n")
        for b in res["bugs"]:
            L.append(f"- {b}")
        L.append("")
    path.write_text("\n".join(L))


# ------------------------------------------------------------------------------------------------
def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", type=Path, default=None,
                    help="the shared data folder (default: ../shared/data from the repository "
                         "root)")
    ap.add_argument("--skelhex", type=Path, default=REPO / "build" / "skelhex",
                    help="skelhex binary (default: build/skelhex); copied to --work first")
    ap.add_argument("--hexcheck", type=Path, default=REPO.parent / "shared" / "tools" / "hexcheck")
    ap.add_argument("--python", default="/usr/bin/python3", help="interpreter for hexcheck")
    ap.add_argument("--models", default="", help="comma-separated subset of: " +
                    ",".join(m[0] for m in MODELS))
    ap.add_argument("--repeat", type=int, default=5,
                    help="runs of each timing model (default 5)")
    ap.add_argument("--timing-models", default="cactus",
                    help="models repeated --repeat times (default: cactus)")
    ap.add_argument("--repeat-others", type=int, default=3,
                    help="runs of every other model (default 3: a median, on a shared machine)")
    ap.add_argument("--quick", action="store_true", help="1 run of every model")
    ap.add_argument("--variants", default="default,no-scaling",
                    help="comma-separated: default, no-scaling (= skelhex mesh "
                         "--no-resolution-scaling; skipped with a note when unsupported), "
                         "extracted (the models that have a skeleton, run without it)")
    ap.add_argument("--no-references", action="store_true", help="skip reference_hex/")
    ap.add_argument("--samples", type=int, default=200000,
                    help="distance samples per side for hexcheck and skelhex quality")
    ap.add_argument("--time-basis", choices=("hexes", "triangles"), default="hexes",
                    help="size used to interpolate the paper's time between CACTUS and WARRIOR")
    ap.add_argument("--work", type=Path, default=None,
                    help="folder for outputs and logs (default: a new temporary folder, kept)")
    ap.add_argument("--keep-meshes", action="store_true", help="keep the output .mesh files")
    ap.add_argument("--out", type=Path, default=REPO / "bench",
                    help="where results.json and results.md go (default: bench/)")
    ap.add_argument("--nice", type=int, default=10, help="niceness of every child (default 10)")
    ap.add_argument("--timeout", type=float, default=900, help="seconds per program run")
    args = ap.parse_args()

    if args.data is None:
        args.data = REPO.parent / "shared" / "data"
        if not args.data.is_dir():
            print(f"run_models.py: no data folder at {args.data}; nothing to benchmark "
                  "(give --data DIR)", file=sys.stderr)
            return 0
    if not args.data.is_dir():
        print(f"run_models.py: --data {args.data} is not a folder", file=sys.stderr)
        return 2
    args.data = args.data.resolve()
    if not args.skelhex.exists():
        print(f"run_models.py: no skelhex binary at {args.skelhex}", file=sys.stderr)
        return 2
    if args.quick:
        args.repeat = args.repeat_others = 1
    args.timing_models = [s for s in args.timing_models.split(",") if s]
    names = [m[0] for m in MODELS]
    selected = [s for s in args.models.split(",") if s] or names
    unknown = [s for s in selected if s not in names]
    if unknown:
        print(f"run_models.py: unknown model(s) {unknown}; known: {names}", file=sys.stderr)
        return 2
    variants = [v for v in args.variants.split(",") if v]
    bad = [v for v in variants if v not in VARIANTS]
    if bad:
        print(f"run_models.py: unknown variant(s) {bad}; known: {list(VARIANTS)}",
              file=sys.stderr)
        return 2

    args.work = Path(args.work) if args.work else Path(tempfile.mkdtemp(prefix="skelhex-bench-"))
    args.work.mkdir(parents=True, exist_ok=True)
    args.work = args.work.resolve()
    log(f"work folder {args.work}")
    args.skelhex = args.skelhex.resolve()
    args.skelhex_copy = args.work / "skelhex"
    shutil.copy2(args.skelhex, args.skelhex_copy)

    bench = Bench(args)
    machine = machine_info(args.skelhex_copy, args.skelhex)
    mesh_help = capture([str(args.skelhex_copy), "mesh", "--help"])
    run_variants = []
    for v in variants:
        missing = [f for f in VARIANTS[v] if f not in mesh_help]
        if missing:
            bench.notes.append(f"variant `{v}` skipped: this `skelhex mesh` has no "
                               f"{' '.join(missing)} option")
        else:
            run_variants.append(v)
    if not run_variants:
        print("run_models.py: no variant can run", file=sys.stderr)
        return 2

    started = time.time()
    models = []
    for v in run_variants:
        for m in MODELS:
            if m[0] not in selected or (v in EXTRACTING_VARIANTS and m[2] is None):
                continue
            missing = [p for p in (m[1], m[2]) if p and not (args.data / p).exists()]
            if missing:
                bench.notes.append(f"{m[0]}: skipped, missing {missing}")
                continue
            rec = bench.run_model(*m, variant=v)
            if rec.get("ok"):
                rec["targets"] = evaluate_targets(rec, args.time_basis)
            else:
                bench.notes.append(f"{m[0]} ({v}): skelhex mesh failed: {rec.get('failure')}")
            models.append(rec)
    references = []
    if not args.no_references:
        for ref in REFERENCES:
            if (args.data / "reference_hex" / ref[0]).exists() and (
                    not args.models or ref[1] in selected):
                references.append(bench.run_reference(*ref))
        known = {r[0] for r in REFERENCES}
        for p in sorted((args.data / "reference_hex").glob("*/*.mesh")):
            rel = p.relative_to(args.data / "reference_hex").as_posix()
            if rel not in known and not args.models:
                references.append(bench.run_reference(rel, "?", "?", None, "not in this script's "
                                                      "table: SJ only"))

    if sha256(args.skelhex) != machine["skelhex_binary_sha256"]:
        bench.notes.append(f"{args.skelhex} was rebuilt during the run; all runs used the copy "
                           f"taken at the start (sha256 {machine['skelhex_binary_sha256'][:12]})")
    machine["loadavg_at_end"] = os.getloadavg()
    command = "/usr/bin/python3 bench/run_models.py " + " ".join(
        shlex.quote(a) for a in sys.argv[1:])
    res = {
        "command": command.strip(),
        "machine": machine,
        "settings": {
            "data": str(args.data), "work": str(args.work), "repeat": args.repeat,
            "timing_models": args.timing_models, "repeat_others": args.repeat_others,
            "variants_requested": variants, "variants_run": run_variants,
            "samples": args.samples, "nice": args.nice, "time_basis": args.time_basis,
            "sj_tolerance": SJ_TOLERANCE,
        },
        "paper_table1": {k: dict(zip(("tris", "hexes", "avg_sj", "min_sj", "avg_dist"), v))
                         for k, v in PAPER_TABLE1.items()},
        "paper_time_anchors_s": dict(PAPER_TIME_ANCHORS),
        "targets": {"avg_sj": TARGET_AVG_SJ, "mean_dist_rel": TARGET_MEAN_DIST_REL,
                    "hausdorff_rel": TARGET_HAUSDORFF_REL, "time_fraction": TARGET_TIME_FRACTION,
                    "peak_rss_kb": TARGET_PEAK_RSS_KB},
        "models": models,
        "references": references,
        "notes": bench.notes,
        "bugs": bench.bugs,
        "bench_seconds": time.time() - started,
    }
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "results.json").write_text(json.dumps(res, indent=1) + "\n")
    write_markdown(args.out / "results.md", res)
    log(f"wrote {args.out / 'results.json'} and {args.out / 'results.md'} "
        f"({res['bench_seconds']:.0f} s; logs in {args.work})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
