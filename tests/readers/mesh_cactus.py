#!/usr/bin/env python3
"""Meshes CACTUS once, writing every hex format (and the boundary) that skelhex writes, for the
tests of tests/readers, which read them with the field's own readers.

usage: mesh_cactus.py SKELHEX_CLI SHARED_DATA OUT_DIR
Without the shared data it writes nothing and exits 0 (the readers' tests then skip), or 1 when
CI is set.
"""
import json
import os
import subprocess
import sys

skelhex, data, out = sys.argv[1:4]
surface = os.path.join(data, "surfaces", "cactus.obj")
skeleton = os.path.join(data, "skeletons", "cactus.skel")
if not os.path.isfile(surface):
    print(f"shared data not found: {surface}")
    sys.exit(1 if os.environ.get("CI") else 0)
os.makedirs(out, exist_ok=True)
if os.path.exists(os.path.join(out, "expected.json")):
    os.remove(os.path.join(out, "expected.json"))

OUTPUTS = {  # file name: extra flags
    "cactus.mesh": [], "cactus.vtk": [], "cactus.vtu": [], "cactus_ascii.vtu": ["--ascii"],
    "cactus.msh": [], "cactus_binary.msh": ["--binary"], "cactus.inp": [],
}
for name, flags in OUTPUTS.items():
    command = [skelhex, "mesh", surface, skeleton, "-o", os.path.join(out, name), "-q"] + flags
    if name == "cactus.mesh":
        command += ["--boundary-out", os.path.join(out, "cactus_skin.vtk"),
                    "--stats", os.path.join(out, "stats.json")]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
subprocess.run([skelhex, "mesh", surface, skeleton, "-o", os.path.join(out, "cactus_again.vtu"),
                "--boundary-out", os.path.join(out, "cactus_skin.obj"), "-q"],
               check=True, stdout=subprocess.DEVNULL)
report = os.path.join(out, "quality.json")
subprocess.run([skelhex, "quality", os.path.join(out, "cactus.mesh"), "--json", report, "-q"],
               check=True, stdout=subprocess.DEVNULL)
with open(report) as f:
    quality = json.load(f)
with open(os.path.join(out, "expected.json"), "w") as f:
    json.dump({"hexes": quality["hexes"], "points": quality["points"],
               "boundary_quads": quality["topology"]["boundary"]["quads"]}, f)
print("wrote", ", ".join(sorted(OUTPUTS)), "to", out)
