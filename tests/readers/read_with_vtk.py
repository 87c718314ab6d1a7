#!/usr/bin/env python3
"""VTK (python3-vtk9) reads skelhex's .vtu, binary and ASCII, with its cell and point data, and
vtkMeshQuality's scaled Jacobian (Verdict's) agrees with skelhex's to 1e-9 on every hex: of
CACTUS, and of every reference mesh of the shared data, written by `skelhex quality -o`.
usage: read_with_vtk.py FOLDER SKELHEX_CLI SHARED_DATA"""
import glob
import os
import subprocess
import sys

from common import check, meshes, require

vtk = require("vtkmodules.all")
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

folder, expected = meshes()
skelhex, data = sys.argv[2], sys.argv[3]


def read(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    check(reader.GetErrorCode() == 0, f"{path}: VTK error {reader.GetErrorCode()}")
    return reader.GetOutput()


def worst_sj_difference(grid):
    quality = vtk.vtkMeshQuality()
    quality.SetInputData(grid)
    quality.SetHexQualityMeasureToScaledJacobian()
    quality.Update()
    theirs = vtk_to_numpy(quality.GetOutput().GetCellData().GetArray("Quality"))
    ours = vtk_to_numpy(grid.GetCellData().GetArray("scaled_jacobian"))
    check(len(theirs) == len(ours), f"{len(theirs)} VTK qualities for {len(ours)} hexes")
    return float(abs(theirs - ours).max()), float(ours.min())


for name in ["cactus.vtu", "cactus_ascii.vtu"]:
    grid = read(os.path.join(folder, name))
    check(grid.GetNumberOfCells() == expected["hexes"], f"{name}: {grid.GetNumberOfCells()} cells")
    check(grid.GetNumberOfPoints() == expected["points"], f"{name}: {grid.GetNumberOfPoints()} points")
    cell_arrays = {grid.GetCellData().GetArrayName(i) for i in range(grid.GetCellData().GetNumberOfArrays())}
    check(cell_arrays == {"scaled_jacobian", "part", "part_index", "level"}, f"{name}: cell data {cell_arrays}")
    check(grid.GetPointData().GetArray("on_boundary") is not None, f"{name}: no on_boundary point data")
    types = {grid.GetCellType(c) for c in range(grid.GetNumberOfCells())}
    check(types == {vtk.VTK_HEXAHEDRON}, f"{name}: cell types {types}")
    difference, min_sj = worst_sj_difference(grid)
    check(difference <= 1e-9, f"{name}: vtkMeshQuality differs by {difference}")
    print(f"{name}: {grid.GetNumberOfCells()} hexes, cell data {sorted(cell_arrays)}, "
          f"SJ within {difference:.1e} of VTK's")

references = sorted(glob.glob(os.path.join(data, "reference_hex", "*", "*.mesh")))
check(references, f"no reference meshes under {data}/reference_hex")
for reference in references:
    out = os.path.join(folder, "reference_" + os.path.basename(reference)[:-5] + ".vtu")
    subprocess.run([skelhex, "quality", reference, "-o", out, "-q"], stdout=subprocess.DEVNULL, check=True)
    grid = read(out)
    difference, min_sj = worst_sj_difference(grid)
    check(difference <= 1e-9, f"{reference}: vtkMeshQuality differs from skelhex by {difference}")
    print(f"{os.path.relpath(reference, data)}: {grid.GetNumberOfCells()} hexes, min SJ {min_sj:.4f}, "
          f"agreement {difference:.1e}")
