#!/usr/bin/python3
"""Pictures of skelhex meshes: each mesh cut open so that its interior hexes show, coloured by
scaled Jacobian, and a histogram of the scaled Jacobian beside it, as one PNG per shape.

    scripts/gallery.py --skelhex build/app/skelhex --out docs/gallery

meshes the shapes listed in SHAPES (paths relative to the repository) with `skelhex mesh`, or
renders given meshes with `--mesh NAME=FILE.vtu` instead. The scaled Jacobian is VTK's
(vtkMeshQuality), not skelhex's own, so the pictures also show an independent measure.
Rendering is offscreen; without a display, run under `xvfb-run -a`.
"""

import argparse
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import vtk  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

# Shapes whose pictures may be published with the project: its own example and the generated
# shapes of ../shared/data/synthetic (the other shared models are licensed for evaluation only).
SHAPES = {
    "bent_tube": ("examples/bent_tube.obj", "examples/bent_tube.skel"),
    "humanoid": ("../shared/data/synthetic/humanoid.obj", "../shared/data/synthetic/humanoid.skel"),
    "pretzel2": ("../shared/data/synthetic/pretzel2.obj", "../shared/data/synthetic/pretzel2.skel"),
    "star6": ("../shared/data/synthetic/star6.obj", "../shared/data/synthetic/star6.skel"),
}

SIZE = (900, 700)


def mesh_shape(skelhex, surface, skeleton, out_vtu):
    subprocess.run([skelhex, "-q", "mesh", surface, skeleton, "-o", out_vtu], check=True)


def read_unstructured_grid(path):
    reader = vtk.vtkXMLUnstructuredGridReader() if path.endswith(".vtu") else vtk.vtkUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid.GetNumberOfCells() == 0:
        sys.exit(f"gallery: {path}: no cells")
    return grid


def with_scaled_jacobian(grid):
    quality = vtk.vtkMeshQuality()
    quality.SetInputData(grid)
    quality.SetHexQualityMeasureToScaledJacobian()
    quality.Update()
    out = quality.GetOutput()
    out.GetCellData().SetActiveScalars("Quality")
    return out


def cut_open(grid):
    """The hexes on one side of a plane through the centre, whole (not sliced): the cut face
    shows the interior cells as they are."""
    bounds = grid.GetBounds()
    extent = [bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]]
    thin_axis = int(np.argmin(extent))
    plane = vtk.vtkPlane()
    plane.SetOrigin(grid.GetCenter())
    normal = [0.0, 0.0, 0.0]
    normal[thin_axis] = 1.0
    plane.SetNormal(normal)
    extract = vtk.vtkExtractGeometry()
    extract.SetInputData(grid)
    extract.SetImplicitFunction(plane)
    extract.ExtractInsideOn()
    extract.ExtractBoundaryCellsOn()
    extract.Update()
    return extract.GetOutput(), thin_axis


def sj_lookup_table():
    table = vtk.vtkLookupTable()
    table.SetNumberOfTableValues(256)
    table.SetRange(0.0, 1.0)
    colours = matplotlib.colormaps["viridis"]
    for i in range(256):
        r, g, b, _ = colours(i / 255.0)
        table.SetTableValue(i, r, g, b, 1.0)
    table.Build()
    return table


def render(grid, thin_axis, png):
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputData(grid)
    mapper = vtk.vtkDataSetMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    mapper.SetScalarModeToUseCellData()
    mapper.SetLookupTable(sj_lookup_table())
    mapper.SetScalarRange(0.0, 1.0)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().EdgeVisibilityOn()
    actor.GetProperty().SetEdgeColor(0.1, 0.1, 0.1)
    actor.GetProperty().SetLineWidth(0.6)
    actor.GetProperty().SetAmbient(0.35)
    actor.GetProperty().SetDiffuse(0.7)

    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(mapper.GetLookupTable())
    bar.SetTitle("scaled Jacobian")
    bar.SetNumberOfLabels(5)
    bar.SetPosition(0.85, 0.25)
    bar.SetWidth(0.08)
    bar.SetHeight(0.5)
    bar.SetUnconstrainedFontSize(True)
    bar.GetTitleTextProperty().SetFontSize(14)
    bar.GetLabelTextProperty().SetFontSize(13)
    bar.GetTitleTextProperty().SetColor(0, 0, 0)
    bar.GetLabelTextProperty().SetColor(0, 0, 0)

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    renderer.AddActor(actor)
    renderer.AddActor2D(bar)
    camera = renderer.GetActiveCamera()
    position = [0.0, 0.0, 0.0]
    position[thin_axis] = 1.0  # look at the cut face
    camera.SetPosition(position)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp([0.0, 0.0, 1.0] if thin_axis != 2 else [0.0, 1.0, 0.0])
    camera.Azimuth(25)
    camera.Elevation(20)
    renderer.ResetCamera()
    camera.Zoom(1.15)

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*SIZE)
    window.AddRenderer(renderer)
    window.Render()
    capture = vtk.vtkWindowToImageFilter()
    capture.SetInput(window)
    capture.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(capture.GetOutputPort())
    writer.Write()


def histogram(sj, name, png):
    fig, ax = plt.subplots(figsize=(4.5, SIZE[1] / 100), dpi=100)
    ax.hist(sj, bins=100, range=(min(0.0, sj.min()), 1.0), color="#3b528b")
    ax.set_yscale("log")
    ax.set_xlabel("scaled Jacobian")
    ax.set_ylabel("hexes")
    ax.set_title(f"{name}: {len(sj)} hexes\nmin {sj.min():.3f}, mean {sj.mean():.3f}")
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


def side_by_side(left_png, right_png, out_png):
    images = [plt.imread(p) for p in (left_png, right_png)]
    height = max(i.shape[0] for i in images)
    padded = []
    for i in images:
        rgb = i[..., :3]
        pad = np.ones((height - rgb.shape[0], rgb.shape[1], 3), dtype=rgb.dtype)
        padded.append(np.vstack([rgb, pad]))
    plt.imsave(out_png, np.hstack(padded))


def picture(name, vtu, out_dir, work_dir):
    grid = with_scaled_jacobian(read_unstructured_grid(vtu))
    sj = vtk_to_numpy(grid.GetCellData().GetArray("Quality"))
    opened, thin_axis = cut_open(grid)
    view_png = os.path.join(work_dir, f"{name}_view.png")
    histogram_png = os.path.join(work_dir, f"{name}_sj.png")
    render(opened, thin_axis, view_png)
    histogram(sj, name, histogram_png)
    out_png = os.path.join(out_dir, f"{name}.png")
    side_by_side(view_png, histogram_png, out_png)
    print(f"{out_png}: {len(sj)} hexes, VTK scaled Jacobian min {sj.min():.3f} mean {sj.mean():.3f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--skelhex", help="the skelhex executable, to mesh the shapes")
    parser.add_argument("--out", required=True, help="folder of the PNGs")
    parser.add_argument("--shapes", default=",".join(SHAPES), help="comma-separated names from SHAPES")
    parser.add_argument("--mesh", action="append", default=[], metavar="NAME=FILE",
                        help="render this .vtu or .vtk instead of meshing a shape (repeatable)")
    args = parser.parse_args()

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory() as work_dir:
        meshes = [tuple(m.split("=", 1)) for m in args.mesh]
        if not meshes:
            if not args.skelhex:
                parser.error("--skelhex is needed to mesh the shapes (or give --mesh)")
            for name in args.shapes.split(","):
                surface, skeleton = (os.path.join(root, p) for p in SHAPES[name])
                if not os.path.exists(surface):
                    print(f"gallery: {name}: {surface} is absent: skipped")
                    continue
                vtu = os.path.join(work_dir, f"{name}.vtu")
                mesh_shape(args.skelhex, surface, skeleton, vtu)
                meshes.append((name, vtu))
        if not meshes:
            sys.exit("gallery: nothing to render")
        for name, vtu in meshes:
            picture(name, vtu, args.out, work_dir)


if __name__ == "__main__":
    main()
