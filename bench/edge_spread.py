#!/usr/bin/python3
"""How evenly a hex mesh holds an edge length H: the share of its hex edges between H/2 and 2H.

    bench/edge_spread.py MESH.mesh H      H absolute, or a percentage of the bounding-box
                                          diagonal of the mesh's points ("0.5%")

Reads MEDIT .mesh (as skelhex writes it); prints the edge count, their mean, the 5th and 95th
percentiles and the share within [H/2, 2H], all relative to H.
"""
import sys

import numpy as np

HEX_EDGES = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]


def read_medit(path):
    words = open(path).read().split()
    points = hexes = None
    i = 0
    while i < len(words):
        if words[i] == "Vertices":
            n = int(words[i + 1])
            points = np.array(words[i + 2:i + 2 + 4 * n], dtype=float).reshape(n, 4)[:, :3]
            i += 2 + 4 * n
        elif words[i] == "Hexahedra":
            n = int(words[i + 1])
            hexes = np.array(words[i + 2:i + 2 + 9 * n], dtype=np.int64).reshape(n, 9)[:, :8] - 1
            i += 2 + 9 * n
        else:
            i += 1
    if points is None or hexes is None:
        sys.exit(f"{path}: no Vertices or no Hexahedra")
    return points, hexes


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    points, hexes = read_medit(sys.argv[1])
    text = sys.argv[2]
    diagonal = np.linalg.norm(points.max(axis=0) - points.min(axis=0))
    h = float(text[:-1]) / 100 * diagonal if text.endswith("%") else float(text)
    pairs = np.concatenate([hexes[:, [a, b]] for a, b in HEX_EDGES])
    pairs = np.unique(np.sort(pairs, axis=1), axis=0)
    lengths = np.linalg.norm(points[pairs[:, 0]] - points[pairs[:, 1]], axis=1) / h
    within = np.mean((lengths >= 0.5) & (lengths <= 2))
    print(f"{len(hexes)} hexes, {len(lengths)} edges; over H: mean {lengths.mean():.2f}, "
          f"5 % {np.percentile(lengths, 5):.2f}, 95 % {np.percentile(lengths, 95):.2f}; "
          f"{100 * within:.1f} % within [H/2, 2H]")


if __name__ == "__main__":
    main()
