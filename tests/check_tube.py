#!/usr/bin/python3
"""End to end from a centerline alone: skelhex mesh --from-skeleton, then the independent checker.

    check_tube.py SKELHEX HEXCHECK OUT_DIR SKELETON GENUS [SURFACE]

Meshes the tubes of SKELETON's radii, writing their surface too (--surface-out), and runs
hexcheck --strict on the mesh against that surface: every hex valid, one component, the
boundary closed and manifold of genus GENUS, the Hausdorff distance within 5 % of the
diagonal. With SURFACE (a format hexcheck does not read, such as .vtp), meshes SURFACE with
SKELETON instead and checks the same but the distance. Exit 0 when all hold, 1 when one fails, 77 (skip) when the data or the checker is
missing, but 1 then too when the environment variable CI is set.
"""
import json
import pathlib
import subprocess
import sys

from end_to_end import missing, run


def main():
    if len(sys.argv) not in (6, 7):
        sys.exit(__doc__)
    skelhex, hexcheck, out_dir, skeleton, genus = sys.argv[1:6]
    given = sys.argv[6] if len(sys.argv) == 7 else None
    for path in [pathlib.Path(skeleton), pathlib.Path(hexcheck)] + ([pathlib.Path(given)] if given else []):
        if not path.exists():
            missing(f"{path} not found")
    if subprocess.run(["/usr/bin/python3", "-c", "import numpy, scipy"]).returncode != 0:
        missing("python3-numpy or python3-scipy missing")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    name = pathlib.Path(given or skeleton).stem
    mesh, surface, report = out / f"{name}.mesh", out / f"{name}_tubes.ply", out / f"{name}.hexcheck.json"
    if given:
        command = [skelhex, "mesh", given, skeleton, "-o", mesh]
        distance = []
    else:
        command = [skelhex, "mesh", "--from-skeleton", skeleton, "-o", mesh, "--surface-out", surface]
        distance = ["--surface", surface, "--max-hausdorff", "0.05", "--samples", "50000"]
    if run(command) != 0:
        print("FAILED: skelhex mesh")
        return 1
    status = run(["/usr/bin/python3", hexcheck, mesh, "--strict", "-q", "--json", report] + distance)
    checked = json.loads(report.read_text()) if report.exists() else None
    if checked is None:
        print("FAILED: hexcheck wrote no report")
        return 1
    topology = checked["topology"]
    checks = [
        (f"hexcheck --strict exit {status} == 0", status == 0),
        (f"min SJ {checked['scaled_jacobian']['min']:.3f} > 0", checked["scaled_jacobian"]["min"] > 0),
        (f"genus {topology['boundary']['genus']:g} == {genus}", topology["boundary"]["genus"] == int(genus)),
    ]
    if not given:
        hausdorff = checked["fidelity"]["hausdorff_rel"]
        checks.append((f"Hausdorff {100 * hausdorff:.3f} % <= 5 %", hausdorff <= 0.05))
    for text, ok in checks:
        print(("ok: " if ok else "FAILED: ") + text)
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
