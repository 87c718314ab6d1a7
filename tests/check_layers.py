#!/usr/bin/python3
"""End to end with boundary layers: skelhex mesh --layers, then the independent checker.

    check_layers.py SKELHEX HEXCHECK OUT_DIR SURFACE SKELETON LAYERS FIRST_LAYER

Meshes SURFACE with SKELETON and `--layers LAYERS --first-layer FIRST_LAYER`, writes the surface
as skelhex repairs it (`skelhex check -o`, so that hexcheck reads any format) and runs hexcheck
--strict on the mesh against it: every hex valid, one component, the boundary closed and
manifold, the Hausdorff distance within 5 % of the diagonal. The --stats thicknesses must list
every layer, each asked one G times the one outside it, with a median within 10 % of the one
asked, and the mesh must have LAYERS more hexes per boundary quad than without layers. Measured
here too, on the file alone: the depth of each layer's inner points below the wall (their
exact distance to its quads, each as two triangles), whose median must be within 10 % of the total of
the layers asked above it. Exit 0
when all hold, 1 when one fails, 77 (skip) when the data or the checker is missing, but 1 then
too when the environment variable CI is set.
"""
import json
import pathlib
import subprocess
import sys

from end_to_end import missing, run


def read_vtk(path):
    """Points, hexes and the cell arrays of a legacy ASCII VTK file as skelhex writes it."""
    import numpy as np
    lines = path.read_text().split("\n")
    head = {line.split()[0]: i for i, line in enumerate(lines) if line[:1].isupper()}

    def numbers(start, count):
        values, i = [], start
        while len(values) < count:
            values += lines[i].split()
            i += 1
        return values

    n_points = int(lines[head["POINTS"]].split()[1])
    points = np.array(numbers(head["POINTS"] + 1, 3 * n_points), float).reshape(-1, 3)
    n_hexes = int(lines[head["CELLS"]].split()[1])
    hexes = np.array([line.split()[1:] for line in lines[head["CELLS"] + 1:head["CELLS"] + 1 + n_hexes]], int)
    cells = {}
    for i, line in enumerate(lines):
        if line.startswith("SCALARS") and i > head["CELL_DATA"] and i < head.get("POINT_DATA", len(lines)):
            cells[line.split()[1]] = np.array(numbers(i + 2, n_hexes), float)
    return points, hexes, cells


def segment_distance(p, a, b):
    """Distance from points p to segments a-b (arrays of the same shape, ... x 3)."""
    import numpy as np
    ab = b - a
    t = np.clip(((p - a) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-300), 0, 1)
    return np.linalg.norm(a + t[..., None] * ab - p, axis=-1)


def triangle_distance(p, a, b, c):
    """Exact distance from points p to triangles a-b-c: to the plane where p projects inside,
    else to the nearest edge."""
    import numpy as np
    n = np.cross(b - a, c - a)
    n = n / np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-300)
    height = ((p - a) * n).sum(-1)
    q = p - height[..., None] * n
    inside = np.ones(height.shape, bool)
    for u, v in ((a, b), (b, c), (c, a)):
        inside &= (np.cross(v - u, q - u) * n).sum(-1) >= 0
    edges = np.minimum(np.minimum(segment_distance(p, a, b), segment_distance(p, b, c)), segment_distance(p, c, a))
    return np.where(inside, np.abs(height), edges)


def layer_depths(points, hexes, part, layer, n_layers):
    """Per layer, the median distance of the points of its inner face to the wall: the boundary
    quads (each as the two triangles on its diagonal 0-2), near each point the 8 quads whose
    centres are nearest."""
    import numpy as np
    from scipy.spatial import cKDTree
    faces = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
    count = {}
    for h in hexes:
        for f in faces:
            key = tuple(sorted(h[f]))
            count[key] = (count.get(key, (0, None))[0] + 1, h[f])
    quads = np.array([q for n, q in count.values() if n == 1])
    corners = points[quads]
    tree = cKDTree(corners.mean(axis=1))
    in_layer = [set(hexes[(part == 4) & (layer == k)].ravel()) for k in range(n_layers)]
    wall = set(quads.ravel())
    depths = []
    for k in range(n_layers):
        inner = in_layer[k] & in_layer[k + 1] if k + 1 < n_layers else in_layer[k] - (in_layer[k - 1] if k else wall)
        p = points[sorted(inner)]
        _, near = tree.query(p, k=8)
        q = corners[near]  # points x 8 quads x 4 corners x 3
        pp = np.broadcast_to(p[:, None, :], q[:, :, 0].shape)
        d = np.minimum(triangle_distance(pp, q[:, :, 0], q[:, :, 1], q[:, :, 2]),
                       triangle_distance(pp, q[:, :, 0], q[:, :, 2], q[:, :, 3])).min(axis=1)
        depths.append(float(np.median(d)))
    return depths


def main():
    if len(sys.argv) != 8:
        sys.exit(__doc__)
    skelhex, hexcheck, out_dir, surface, skeleton, layers, first = sys.argv[1:8]
    for path in (surface, skeleton, hexcheck):
        if not pathlib.Path(path).exists():
            missing(f"{path} not found")
    if subprocess.run(["/usr/bin/python3", "-c", "import numpy, scipy"]).returncode != 0:
        missing("python3-numpy or python3-scipy missing")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    name = pathlib.Path(surface).stem + "_layers"
    mesh, stats = out / f"{name}.vtk", out / f"{name}.json"
    plain_stats = out / f"{name}_plain.json"
    repaired, report = out / f"{name}_surface.obj", out / f"{name}.hexcheck.json"
    if run([skelhex, "-q", "check", surface, "-o", repaired]) != 0:
        print("FAILED: skelhex check")
        return 1
    if run([skelhex, "mesh", surface, skeleton, "-o", out / f"{name}_plain.mesh", "--stats", plain_stats]) != 0:
        print("FAILED: skelhex mesh without layers")
        return 1
    if run([skelhex, "mesh", surface, skeleton, "-o", mesh, "--stats", stats, "--layers", layers,
            "--first-layer", first]) != 0:
        print("FAILED: skelhex mesh --layers")
        return 1
    status = run(["/usr/bin/python3", hexcheck, mesh, "--strict", "-q", "--json", report, "--surface", repaired,
                  "--max-hausdorff", "0.05", "--samples", "50000"])
    checked = json.loads(report.read_text()) if report.exists() else None
    if checked is None:
        print("FAILED: hexcheck wrote no report")
        return 1
    plain = json.loads(plain_stats.read_text())
    measured = json.loads(stats.read_text())
    bl = measured["boundary_layers"]
    n, growth = int(layers), bl["growth"]
    quads = plain["topology"]["boundary"]["quads"]
    checks = [
        (f"hexcheck --strict exit {status} == 0", status == 0),
        (f"min SJ {checked['scaled_jacobian']['min']:.3f} > 0", checked["scaled_jacobian"]["min"] > 0),
        (f"hexes {measured['hexes']} == {plain['hexes']} + {n} x {quads} boundary quads",
         measured["hexes"] == plain["hexes"] + n * quads),
        (f"{len(bl['layers'])} layers measured == {n}", len(bl["layers"]) == n),
    ]
    for k, layer in enumerate(bl["layers"]):
        ratio = layer["ratio_median"]
        checks.append((f"layer {k}: median thickness {layer['median']:.4g} over the asked {layer['asked_median']:.4g}"
                       f" = {ratio:.4f}, within 10 %", abs(ratio - 1) <= 0.1))
        if k > 0:
            step = layer["asked_median"] / bl["layers"][k - 1]["asked_median"]
            checks.append((f"layer {k}: asked {step:.3f} times layer {k - 1}'s, growth {growth}",
                           abs(step / growth - 1) <= 0.05))
    points, hexes, cells = read_vtk(mesh)
    depths = layer_depths(points, hexes, cells["part"], cells["part_index"], n)
    asked_depth = 0
    for k, depth in enumerate(depths):
        asked_depth += bl["layers"][k]["asked_median"]
        checks.append((f"layer {k}: inner face {depth:.4g} below the wall (median), {asked_depth:.4g} asked,"
                       f" within 10 %", abs(depth / asked_depth - 1) <= 0.1))
    for text, ok in checks:
        print(("ok: " if ok else "FAILED: ") + text)
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
