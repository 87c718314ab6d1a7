#!/usr/bin/env python3
# Copyright (c) 2026 the skelhex authors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the hostile surface corpus next to this script (run it after changing it)."""
import math
import os
import random
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
CUBE_V = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
CUBE_F = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
          (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def obj(points, faces, fmt="%g"):
    lines = ["v " + " ".join(fmt % c for c in p) for p in points]
    lines += ["f " + " ".join(str(i + 1) for i in f) for f in faces]
    return "\n".join(lines) + "\n"


def icosphere(subdivisions):
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        mid = {}

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                p = [(x + y) / 2 for x, y in zip(v[a], v[b])]
                n = math.sqrt(sum(x * x for x in p))
                v.append(tuple(x / n for x in p))
                mid[key] = len(v) - 1
            return mid[key]

        g = []
        for a, b, c in f:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = g
    return v, f


def main():
    rng = random.Random(20260101)
    write("empty.obj", "")

    tris = b"".join(struct.pack("<12fH", *([0.0] * 3 + [float(i)] * 9), 0) for i in range(3))
    write("truncated_binary.stl", b"truncated".ljust(80, b" ") + struct.pack("<I", 12) + tris)

    header = ("ply\nformat binary_little_endian 1.0\nelement vertex 8\n"
              "property float x\nproperty float y\nproperty float z\n"
              "element face 12\nproperty list uchar int vertex_indices\nend_header\n")
    data = b"".join(struct.pack("<3f", *p) for p in CUBE_V)
    data += b"".join(struct.pack("<B3i", 3, *f) for f in CUBE_F[:2])
    write("truncated_binary.ply", header.encode() + data)

    write("garbage.ply", b"ply\nformat binary_little_endian 1.0\n" +
          bytes(rng.randrange(256) for _ in range(3000)))
    garbage = b"solid garbage\n" + bytes(rng.randrange(256) for _ in range(3001))
    assert (len(garbage) - 84) % 50 != 0
    write("garbage.stl", garbage)

    nan = list(CUBE_V)
    write("nan.obj", obj(nan, CUBE_F).replace("v 1 1 1\n", "v nan 1 1\n"))
    off = "OFF\n8 12 0\n" + "".join("%g %g %g\n" % p for p in CUBE_V)
    off += "".join("3 %d %d %d\n" % f for f in CUBE_F)
    write("inf.off", off.replace("1 1 1\n", "1 inf 1\n", 1))
    write("index_out_of_range.obj", obj(CUBE_V, CUBE_F[:-1]) + "f 1 2 9\n")
    write("negative_count.off", "OFF\n-8 12 0\n" + off.split("\n", 2)[2])
    write("huge_count.off", "OFF\n2000000000 2000000000 0\n" + off.split("\n", 2)[2])

    # An icosphere with a fin on 30 of its edges: 30 edges with three triangles each.
    v, f = icosphere(2)
    edges = sorted({(min(a, b), max(a, b)) for t in f for a, b in ((t[0], t[1]), (t[1], t[2]))})
    for a, b in edges[::len(edges) // 30][:30]:
        m = [(x + y) * 0.75 for x, y in zip(v[a], v[b])]
        v.append(tuple(m))
        f.append((a, b, len(v) - 1))
    write("nonmanifold_many.obj", obj(v, f, "%.5f"))

    # A dome whose rim (the hole) has 200 edges, beyond the 100 that get filled.
    n = 200
    v = [(0.0, 0.0, 1.0)]
    for ring in (1, 2):
        phi = ring * math.pi / 4
        v += [(math.sin(phi) * math.cos(2 * math.pi * i / n),
               math.sin(phi) * math.sin(2 * math.pi * i / n), math.cos(phi)) for i in range(n)]
    f = [(0, 1 + i, 1 + (i + 1) % n) for i in range(n)]
    for i in range(n):
        a, b = 1 + i, 1 + (i + 1) % n
        f += [(a, a + n, b), (b, a + n, b + n)]
    write("open_big_hole.obj", obj(v, f, "%.3f"))

    far = [(x + 3, y, z) for x, y, z in CUBE_V]
    write("two_components.obj",
          obj(CUBE_V + far, CUBE_F + [tuple(i + 8 for i in t) for t in CUBE_F]))
    write("only_degenerate.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n"
          "3 0 1 2\n3 1 2 3\n3 0 0 1\n")
    write("face_with_two_vertices.obj", obj(CUBE_V, CUBE_F[:-1]) + "f 3 4\n")
    write("flat.obj", obj([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2), (0, 2, 1)]))

    # Found by fuzzing: inputs that once crashed a reader or made it undefined.
    tetra_ply = ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                 "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
                 "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n")
    write("list_size_not_a_count.ply", tetra_ply + "3 0 2 1\n3 0 1 3\n1e300 2\n3 1 2 3\n")

    # A fuzzed OBJ (junk lines are skipped) with a point at 1e308: filling its holes overflowed
    # to infinite points, on which CGAL's exact predicates raised a floating-point exception.
    write("huge_coordinate.obj", bytes.fromhex(
        "762030203220300a762031203020300aff0900ffffffff36ffffffffffffffffffffffff"
        "ffffffffffffffffffffffffffffff762030203120300a76203731203120300a7633ffff"
        "20ffffffff0100000000000000ffffffffffff762030203120300a76203733203120300a"
        "762033203020310a762031203020310a762030203120300a762030316533303820312030"
        "0a762039203920320a662032203320340a662035203620380a662836203720380a662031"
        "203220350a662032203620350a663720203320b40a20380a663120203520330a66242033"
        "203520370a20662032203420360a662031203220320a"
    ))

    expect = {
        "empty.obj": "empty file",
        "truncated_binary.stl": "truncated",
        "truncated_binary.ply": "truncated",
        "garbage.ply": "garbage.ply",
        "garbage.stl": "garbage.stl",
        "nan.obj": "non-finite",
        "inf.off": "non-finite",
        "index_out_of_range.obj": "out of range",
        "negative_count.off": "negative",
        "huge_count.off": "declares",
        "nonmanifold_many.obj": "non-manifold edges",
        "open_big_hole.obj": "not closed",
        "two_components.obj": "components",
        "only_degenerate.off": "degenerate",
        "face_with_two_vertices.obj": "2 vertices",
        "flat.obj": "no volume",
        "huge_coordinate.obj": "surface point 7 has a coordinate beyond +-1e150",
        "list_size_not_a_count.ply": "list_size_not_a_count.ply:16: list size 1e+300 is not a count",
    }
    write("EXPECT", "".join("%s\t%s\n" % kv for kv in sorted(expect.items())))


main()
