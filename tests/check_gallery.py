#!/usr/bin/python3
"""Runs scripts/gallery.py on the repository's example and checks the picture it writes: a PNG
of the expected size that is not blank. Usage: check_gallery.py SKELHEX. Exit 77 (skip) when VTK,
matplotlib or a display are missing, unless CI is set."""

import os
import shutil
import subprocess
import sys
import tempfile

from end_to_end import missing

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    skelhex = sys.argv[1]
    try:
        import matplotlib.pyplot as plt
        import numpy as np
        import vtk  # noqa: F401
    except ImportError as e:
        missing(f"needs python3-vtk9 and python3-matplotlib: {e}")
    command = [sys.executable, os.path.join(ROOT, "scripts", "gallery.py"), "--skelhex", skelhex, "--shapes", "bent_tube"]
    if not os.environ.get("DISPLAY"):
        if not shutil.which("xvfb-run"):
            missing("no DISPLAY and no xvfb-run (package xvfb)")
        command = ["xvfb-run", "-a"] + command
    with tempfile.TemporaryDirectory() as out:
        subprocess.run(command + ["--out", out], check=True)
        png = os.path.join(out, "bent_tube.png")
        image = plt.imread(png)[..., :3]
        height, width = image.shape[:2]
        colours = len(np.unique((image * 255).astype(np.uint8).reshape(-1, 3), axis=0))
        mesh_pixels = np.mean(np.any(image[:, : width * 2 // 3] < 0.9, axis=2))
        print(f"{png}: {width} x {height}, {colours} colours, {100 * mesh_pixels:.0f} % of the view drawn")
        failures = []
        if (width, height) != (1350, 700):
            failures.append(f"size {width} x {height}, expected 1350 x 700")
        if colours < 100:
            failures.append(f"only {colours} colours: blank or flat")
        if mesh_pixels < 0.1:
            failures.append("the mesh covers less than 10 % of the view")
        for f in failures:
            print("FAILED", f)
        sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
