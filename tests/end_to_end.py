"""What the end-to-end check scripts of tests/ share: how a missing requirement ends a check, how
a command is run and shown, and how a .skel file is read."""
import os
import pathlib
import subprocess
import sys


def missing(what):
    """Skips the check (exit 77) for want of `what`; fails it (exit 1) when CI is set, so that
    nothing fades quietly there."""
    if os.environ.get("CI"):
        print(f"FAILED: {what} (required when CI is set)")
        sys.exit(1)
    print(f"skipped: {what}")
    sys.exit(77)


def run(command):
    """Runs `command`, shown first, and returns its exit code."""
    print("+ " + " ".join(str(part) for part in command), flush=True)
    return subprocess.run(command).returncode


def read_skel(path):
    """Points, radii and adjacency lists of a .skel file (ids renumbered in file order)."""
    lines = pathlib.Path(path).read_text().split("\n")
    rows = [line.split() for line in lines[2:2 + int(lines[1])]]
    index = {int(r[0]): k for k, r in enumerate(rows)}
    points = [tuple(float(x) for x in r[1:4]) for r in rows]
    radii = [float(r[4]) for r in rows]
    adjacency = [[index[int(x)] for x in r[6:6 + int(r[5])]] for r in rows]
    return points, radii, adjacency
