#!/usr/bin/env python3
"""meshio (python3-meshio) reads every hex format skelhex writes, with skelhex's counts, fields
and sets. usage: read_with_meshio.py FOLDER (written by mesh_cactus.py)"""
import os
import warnings

from common import check, meshes, require

meshio = require("meshio")
folder, expected = meshes()
n_hexes, n_points, n_quads = expected["hexes"], expected["points"], expected["boundary_quads"]
CELL_FIELDS = {"scaled_jacobian", "part", "part_index", "level"}


def cells(mesh, kind):
    return sum(len(block.data) for block in mesh.cells if block.type == kind)


for name in ["cactus.mesh", "cactus.vtk", "cactus.vtu", "cactus_ascii.vtu", "cactus.msh",
             "cactus_binary.msh", "cactus.inp"]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        mesh = meshio.read(os.path.join(folder, name))
    check(len(mesh.points) == n_points, f"{name}: {len(mesh.points)} points, expected {n_points}")
    check(cells(mesh, "hexahedron") == n_hexes, f"{name}: {cells(mesh, 'hexahedron')} hexahedra, expected {n_hexes}")
    if name.endswith((".vtk", ".vtu", ".msh")):
        check(CELL_FIELDS <= set(mesh.cell_data), f"{name}: cell data {sorted(mesh.cell_data)}")
        check("on_boundary" in mesh.point_data, f"{name}: point data {sorted(mesh.point_data)}")
        hex_block = [i for i, b in enumerate(mesh.cells) if b.type == "hexahedron"][0]
        sj = mesh.cell_data["scaled_jacobian"][hex_block]
        check(len(sj) == n_hexes and sj.min() > 0 and sj.max() <= 1, f"{name}: scaled Jacobian {sj.min()}..{sj.max()}")
        parts = set(int(p) for p in mesh.cell_data["part"][hex_block])
        check(parts == {0, 1, 2, 3}, f"{name}: parts {sorted(parts)}, expected all four")
        on = mesh.point_data["on_boundary"]
        check(int(on.sum()) < n_points and int(on.sum()) > 0, f"{name}: {int(on.sum())} boundary points")
    if name.endswith((".msh", ".mesh")):
        check(cells(mesh, "quad") == n_quads, f"{name}: {cells(mesh, 'quad')} quads, expected {n_quads}")
    if name.endswith(".msh"):
        check(set(mesh.field_data) == {"volume", "wall"}, f"{name}: physical names {sorted(mesh.field_data)}")
    if name.endswith(".inp"):
        check("wall" in mesh.point_sets, f"{name}: node sets {sorted(mesh.point_sets)}")
        for part in ["junction_block", "arc_tube", "terminal_cap", "pillow_layer"]:
            check(part in mesh.cell_sets, f"{name}: element sets lack {part}")
        check(sum(len(s[0]) for s in [mesh.cell_sets[p] for p in
              ["junction_block", "arc_tube", "terminal_cap", "pillow_layer"]]) == n_hexes,
              f"{name}: the part sets do not cover the hexes once")
    print(f"{name}: {len(mesh.points)} points, {n_hexes} hexahedra, cell data {sorted(mesh.cell_data)}")

for name in ["cactus_skin.vtk", "cactus_skin.obj"]:
    skin = meshio.read(os.path.join(folder, name))
    check(cells(skin, "quad") == n_quads, f"{name}: {cells(skin, 'quad')} quads, expected {n_quads}")
    print(f"{name}: {cells(skin, 'quad')} boundary quads")
