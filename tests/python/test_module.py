# Copyright (c) 2026 the skelhex authors
# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python module skelhex: the same meshes, reports and one-line errors as the command line.

Run by ctest (python.module) with PYTHONPATH at the built module and SKELHEX_CLI at the
command line; SKELHEX_SOURCE_DIR is the repository.
"""
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import skelhex

SOURCE = Path(os.environ["SKELHEX_SOURCE_DIR"])
CLI = os.environ["SKELHEX_CLI"]
SURFACE = SOURCE / "examples" / "bent_tube.obj"
SKELETON = SOURCE / "examples" / "bent_tube.skel"
HOSTILE = SOURCE / "tests" / "hostile"


def corpus(kind):
    return sorted(p for p in (HOSTILE / kind).iterdir() if p.name != "EXPECT" and p.suffix != ".py")


def cli_error(*arguments):
    """The command line's one error line, without its 'skelhex: error: ' prefix."""
    run = subprocess.run([CLI, "-q", *map(str, arguments)], capture_output=True, text=True)
    assert run.returncode == 2, run.stderr
    prefix = "skelhex: error: "
    assert run.stderr.startswith(prefix) and run.stderr.count("\n") == 1, run.stderr
    return run.stderr[len(prefix):].rstrip("\n")


@pytest.fixture(scope="module")
def example():
    return skelhex.mesh(str(SURFACE), SKELETON)


def test_mesh_returns_arrays_and_reports(example):
    assert example.points.dtype == np.float64 and example.points.shape[1] == 3
    assert example.hexes.dtype == np.int64 and example.hexes.shape[1] == 8
    assert example.hexes.min() >= 0 and example.hexes.max() < len(example.points)
    q = example.quality
    assert q["hexes"] == len(example.hexes) and q["points"] == len(example.points)
    assert q["min_sj"] == q["scaled_jacobian"]["min"] > 0.5
    assert q["mean_sj"] == q["scaled_jacobian"]["mean"]
    assert q["valid"] and q["topology"]["boundary"]["genus"] == 0
    assert 0 < q["distance"]["hausdorff_rel"] < 0.05
    names = [s["name"] for s in example.stages]
    assert "skeleton" in names and names[-1] == "quality"
    assert all(s["seconds"] >= 0 for s in example.stages)
    assert example.stats["stages"] == example.stages
    assert "hexes" in repr(example)


def test_mesh_is_the_command_lines(example, tmp_path):
    out, stats = tmp_path / "cli.vtu", tmp_path / "stats.json"
    subprocess.run([CLI, "-q", "mesh", SURFACE, SKELETON, "-o", out, "--stats", stats], check=True,
                   stdout=subprocess.DEVNULL)
    cli = json.loads(stats.read_text())
    for key in ("points", "hexes", "scaled_jacobian", "edges", "topology", "distance", "valid"):
        assert example.quality[key] == cli[key], key
    # The command line's file also carries the fields of the pipeline; the meshes are the same.
    mine = tmp_path / "python.vtu"
    skelhex.write_mesh(mine, example.points, example.hexes)
    assert skelhex.quality(mine, threads=1) == skelhex.quality(out, threads=1)


def test_quality_is_the_command_lines_json(example, tmp_path):
    path, report = tmp_path / "mesh.vtu", tmp_path / "report.json"
    skelhex.write_mesh(str(path), example.points, example.hexes)
    subprocess.run([CLI, "-q", "quality", path, "--surface", SURFACE, "--samples", "5000", "--json", report],
                   check=True, stdout=subprocess.DEVNULL)
    mine = skelhex.quality(path, SURFACE, samples=5000, threads=1)
    cli = json.loads(report.read_text())
    assert {k: v for k, v in mine.items() if k not in ("min_sj", "mean_sj")} == cli
    from_arrays = skelhex.quality((example.points, example.hexes))
    assert "distance" not in from_arrays and from_arrays["hexes"] == cli["hexes"]


def test_arrays_give_the_same_mesh_as_files(example):
    surface = skelhex.read_surface(SURFACE)
    skeleton = skelhex.read_skeleton(SKELETON)
    assert surface[1].shape[1] == 3 and skeleton[1].shape == (len(skeleton[0]),)
    again = skelhex.mesh(surface, skeleton, threads=1)
    np.testing.assert_array_equal(again.hexes, example.hexes)
    np.testing.assert_array_equal(again.points, example.points)


def test_options_reach_the_pipeline(example):
    coarse = skelhex.mesh(SURFACE, SKELETON, level=1, pillow=False, resolution_scaling=False,
                          recompute_radii=True, samples=1000)
    assert 0 < len(coarse.hexes) < len(example.hexes)
    assert coarse.stats["structure"]["level"] == 0 and coarse.stats["resolution_scaling"]["cones_detected"] == 0


def test_bad_options_raise():
    with pytest.raises(TypeError, match="unexpected keyword argument 'levle'"):
        skelhex.mesh(SURFACE, SKELETON, levle=1)
    with pytest.raises(TypeError, match="level must be an int"):
        skelhex.mesh(SURFACE, SKELETON, level=1.5)
    with pytest.raises(TypeError, match="pillow must be a bool"):
        skelhex.mesh(SURFACE, SKELETON, pillow=1)
    with pytest.raises(skelhex.InputError, match=r"level must be in 0\.\.5, got 9"):
        skelhex.mesh(SURFACE, SKELETON, level=9)
    with pytest.raises(ValueError, match="samples must be at least 1"):
        skelhex.quality(SURFACE, samples=0)
    with pytest.raises(TypeError, match="unexpected keyword argument 'level'"):
        skelhex.quality(SURFACE, level=1)


@pytest.mark.parametrize("path", corpus("surface"), ids=lambda p: p.name)
def test_bad_surface_raises_the_command_lines_error(path):
    with pytest.raises((skelhex.InputError, skelhex.IoError)) as error:
        skelhex.read_surface(path)
    assert str(error.value) == cli_error("check", path)


@pytest.mark.parametrize("path", corpus("skeleton"), ids=lambda p: p.name)
def test_bad_skeleton_raises_the_command_lines_error(path):
    with pytest.raises((skelhex.InputError, skelhex.IoError)) as error:
        skelhex.mesh(SURFACE, path)
    assert str(error.value) == cli_error("check", SURFACE, path)


@pytest.mark.parametrize("path", corpus("hex"), ids=lambda p: p.name)
def test_bad_hex_mesh_raises_the_command_lines_error(path):
    with pytest.raises((skelhex.InputError, skelhex.IoError)) as error:
        skelhex.quality(path)
    assert str(error.value) == cli_error("quality", path)


def test_error_classes_are_the_python_ones():
    with pytest.raises(OSError):
        skelhex.read_surface("no/such/surface.obj")
    with pytest.raises(OSError):
        skelhex.write_mesh("out.unknown", np.zeros((8, 3)), np.arange(8).reshape(1, 8))
    assert issubclass(skelhex.InputError, ValueError) and issubclass(skelhex.SolverError, RuntimeError)


def test_bad_arrays_raise_naming_the_array():
    points, triangles = skelhex.read_surface(SURFACE)
    with pytest.raises(skelhex.InputError, match=r"surface points: expected an N x 3 array, got shape \(\d+, 2\)"):
        skelhex.mesh((points[:, :2], triangles))
    with pytest.raises(skelhex.InputError, match="surface triangles: expected integers, got dtype float64"):
        skelhex.mesh((points, triangles.astype(float)))
    bad = triangles.copy()
    bad[7, 1] = len(points)
    with pytest.raises(skelhex.InputError, match=f"surface triangles: row 7 refers to point {len(points)}, which does not exist"):
        skelhex.mesh((points, bad))
    nan = points.copy()
    nan[3, 0] = np.nan
    with pytest.raises(skelhex.InputError, match="surface points: row 3 is not finite"):
        skelhex.mesh((nan, triangles))
    with pytest.raises(TypeError, match="surface: expected a path or a \\(points, triangles\\) pair, got int"):
        skelhex.mesh(3)
    nodes, radii, edges = skelhex.read_skeleton(SKELETON)
    with pytest.raises(skelhex.InputError, match="skeleton radii: 2 values for"):
        skelhex.mesh(SURFACE, (nodes, radii[:2], edges))
    with pytest.raises(skelhex.InputError, match="^skeleton is not connected: 2 pieces"):
        skelhex.mesh(SURFACE, (nodes, radii, edges[1:]))


def test_skeleton_in_another_frame_is_refused():
    nodes, radii, edges = skelhex.read_skeleton(SKELETON)
    with pytest.raises(skelhex.InputError, match="outside"):
        skelhex.mesh(SURFACE, (nodes + 100.0, radii, edges))


def test_repairs_become_warnings(tmp_path):
    points, triangles = skelhex.read_surface(SURFACE)
    inward = tmp_path / "inward.obj"
    lines = [f"v {x} {y} {z}" for x, y, z in points] + [f"f {a + 1} {c + 1} {b + 1}" for a, b, c in triangles]
    inward.write_text("\n".join(lines) + "\n")
    with pytest.warns(UserWarning, match=f"{inward}: repaired: "):
        repaired = skelhex.read_surface(inward)
    np.testing.assert_array_equal(repaired[0], points)
    as_read = skelhex.read_surface(inward, repair=False)
    np.testing.assert_array_equal(as_read[1], triangles[:, [0, 2, 1]])


def test_mesh_takes_a_hex_count_or_an_edge_length(example):
    eight_times = skelhex.mesh(str(SURFACE), SKELETON, hexes=8 * len(example.hexes))
    assert 0.8 * 8 * len(example.hexes) <= len(eight_times.hexes) <= 1.2 * 8 * len(example.hexes)
    assert eight_times.quality["min_sj"] > 0
    with pytest.raises(skelhex.InputError, match="size must be a positive number"):
        skelhex.mesh(str(SURFACE), SKELETON, size=-1.0)
    with pytest.raises(TypeError, match="hexes must be an int"):
        skelhex.mesh(str(SURFACE), SKELETON, hexes="many")


def test_mesh_adds_graded_boundary_layers(example):
    layered = skelhex.mesh(str(SURFACE), SKELETON, layers=3, first_layer="2%", layer_growth=1.5)
    boundary_quads = example.quality["topology"]["boundary"]["quads"]
    assert len(layered.hexes) == len(example.hexes) + 3 * boundary_quads
    assert layered.quality["min_sj"] > 0
    measured = layered.stats["boundary_layers"]
    assert [l["layer"] for l in measured["layers"]] == [0, 1, 2]
    assert all(abs(l["ratio_median"] - 1) <= 0.1 for l in measured["layers"])
    first, second = measured["layers"][0], measured["layers"][1]
    assert second["asked_median"] == pytest.approx(1.5 * first["asked_median"], rel=0.05)
    absolute = skelhex.mesh(str(SURFACE), SKELETON, layers=1, first_layer=0.01)
    assert absolute.stats["boundary_layers"]["layers"][0]["asked_median"] == pytest.approx(0.01)
    with pytest.raises(skelhex.InputError, match="first_layer must be"):
        skelhex.mesh(str(SURFACE), SKELETON, layers=1, first_layer="2")
    with pytest.raises(skelhex.InputError, match="layer_growth must be in"):
        skelhex.mesh(str(SURFACE), SKELETON, layers=1, layer_growth=9.0)
    with pytest.raises(skelhex.InputError, match="11.3 times the local radius deep"):
        skelhex.mesh(str(SURFACE), SKELETON, layers=10, first_layer="10%", layer_growth=1.5)


def open_cylinder(n_around=48, n_rings=61, length=6.0):
    """A cylinder of radius 1 along z from 0 to length, open at both ends, as (points, triangles)."""
    theta = 2 * np.pi * np.arange(n_around) / n_around
    z = np.linspace(0, length, n_rings)
    points = np.array([(np.cos(t), np.sin(t), h) for h in z for t in theta])
    triangles = []
    for i in range(n_rings - 1):
        for j in range(n_around):
            a, b = i * n_around + j, i * n_around + (j + 1) % n_around
            triangles += [(a, b, b + n_around), (a, b + n_around, a + n_around)]
    return points, np.array(triangles)


@pytest.mark.parametrize("given", [False, True])
def test_open_ends_become_flat_caps_with_their_groups(given):
    points, triangles = open_cylinder()
    axis = np.array([(0, 0, z) for z in np.linspace(0, 6, 25)])
    skeleton = (axis, np.ones(len(axis)), np.array([(i, i + 1) for i in range(len(axis) - 1)])) if given else None
    result = skelhex.mesh((points, triangles), skeleton)
    assert result.quality["min_sj"] > 0.5
    assert result.group_names == ["wall", "cap_0", "cap_1"]
    assert [c["name"] for c in result.caps] == ["cap_0", "cap_1"] and result.caps == result.stats["caps"]
    assert result.boundary.shape == (len(result.boundary_groups), 4)
    assert sorted(set(result.boundary_groups.tolist())) == [0, 1, 2]
    for group, cap in enumerate(result.caps, start=1):
        quads = result.boundary[result.boundary_groups == group]
        assert len(quads) == cap["quads"]
        z = result.points[np.unique(quads)][:, 2]
        plane = 0.0 if cap["normal"][2] < 0 else 6.0
        assert np.abs(z - plane).max() < 0.01  # 1 % of the radius
    assert result.points[:, 2].min() > -0.01 and result.points[:, 2].max() < 6.01  # no dome


def test_a_closed_surface_has_only_a_wall(example):
    assert example.group_names == ["wall"] and example.caps == []
    assert len(example.boundary) == example.quality["topology"]["boundary"]["quads"]
