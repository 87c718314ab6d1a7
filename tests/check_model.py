#!/usr/bin/python3
"""End to end on one model of tests/model_gates.tsv: skelhex mesh, then the independent checker.

    check_model.py SKELHEX HEXCHECK OUT_DIR NAME

Meshes the model, runs hexcheck --strict with the model's gates on the scaled Jacobian and the
distances, and checks the mean scaled Jacobian, the genus, one component and the edge ratio.
Exit 0 when every gate holds, 1 when one fails, 77 (skip) when the data or the checker is
missing, but 1 then too when the environment variable CI is set: in CI nothing may fade quietly.
"""
import json
import pathlib
import subprocess
import sys

import model_gates
from end_to_end import missing, run

REPOSITORY = pathlib.Path(__file__).resolve().parent.parent
MAX_EDGE_RATIO = 50


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    skelhex, hexcheck, out_dir, name = sys.argv[1:]
    rows = {row["name"]: row for row in model_gates.load()}
    if name not in rows:
        sys.exit(f"no model {name} in {model_gates.TABLE}")
    row = rows[name]
    surface = REPOSITORY / row["surface"]
    skeleton = REPOSITORY / row["skeleton"] if row["skeleton"] else None
    for path in [surface, skeleton, pathlib.Path(hexcheck)]:
        if path is not None and not path.exists():
            missing(f"{path} not found")
    if subprocess.run(["/usr/bin/python3", "-c", "import numpy, scipy"]).returncode != 0:
        missing("python3-numpy or python3-scipy missing")

    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    mesh, stats, report = out / f"{name}.mesh", out / f"{name}.json", out / f"{name}.hexcheck.json"
    command = [skelhex, "mesh", surface] + ([skeleton] if skeleton else []) + ["-o", mesh, "--stats", stats]
    if row["variant"] == "no-scaling":
        command.append("--no-resolution-scaling")
    if row["variant"] == "level3":
        command += ["-l", "3"]
    if model_gates.hexes_asked(row["variant"]):
        command += ["--hexes", model_gates.hexes_asked(row["variant"])]
    if run(command) != 0:
        print("FAILED: skelhex mesh")
        return 1
    status = run(["/usr/bin/python3", hexcheck, mesh, "--surface", surface, "--strict", "-q",
                  "--min-sj", f"{row['min_sj']}", "--max-mean-dist", f"{row['mean_pct'] / 100}",
                  "--max-hausdorff", f"{row['haus_pct'] / 100}", "--json", report])
    checked = json.loads(report.read_text()) if report.exists() else None
    if checked is None:
        print("FAILED: hexcheck wrote no report")
        return 1

    sj, fidelity, topology = checked["scaled_jacobian"], checked["fidelity"], checked["topology"]
    mean_distance = 100 * max(fidelity["hex_to_surface"]["mean_rel"], fidelity["surface_to_hex"]["mean_rel"])
    edge_ratio = json.loads(stats.read_text())["edges"]["max_edge_ratio"]
    checks = [
        (f"min SJ {sj['min']:.3f} > {row['min_sj']:.2f}", sj["min"] > row["min_sj"]),
        (f"mean SJ {sj['mean']:.3f} >= {row['mean_sj']:.2f}", sj["mean"] >= row["mean_sj"]),
        (f"mean distance {mean_distance:.3f} % <= {row['mean_pct']:.3f} %", mean_distance <= row["mean_pct"]),
        (f"Hausdorff {100 * fidelity['hausdorff_rel']:.3f} % <= {row['haus_pct']:.2f} %",
         100 * fidelity["hausdorff_rel"] <= row["haus_pct"]),
        (f"genus {topology['boundary']['genus']:g} == {row['genus']}", topology["boundary"]["genus"] == row["genus"]),
        (f"components {topology['components']} (boundary {topology['boundary']['components']}) == 1",
         topology["components"] == 1 and topology["boundary"]["components"] == 1),
        (f"largest edge ratio in a hex {edge_ratio:.1f} < {MAX_EDGE_RATIO}", edge_ratio < MAX_EDGE_RATIO),
        (f"hexcheck --strict: {'valid' if status == 0 else 'INVALID: ' + '; '.join(checked['errors'])}", status == 0),
    ]
    asked = model_gates.hexes_asked(row["variant"])
    if asked:
        n = checked["mesh"]["hexahedra"]
        checks.append((f"{n} hexes within 20 % of the {asked} asked", abs(n / int(asked) - 1) <= 0.2))
    for text, ok in checks:
        print(("ok      " if ok else "FAILED  ") + text)
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
