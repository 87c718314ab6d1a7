#!/usr/bin/python3
"""End to end with open ends: the caps of the mesh are flat, in their loops' planes, named groups.

    check_open_ends.py SKELHEX HEXCHECK OUT_DIR SURFACE SKELETON
    check_open_ends.py SKELHEX HEXCHECK OUT_DIR SURFACE --extracted
    check_open_ends.py SKELHEX HEXCHECK OUT_DIR SURFACE --skeleton-command
    check_open_ends.py SKELHEX HEXCHECK OUT_DIR --from-skeleton SKELETON.swc

The first form meshes SURFACE (a VTK PolyData surface open at its inlets and outlets) with
SKELETON, the second without one (the skeleton extracted, every loop still a cap), the third
with the skeleton that `skelhex skeleton SURFACE` writes (one of its leaves at every loop's
centroid, within 10 % of the loop's radius), the fourth the tubes of an SWC tree cut open at its leaves
(--open-ends). Each writes
.msh and .mesh, runs hexcheck --strict on both (with --surface: the input surface, or the tube
surface), reads the .msh groups back with meshio and checks: the groups are volume, wall,
cap_0 ... cap_{n-1}, one cap per open loop (per leaf); every point of cap i lies within 1 % of
the loop's mean radius of the loop's best-fit plane (of the leaf's plane, normal to the branch,
for a tree); the largest distance from the input surface to the mesh (the Hausdorff distance to
the tube surface) is within 5 % of the diagonal; the cap's centre is within 10 % of that radius of the loop's centroid (the leaf);
its --stats normal points out, along the plane's normal. Exit 0 when all hold, 1 when one
fails, 77 (skip) when the data, the checker, meshio or VTK is missing, but 1 then too when CI is set.
"""
import json
import pathlib
import sys

from end_to_end import missing, read_skel, run


def boundary_loops(polydata_path):
    """The boundary loops of a VTK PolyData surface, each as an ordered array of points."""
    import numpy as np
    import vtk
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(polydata_path))
    reader.Update()
    poly = reader.GetOutput()
    points = np.array([poly.GetPoint(i) for i in range(poly.GetNumberOfPoints())])
    count = {}
    for c in range(poly.GetNumberOfCells()):
        ids = poly.GetCell(c).GetPointIds()
        n = ids.GetNumberOfIds()
        for k in range(n):
            a, b = ids.GetId(k), ids.GetId((k + 1) % n)
            key = (min(a, b), max(a, b))
            count[key] = count.get(key, 0) + 1
    neighbours = {}
    for (a, b), n in count.items():
        if n == 1:
            neighbours.setdefault(a, []).append(b)
            neighbours.setdefault(b, []).append(a)
    loops, seen = [], set()
    for start in sorted(neighbours):
        if start in seen:
            continue
        loop, previous, node = [start], None, start
        seen.add(start)
        while True:
            following = [n for n in neighbours[node] if n != previous]
            node, previous = following[0], node
            if node == start:
                break
            loop.append(node)
            seen.add(node)
        loops.append(points[loop])
    return loops


def loop_plane(loop):
    import numpy as np
    centre = loop.mean(axis=0)
    normal = np.linalg.svd(loop - centre)[2][2]
    radius = np.linalg.norm(loop - centre, axis=1).mean()
    return centre, normal, radius


def swc_leaf_planes(path):
    """Per leaf of an SWC tree: the leaf, its radius and the unit direction of its branch (from
    the first node at least a radius back), as skelhex cuts the tubes."""
    import numpy as np
    nodes, parent = {}, {}
    for line in pathlib.Path(path).read_text().splitlines():
        fields = line.split()
        if not fields or fields[0].startswith("#"):
            continue
        nodes[int(fields[0])] = (np.array([float(f) for f in fields[2:5]]), float(fields[5]))
        parent[int(fields[0])] = int(fields[6])
    adjacency = {i: [] for i in nodes}
    for i, p in parent.items():
        if p in nodes:
            adjacency[i].append(p)
            adjacency[p].append(i)
    planes = []
    for leaf, links in adjacency.items():
        if len(links) != 1:
            continue
        point, radius = nodes[leaf]
        previous, node = leaf, links[0]
        while len(adjacency[node]) == 2 and np.linalg.norm(nodes[node][0] - point) < radius:
            previous, node = node, [n for n in adjacency[node] if n != previous][0]
        along = point - nodes[node][0]
        planes.append((point, along / np.linalg.norm(along), radius))
    return planes


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    skelhex, hexcheck, out_dir, first, skeleton = sys.argv[1:6]
    from_skeleton = first == "--from-skeleton"
    extracted = skeleton == "--extracted"
    by_command = skeleton == "--skeleton-command"
    for path in ([] if extracted or by_command else [pathlib.Path(skeleton)]) + [pathlib.Path(hexcheck)] + ([] if from_skeleton else [pathlib.Path(first)]):
        if not path.exists():
            missing(f"{path} not found")
    try:
        import meshio
        import numpy as np
        if not from_skeleton:
            import vtk  # noqa: F401
    except ImportError as e:
        missing(f"python module missing: {e.name}")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    name = pathlib.Path(skeleton if from_skeleton else first).stem + \
        ("_open_extracted" if extracted else "_open_skeleton_command" if by_command else "_open")
    msh, medit, stats = out / f"{name}.msh", out / f"{name}.mesh", out / f"{name}.json"
    surface = out / f"{name}_surface.obj"
    if from_skeleton:
        source = ["--from-skeleton", skeleton, "--open-ends"]
        planes = [(centre, normal, radius) for centre, normal, radius in swc_leaf_planes(skeleton)]
    else:
        source = [first] if extracted else [first, skeleton]
        loops = boundary_loops(first)
        planes = [loop_plane(loop) for loop in loops]
        import vtk  # the input surface, as a format hexcheck reads
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(first)
        triangulate = vtk.vtkTriangleFilter()
        triangulate.SetInputConnection(reader.GetOutputPort())
        writer = vtk.vtkOBJWriter()
        writer.SetFileName(str(surface))
        writer.SetInputConnection(triangulate.GetOutputPort())
        writer.Write()
    checks = []
    if by_command:
        skeleton = out / f"{name}.skel"
        status = run([skelhex, "skeleton", first, "-o", skeleton])
        checks.append((f"skelhex skeleton -o {skeleton.name} exit {status} == 0", status == 0))
        if status != 0:
            return report_checks(checks)
        source = [first, skeleton]
        points, _, adjacency = read_skel(skeleton)
        leaves = np.array([p for p, around in zip(points, adjacency) if len(around) == 1]).reshape(-1, 3)
        for centre, _, radius in planes:
            nearest = np.linalg.norm(leaves - centre, axis=1).min() / radius if len(leaves) else float("inf")
            checks.append((f"a leaf of {skeleton.name} {nearest:.3f} loop radii from the loop's centroid <= 0.1", nearest <= 0.1))
    for output, extra in ((msh, ["--stats", stats] + (["--surface-out", surface] if from_skeleton else [])), (medit, [])):
        status = run([skelhex, "mesh", *source, "-o", output, *extra])
        checks.append((f"skelhex mesh -o {output.name} exit {status} == 0", status == 0))
        if status != 0:
            break
        report = out / f"{output.name}.hexcheck.json"
        status = run(["/usr/bin/python3", hexcheck, output, "--strict", "-q", "--json", report,
                      "--surface", surface, "--samples", "50000"])
        checked = json.loads(report.read_text()) if report.exists() else {"scaled_jacobian": {"min": 0}, "fidelity": {"hausdorff_rel": 1}}
        checks.append((f"hexcheck --strict {output.name} exit {status} == 0, min SJ {checked['scaled_jacobian']['min']:.3f}",
                       status == 0))
        # An open input surface has no caps, only their rims: from it to the mesh is what tells the
        # fit; the tube surface is closed, and both sides count.
        fidelity = checked["fidelity"]
        distance = fidelity["hausdorff_rel"] if from_skeleton else fidelity["surface_to_hex"]["max_rel"]
        side = "Hausdorff" if from_skeleton else "largest distance from the surface to the mesh"
        checks.append((f"{output.name} {side} {100 * distance:.3f} % <= 5 %", distance <= 0.05))
    if all(ok for _, ok in checks):
        mesh = meshio.read(msh)
        names = {int(tag[0]): name for name, tag in mesh.field_data.items() if int(tag[1]) == 2}
        n_caps = len(planes)
        expected = ["wall"] + [f"cap_{i}" for i in range(n_caps)]
        checks.append((f"surface groups {sorted(names.values())} == {sorted(expected)}", sorted(names.values()) == sorted(expected)))
        stats_report = json.loads(stats.read_text())
        caps = {c["name"]: c for c in stats_report["caps"]}
        if not from_skeleton:
            holes = stats_report["open_ends"]["holes"]
            checks.append((f"--stats: {holes['kept_open']} of {holes['in_the_surface']} holes kept open == {n_caps} of {len(planes)}",
                           (holes["kept_open"], holes["in_the_surface"]) == (n_caps, len(planes))))
        quads = {}
        for block, tags in zip(mesh.cells, mesh.cell_data["gmsh:physical"]):
            if block.type != "quad":
                continue
            for quad, tag in zip(block.data, tags):
                quads.setdefault(names.get(int(tag)), []).append(quad)
        for i in range(n_caps):
            cap = f"cap_{i}"
            if cap not in quads or cap not in caps:
                checks.append((f"{cap} has quads and stats", False))
                continue
            points = mesh.points[np.unique(np.array(quads[cap]))]
            centre = np.array(caps[cap]["centre"])
            normal = np.array(caps[cap]["normal"])
            plane = min(planes, key=lambda p: np.linalg.norm(p[0] - centre))
            loop_centre, loop_normal, radius = plane
            off = np.abs((points - loop_centre) @ loop_normal).max() / radius
            shift = np.linalg.norm(centre - loop_centre) / radius
            turn = np.degrees(np.arccos(min(1.0, abs(float(normal @ loop_normal)))))
            near = mesh.points[np.linalg.norm(mesh.points - centre, axis=1) < 2 * radius]
            outward = float((near.mean(axis=0) - centre) @ normal) < 0  # the mesh lies behind its cap
            checks += [
                (f"{cap}: {len(points)} points, farthest {100 * off:.4f} % of the loop radius {radius:.3f} off its plane <= 1 %", off <= 0.01),
                (f"{cap}: centre {100 * shift:.2f} % of the radius from the loop's centroid <= 10 %", shift <= 0.10),
                (f"{cap}: normal {turn:.2f} degrees from the plane's <= 2", turn <= 2),
                (f"{cap}: normal outward", outward),
            ]
    return report_checks(checks)


def report_checks(checks):
    for text, ok in checks:
        print(("ok: " if ok else "FAILED: ") + text)
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
