#!/usr/bin/env python3
"""Writes a closed hexagon-dominant polygon mesh: the dual of a frequency-n geodesic sphere
(icosahedron, each triangle split into n² triangles, projected to the unit sphere), with
every dual vertex at its triangle's centroid. 10 n² + 2 faces (12 pentagons, the rest
hexagons), none of them planar. n = 48 gives 23 042 faces. Python standard library only.

    python3 scripts/make_geodesic_dual.py 48 geodesic_dual.obj
"""

import math
import sys


def main():
    n, out = int(sys.argv[1]), sys.argv[2]
    t = (1 + 5 ** 0.5) / 2
    ico = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
           (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    tris = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
            (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
            (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    verts, index, faces = [], {}, []

    def vid(p):
        r = math.sqrt(sum(c * c for c in p))
        q = tuple(c / r for c in p)
        key = tuple(round(c, 9) for c in q)
        if key not in index:
            index[key] = len(verts)
            verts.append(q)
        return index[key]

    for a, b, c in tris:
        A, B, C = ico[a], ico[b], ico[c]

        def point(i, j):  # barycentric (i, j) on the n-grid
            return tuple(A[k] + (B[k] - A[k]) * i / n + (C[k] - A[k]) * j / n for k in range(3))

        for i in range(n):
            for j in range(n - i):
                faces.append((vid(point(i, j)), vid(point(i + 1, j)), vid(point(i, j + 1))))
                if i + j + 1 < n:
                    faces.append((vid(point(i + 1, j)), vid(point(i + 1, j + 1)),
                                  vid(point(i, j + 1))))
    # Dual: one vertex per triangle (centroid), one face per triangulation vertex, in the
    # cyclic order of its triangles (walk around the vertex through shared edges).
    cent = [tuple(sum(verts[v][k] for v in f) / 3 for k in range(3)) for f in faces]
    around = [[] for _ in verts]
    for fi, f in enumerate(faces):
        for v in f:
            around[v].append(fi)
    dual = []
    for v, fs in enumerate(around):
        # next triangle: the one containing the vertex after v in the current triangle
        nxt = {}
        for fi in fs:
            f = faces[fi]
            k = f.index(v)
            nxt[f[(k + 1) % 3]] = (fi, f[(k + 2) % 3])
        start = next(iter(nxt))
        cyc, u = [], start
        for _ in range(len(fs)):
            fi, u = nxt[u]
            cyc.append(fi)
        dual.append(cyc)
    with open(out, "w") as fh:
        for p in cent:
            fh.write("v %.17g %.17g %.17g\n" % p)
        for f in dual:
            fh.write("f " + " ".join(str(i + 1) for i in f) + "\n")


if __name__ == "__main__":
    main()
