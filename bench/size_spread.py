#!/usr/bin/env python3
# Copyright (c) 2026 the skelhex authors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Element-size spread along the arcs of a skelhex mesh (resolution scaling).

Reads a labelled stage mesh of `skelhex mesh --dump DIR` (DIR/5_smoothed.vtk: the smoothed
mesh before pillowing, with the arc and slab of every hex) and prints, per arc with three
slabs or more, max / min over its slabs of the mean edge length of the slab's hexes; then the
median and the largest spread. Resolution scaling should shrink it on tapering limbs:

    skelhex mesh S.obj G.skel -o a.mesh --dump scaled
    skelhex mesh S.obj G.skel -o b.mesh --dump plain --no-resolution-scaling
    bench/size_spread.py scaled/5_smoothed.vtk plain/5_smoothed.vtk
"""
import collections
import sys

import numpy as np

EDGES = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]


def read_labelled_vtk(path):
    """Points, hexes and the integer cell fields of a legacy ASCII VTK file written by skelhex."""
    tokens = open(path).read().split()
    points, hexes, fields = None, [], {}
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t == 'POINTS':
            n = int(tokens[i + 1])
            points = np.array(tokens[i + 3:i + 3 + 3 * n], float).reshape(n, 3)
            i += 3 + 3 * n
        elif t == 'CELLS':
            n = int(tokens[i + 1])
            i += 3
            for _ in range(n):
                k = int(tokens[i])
                hexes.append([int(x) for x in tokens[i + 1:i + 1 + k]])
                i += 1 + k
        elif t == 'SCALARS':
            name = tokens[i + 1]
            i += 6  # SCALARS name int 1 LOOKUP_TABLE default
            fields[name] = np.array(tokens[i:i + len(hexes)], int)
            i += len(hexes)
        else:
            i += 1
    return points, hexes, fields


def spreads(path):
    points, hexes, fields = read_labelled_vtk(path)
    per_slab = collections.defaultdict(list)
    for h, corners in enumerate(hexes):
        if fields['block'][h] != -1 or fields['arc'][h] == -1:
            continue
        length = np.mean([np.linalg.norm(points[corners[a]] - points[corners[b]]) for a, b in EDGES])
        per_slab[(fields['arc'][h], fields['slab'][h])].append(length)
    per_arc = collections.defaultdict(list)
    for (arc, _), lengths in per_slab.items():
        per_arc[arc].append(np.mean(lengths))
    return {arc: max(v) / min(v) for arc, v in sorted(per_arc.items()) if len(v) >= 3}


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        s = spreads(path)
        values = list(s.values())
        print(f'{path}: median spread {np.median(values):.2f}, max {max(values):.2f} over {len(values)} arcs')
        print('  ' + ' '.join(f'{arc}:{v:.2f}' for arc, v in s.items()))


if __name__ == '__main__':
    main()
