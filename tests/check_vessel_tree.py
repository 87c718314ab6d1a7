#!/usr/bin/python3
"""End to end on a generated vessel tree (tests/vessel_tree.h): the tree and its tube surface
written by skelhex_make_vessel_tree, meshed by skelhex at -l 1, checked by the independent checker.

    check_vessel_tree.py MAKE_TREE SKELHEX HEXCHECK OUT_DIR SEED

Every third seed writes the skeleton's radii twice too large (as vessel-analysis tools store
them), every fifth seed meshes with --recompute-radii. The mesh must be valid (hexcheck
--strict, min SJ above MIN_SJ), one component of genus 0, within the distance bounds.
Exit 77 (skip) when the checker is missing, but 1 when the environment variable CI is set.
"""
import json
import pathlib
import sys

from end_to_end import missing, run

MIN_SJ = 0.2
MAX_MEAN_PCT = 0.3
MAX_HAUSDORFF_PCT = 3.0


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    make_tree, skelhex, hexcheck, out_dir, seed = sys.argv[1:]
    if not pathlib.Path(hexcheck).exists():
        missing(f"{hexcheck} not found")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    skeleton, surface = out / f"tree{seed}.skel", out / f"tree{seed}.ply"
    mesh, report = out / f"tree{seed}.mesh", out / f"tree{seed}.hexcheck.json"
    radius_factor = "2" if int(seed) % 3 == 0 else "1"
    if run([make_tree, seed, skeleton, surface, radius_factor]) != 0:
        print("FAILED: the tree generator")
        return 1
    command = [skelhex, "mesh", surface, skeleton, "-o", mesh, "-l", "1"]
    if int(seed) % 5 == 0:
        command.append("--recompute-radii")
    if run(command) != 0:
        print("FAILED: skelhex mesh")
        return 1
    status = run(["/usr/bin/python3", hexcheck, mesh, "--surface", surface, "--strict", "-q",
                  "--min-sj", f"{MIN_SJ}", "--max-mean-dist", f"{MAX_MEAN_PCT / 100}",
                  "--max-hausdorff", f"{MAX_HAUSDORFF_PCT / 100}", "--json", report])
    if not report.exists():
        print("FAILED: hexcheck wrote no report")
        return 1
    checked = json.loads(report.read_text())
    topology = checked["topology"]
    checks = [
        (f"hexcheck --strict: {'valid' if status == 0 else 'INVALID: ' + '; '.join(checked['errors'])}", status == 0),
        (f"genus {topology['boundary']['genus']:g} == 0", topology["boundary"]["genus"] == 0),
        (f"components {topology['components']} (boundary {topology['boundary']['components']}) == 1",
         topology["components"] == 1 and topology["boundary"]["components"] == 1),
    ]
    for text, ok in checks:
        print(("ok      " if ok else "FAILED  ") + text)
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
