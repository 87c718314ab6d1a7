#!/usr/bin/python3
"""End to end on a generated vessel tree (tests/vessel_tree.h): the tree and its tube surface
written by skelhex_make_vessel_tree, meshed by skelhex at -l 1, checked by the independent checker.

    check_vessel_tree.py MAKE_TREE SKELHEX HEXCHECK OUT_DIR SEED [--extracted]

With its skeleton: every third seed writes the skeleton's radii twice too large (as
vessel-analysis tools store them), every fifth seed meshes with --recompute-radii. With
--extracted the surface alone is meshed: the skeleton is extracted. The mesh must be valid
(hexcheck --strict, min SJ above MIN_SJ or MIN_SJ_EXTRACTED), one component of genus 0 (extracted, at most the
surface's: siblings' tubes that touch make handles, which the extraction may keep), within the
distance bounds, and skelhex must not end by a signal; extracted, the skeleton's leaves must be
the generator's that the extraction's rule keeps (leaf_checks). Exit 77 (skip) when the checker
is missing, but 1 when the environment variable CI is set.
"""
import json
import math
import pathlib
import sys

from end_to_end import missing, read_skel, run

MIN_SJ = 0.2
# Extracted: the junctions the flow places make blocks skewer than the tree's own (seed 10: 0.17).
MIN_SJ_EXTRACTED = 0.15
# Extracted: at least this share of the generator's side branches that the extraction's rule
# keeps must end in a leaf of the extracted skeleton, and at most this share of those it
# prunes.
MIN_KEPT = 0.9
MAX_PRUNED_KEPT = 0.1
MAX_MEAN_PCT = 0.3
MAX_HAUSDORFF_PCT = 3.0
# Extracted: a side branch the extraction missed or shortened is up to its length off.
MAX_HAUSDORFF_EXTRACTED_PCT = 5.0


def surface_genus(ply):
    """Genus of the closed surface of a PLY file from its header: 1 - (V - F / 2) / 2."""
    counts = {}
    with open(ply, "rb") as f:
        for line in f:
            words = line.decode("ascii", "replace").split()
            if words[:1] == ["element"]:
                counts[words[1]] = int(words[2])
            if words[:1] == ["end_header"]:
                break
    return 1 - (counts["vertex"] - counts["face"] / 2) / 2


def side_branches(points, radii, adjacency):
    """(tip, junction, length, radius, parent radius) of every leaf arc of a tree."""
    out = []
    for leaf, around in enumerate(adjacency):
        if len(around) != 1:
            continue
        previous, node, length = leaf, around[0], 0.0
        length += math.dist(points[leaf], points[node])
        while len(adjacency[node]) == 2:
            following = [w for w in adjacency[node] if w != previous][0]
            length += math.dist(points[node], points[following])
            previous, node = node, following
        parent = max(radii[w] for w in adjacency[node] + [node])
        out.append((leaf, node, length, radii[leaf], parent))
    return out


def ends_in_branch(tip, junction, length, radius, parent, leaves):
    """Whether one of `leaves` lies in the branch's tube beyond its parent's."""
    axis = [b - a for a, b in zip(junction, tip)]
    norm = math.sqrt(sum(x * x for x in axis))
    axis = [x / norm for x in axis]
    for p in leaves:
        offset = [x - a for x, a in zip(p, junction)]
        along = sum(o * u for o, u in zip(offset, axis))
        across = math.sqrt(max(sum(o * o for o in offset) - along * along, 0.0))
        if parent < along <= length + radius and across <= radius:
            return True
    return False


def leaf_checks(tree_path, extracted_path):
    """The extraction's rule on the generator's side branches: kept when the radius is at least
    a fifth of the parent's and the branch reaches out of the parent (its length, plus its
    tip's cap, less the parent's radius) at least twice its radius."""
    points, radii, adjacency = read_skel(tree_path)
    x_points, _, x_adjacency = read_skel(extracted_path)
    leaves = [x_points[v] for v, around in enumerate(x_adjacency) if len(around) == 1]
    found = {True: [0, 0], False: [0, 0]}
    for leaf, junction, length, radius, parent in side_branches(points, radii, adjacency):
        kept = radius >= parent / 5 and length + radius - parent >= 2 * radius
        found[kept][0] += 1
        found[kept][1] += ends_in_branch(points[leaf], points[junction], length, radius, parent,
                                         leaves)
    (n_kept, kept_found), (n_pruned, pruned_found) = found[True], found[False]
    return [
        (f"{kept_found} of the {n_kept} branches the rule keeps end in an extracted leaf "
         f"(at least {MIN_KEPT:.0%})", kept_found >= MIN_KEPT * n_kept),
        (f"{pruned_found} of the {n_pruned} branches it prunes do (at most "
         f"{MAX_PRUNED_KEPT:.0%})", pruned_found <= MAX_PRUNED_KEPT * n_pruned),
    ]


def main():
    extracted = sys.argv[6:] == ["--extracted"]
    if len(sys.argv) != 6 + extracted:
        sys.exit(__doc__)
    make_tree, skelhex, hexcheck, out_dir, seed = sys.argv[1:6]
    if not pathlib.Path(hexcheck).exists():
        missing(f"{hexcheck} not found")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    name = f"tree{seed}" + ("_extracted" if extracted else "")
    skeleton, surface = out / f"{name}.skel", out / f"{name}.ply"
    mesh, report = out / f"{name}.mesh", out / f"{name}.hexcheck.json"
    radius_factor = "2" if int(seed) % 3 == 0 and not extracted else "1"
    if run([make_tree, seed, skeleton, surface, radius_factor]) != 0:
        print("FAILED: the tree generator")
        return 1
    dump = out / f"{name}.dump"
    command = [skelhex, "mesh", surface] + ([] if extracted else [skeleton])
    command += ["-o", mesh, "-l", "1"]
    if extracted:
        command += ["--dump", dump]
    if int(seed) % 5 == 0 and not extracted:
        command.append("--recompute-radii")
    status = run(command)
    if status < 0:
        print(f"FAILED: skelhex mesh ended by signal {-status}")
        return 1
    if status != 0:
        print(f"FAILED: skelhex mesh (exit code {status})")
        return 1
    hausdorff = MAX_HAUSDORFF_EXTRACTED_PCT if extracted else MAX_HAUSDORFF_PCT
    min_sj = MIN_SJ_EXTRACTED if extracted else MIN_SJ
    status = run(["/usr/bin/python3", hexcheck, mesh, "--surface", surface, "--strict", "-q",
                  "--min-sj", f"{min_sj}", "--max-mean-dist", f"{MAX_MEAN_PCT / 100}",
                  "--max-hausdorff", f"{hausdorff / 100}", "--json", report])
    if not report.exists():
        print("FAILED: hexcheck wrote no report")
        return 1
    checked = json.loads(report.read_text())
    topology = checked["topology"]
    genus = topology["boundary"]["genus"]
    allowed = range(0, round(surface_genus(surface)) + 1) if extracted else range(0, 1)
    checks = [
        (f"hexcheck --strict: "
         f"{'valid' if status == 0 else 'INVALID: ' + '; '.join(checked['errors'])}",
         status == 0),
        (f"genus {genus:g} in {allowed.start}..{allowed.stop - 1}", genus in allowed),
        (f"components {topology['components']} (boundary {topology['boundary']['components']}) == 1",
         topology["components"] == 1 and topology["boundary"]["components"] == 1),
    ]
    if extracted:
        checks += leaf_checks(skeleton, dump / "0_input_skeleton.skel")
    for text, ok in checks:
        print(("ok      " if ok else "FAILED  ") + text)
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
