#!/usr/bin/python3
"""End to end from a centerline alone: skelhex mesh --from-skeleton, then the independent checker.

    check_tube.py SKELHEX HEXCHECK OUT_DIR SKELETON GENUS

Meshes the tubes of SKELETON's radii, writing their surface too (--surface-out), and runs
hexcheck --strict on the mesh against that surface: every hex valid, one component, the
boundary closed and manifold of genus GENUS, the Hausdorff distance within 5 % of the
diagonal. Exit 0 when all hold, 1 when one fails, 77 (skip) when the data or the checker is
missing, but 1 then too when the environment variable CI is set.
"""
import json
import os
import pathlib
import subprocess
import sys


def missing(what):
    if os.environ.get("CI"):
        print(f"FAILED: {what} (required when CI is set)")
        sys.exit(1)
    print(f"skipped: {what}")
    sys.exit(77)


def run(command):
    print("+ " + " ".join(str(part) for part in command), flush=True)
    return subprocess.run(command).returncode


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    skelhex, hexcheck, out_dir, skeleton, genus = sys.argv[1:]
    for path in [pathlib.Path(skeleton), pathlib.Path(hexcheck)]:
        if not path.exists():
            missing(f"{path} not found")
    if subprocess.run(["/usr/bin/python3", "-c", "import numpy, scipy"]).returncode != 0:
        missing("python3-numpy or python3-scipy missing")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    name = pathlib.Path(skeleton).stem
    mesh, surface, report = out / f"{name}.mesh", out / f"{name}_tubes.ply", out / f"{name}.hexcheck.json"
    if run([skelhex, "mesh", "--from-skeleton", skeleton, "-o", mesh, "--surface-out", surface]) != 0:
        print("FAILED: skelhex mesh")
        return 1
    status = run(["/usr/bin/python3", hexcheck, mesh, "--surface", surface, "--strict", "-q",
                  "--max-hausdorff", "0.05", "--samples", "50000", "--json", report])
    checked = json.loads(report.read_text()) if report.exists() else None
    if checked is None:
        print("FAILED: hexcheck wrote no report")
        return 1
    topology = checked["topology"]
    checks = [
        (f"hexcheck --strict exit {status} == 0", status == 0),
        (f"min SJ {checked['scaled_jacobian']['min']:.3f} > 0", checked["scaled_jacobian"]["min"] > 0),
        (f"genus {topology['boundary']['genus']:g} == {genus}", topology["boundary"]["genus"] == int(genus)),
        (f"Hausdorff {100 * checked['fidelity']['hausdorff_rel']:.3f} % <= 5 %", checked["fidelity"]["hausdorff_rel"] <= 0.05),
    ]
    for text, ok in checks:
        print(("ok: " if ok else "FAILED: ") + text)
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
