#!/usr/bin/env python3
"""Side-by-side planarization benchmark: libigl's planarize_quad_mesh vs polyaffine planarize.

Not part of the test suite. Needs `pip install libigl==2.6.3` and a release build
(`cargo build --release`). For each quad mesh it times

  * libigl `planarize_quad_mesh(V, F)` with its own defaults (maxIter=100, threshold=0.005),
  * polyaffine (`polyaffine bench planarize MESH --runs 1`) to 1e-8 % planarity,

excluding file loading for both, and measures both outputs with the paper's planarity (the
distance between the diagonal lines over the mean diagonal length, in percent), computed
here independently of polyaffine. Prints a Markdown table.

    python3 scripts/compare_libigl_planarize.py [--data ../shared/data] [MESH ...]
"""

import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

DEFAULT_MESHES = ["quadmesh.obj", "six.off", "eight-smoothed-quads.off", "dragon_quad.off"]


def read_obj(path):
    verts, faces = [], []
    with open(path) as fh:
        for line in fh:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                verts.append([float(c) for c in parts[1:4]])
            elif parts[0] == "f":
                idx = [int(p.split("/")[0]) for p in parts[1:]]
                faces.append([i - 1 if i > 0 else len(verts) + i for i in idx])
    return np.array(verts, float), faces


def read_off(path):
    with open(path) as fh:
        tokens = []
        for line in fh:
            line = line.split("#", 1)[0]
            tokens.extend(line.split())
    assert tokens[0].upper().endswith("OFF"), path
    nv, nf = int(tokens[1]), int(tokens[2])
    pos = 4
    verts = np.array(tokens[pos:pos + 3 * nv], float).reshape(nv, 3)
    pos += 3 * nv
    faces = []
    for _ in range(nf):
        k = int(tokens[pos])
        faces.append([int(t) for t in tokens[pos + 1:pos + 1 + k]])
        pos += 1 + k
    flat = [i for f in faces for i in f]
    if min(flat) == 1 and max(flat) == nv:  # 1-based OFF (several libhedra files)
        faces = [[i - 1 for i in f] for f in faces]
    return verts, faces


def read_mesh(path):
    return read_obj(path) if path.endswith(".obj") else read_off(path)


def quad_planarity(V, F):
    """Paper measure (percent) per quad, vectorised."""
    a, b, c, d = (V[F[:, i]] for i in range(4))
    d1, d2 = c - a, d - b
    n = np.cross(d1, d2)
    nn = np.linalg.norm(n, axis=1)
    dist = np.abs(np.einsum("ij,ij->i", b - a, n)) / np.maximum(nn, 1e-300)
    mean_len = 0.5 * (np.linalg.norm(d1, axis=1) + np.linalg.norm(d2, axis=1))
    return 100.0 * dist / mean_len


def run_ours(binary, path):
    out = subprocess.run(
        [binary, "bench", "planarize", path, "--runs", "1"],
        check=True, capture_output=True, text=True,
    ).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", default=os.path.join(root, "..", "shared", "data"))
    ap.add_argument("--binary", default=os.path.join(root, "target", "release", "polyaffine"))
    ap.add_argument("meshes", nargs="*", default=DEFAULT_MESHES)
    args = ap.parse_args()
    import igl  # noqa: E402  (only needed here)

    rows = []
    for name in args.meshes:
        path = name if os.path.exists(name) else os.path.join(args.data, name)
        V, faces = read_mesh(path)
        if any(len(f) != 4 for f in faces):
            print(f"skipping {name}: not a pure quad mesh", file=sys.stderr)
            continue
        F = np.array(faces, dtype=np.int64)
        diag = np.linalg.norm(V.max(0) - V.min(0))
        p_in = quad_planarity(V, F)
        t = time.perf_counter()
        W = igl.planarize_quad_mesh(V, F)
        t_igl = (time.perf_counter() - t) * 1e3
        p_igl = quad_planarity(W, F)
        d_igl = np.linalg.norm(W - V, axis=1) / diag
        ours = run_ours(args.binary, path)
        rows.append((name, len(F), p_in.max(), t_igl, p_igl.max(), p_igl.mean(), d_igl.max(),
                     ours["timings_ms"]["total"], ours["iterations"], ours["output_planarity"]["max"],
                     ours["output_planarity"]["mean"], ours["max_displacement"]))
        print(f"done {name}", file=sys.stderr)

    print("| mesh | quads | input max % | libigl ms | libigl max % | libigl mean % | libigl max disp |"
          " polyaffine ms | iters | polyaffine max % | polyaffine mean % | polyaffine max disp | speed-up |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r[0]} | {r[1]} | {r[2]:.3g} | {r[3]:.0f} | {r[4]:.3g} | {r[5]:.3g} | {r[6]:.3g} |"
              f" {r[7]:.1f} | {r[8]} | {r[9]:.2g} | {r[10]:.2g} | {r[11]:.3g} | {r[3] / r[7]:.0f}× |")


if __name__ == "__main__":
    main()
