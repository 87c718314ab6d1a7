#!/usr/bin/env python3
"""Gmsh's own API (python3-gmsh) opens skelhex's .msh, ASCII and binary, and finds the volume
and the wall as physical groups, the hexes and quads in them, and every field as a view.
usage: read_with_gmsh.py FOLDER (written by mesh_cactus.py)"""
import os

from common import check, meshes, require

gmsh = require("gmsh")
folder, expected = meshes()
for name in ["cactus.msh", "cactus_binary.msh"]:
    gmsh.initialize(["gmsh", "-v", "0"])
    try:
        gmsh.open(os.path.join(folder, name))
        groups = {gmsh.model.getPhysicalName(dim, tag): (dim, tag)
                  for dim, tag in gmsh.model.getPhysicalGroups()}
        check(set(groups) == {"volume", "wall"}, f"{name}: physical groups {sorted(groups)}")
        check(groups["volume"][0] == 3 and groups["wall"][0] == 2, f"{name}: group dimensions {groups}")
        counts = {}
        for group, (dim, tag) in groups.items():
            n = 0
            for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
                _, element_tags, _ = gmsh.model.mesh.getElements(dim, entity)
                n += sum(len(t) for t in element_tags)
            counts[group] = n
        check(counts["volume"] == expected["hexes"], f"{name}: {counts['volume']} elements in volume")
        check(counts["wall"] == expected["boundary_quads"], f"{name}: {counts['wall']} elements in wall")
        node_tags, _, _ = gmsh.model.mesh.getNodes()
        check(len(node_tags) == expected["points"], f"{name}: {len(node_tags)} nodes")
        views = [gmsh.option.getString(f"View[{gmsh.view.getIndex(v)}].Name") for v in gmsh.view.getTags()]
        check(set(views) == {"scaled_jacobian", "part", "part_index", "level", "on_boundary"},
              f"{name}: views {views}")
        print(f"{name}: groups {counts}, {len(node_tags)} nodes, views {views}")
    finally:
        gmsh.finalize()
