#!/usr/bin/env python3
"""Least-movement planarization: mpfp (Make Planar Faces Plus, PyPI) vs polyaffine.

Not part of the test suite. Needs `pip install mpfp numpy` and a release build
(`cargo build --release`). For each mesh it runs

  * mpfp `make_planar_faces(V, F, [], MakePlanarSettings())` with its defaults
    (verbose off), timed around the call,
  * `polyaffine planarize MESH -o OUT --least-movement --report R.json`, timed by the
    report's solve time (`timings_ms.per_iteration` × `iterations`), the median of 3 runs
    (loading excluded for both),

and measures both outputs here, independently of polyaffine: planarity in percent (the
paper's diagonal distance over the mean diagonal length, with polyaffine's continuous
fallback for near-parallel diagonals, mean over the 4-vertex windows of an n-gon) and the
movement Σ|d|² in units of the squared bounding-box diagonal. Prints a Markdown table.

mpfp stops at 1e-7 %–1e-6 % planarity, a looser constraint than polyaffine's 1e-8 %, which
can allow a little less movement. For a comparison at equal planarity, mpfp's output is also
made exactly planar (`polyaffine planarize` with default options started from mpfp's output:
its snap projection, which moves the vertices by the order of the remaining violation), and
that mesh's Σ|d|² is measured from the *original* input (column "mpfp exact Σ|d|²"; the
last ratio is polyaffine's Σ|d|² over it).

    python3 scripts/compare_mpfp.py [--data ../shared/data] [MESH ...]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_libigl_planarize import read_mesh  # noqa: E402

DEFAULT_MESHES = ["quadmesh.obj", "quadmesh_planar.obj", "hex_mesh.obj", "six.off",
                  "six_planarized.obj", "YasIsland.off", "gitter.off",
                  "eight-smoothed-quads.off"]


def window_planarity(a, b, c, d):
    d1, d2 = c - a, d - b
    mean_len = 0.5 * (np.linalg.norm(d1) + np.linalg.norm(d2))
    n = np.cross(d1, d2)
    vol = abs(np.dot(b - a, n))
    corners = max(np.linalg.norm(np.cross(b - a, d - a)), np.linalg.norm(np.cross(c - b, a - b)),
                  np.linalg.norm(np.cross(d - c, b - c)), np.linalg.norm(np.cross(a - d, c - d)))
    den = max(np.linalg.norm(n), 0.1 * corners)
    return 0.0 if den == 0 or mean_len == 0 else 100.0 * vol / den / mean_len


def planarity(V, faces):
    vals = []
    for f in faces:
        k = len(f)
        if k < 4:
            continue
        P = V[f]
        vals.append(np.mean([window_planarity(P[i], P[(i + 1) % k], P[(i + 2) % k], P[(i + 3) % k])
                             for i in range(k)]))
    return max(vals), float(np.mean(vals))


def read_obj_vertices(path):
    return np.array([[float(c) for c in line.split()[1:4]]
                     for line in open(path) if line.startswith("v ")])


def write_obj(path, V, faces):
    with open(path, "w") as f:
        for p in V:
            f.write(f"v {float(p[0])!r} {float(p[1])!r} {float(p[2])!r}\n")
        for face in faces:
            f.write("f " + " ".join(str(v + 1) for v in face) + "\n")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", default=os.path.join(root, "..", "shared", "data"))
    ap.add_argument("--binary", default=os.path.join(root, "target", "release", "polyaffine"))
    ap.add_argument("meshes", nargs="*", default=DEFAULT_MESHES)
    args = ap.parse_args()
    import mpfp  # noqa: E402  (only needed here)

    rows = []
    for name in args.meshes:
        path = name if os.path.exists(name) else os.path.join(args.data, name)
        V, faces = read_mesh(path)
        diag = np.linalg.norm(V.max(0) - V.min(0))
        settings = mpfp.MakePlanarSettings()
        settings.verbose = False
        t = time.perf_counter()
        W = np.array(mpfp.make_planar_faces(list(V), faces, [], settings)).reshape(-1, 3)
        t_mpfp = (time.perf_counter() - t) * 1e3
        with tempfile.TemporaryDirectory() as tmp:
            out, rep = os.path.join(tmp, "out.obj"), os.path.join(tmp, "r.json")
            # polyaffine is timed as the median of 3 runs (the machine is shared; its runs
            # take milliseconds, mpfp's seconds); the runs are deterministic, so the
            # output is the same in each.
            times = []
            for _ in range(3):
                subprocess.run([args.binary, "planarize", path, "-o", out, "--least-movement",
                                "--report", rep], check=True, capture_output=True)
                report = json.load(open(rep))
                # The solve alone (timings_ms.total would add reading the mesh).
                times.append((report["timings_ms"]["per_iteration"] or 0.0) * report["iterations"])
            Q = read_obj_vertices(out)
            # mpfp's output made exactly planar (see the module docs).
            mp, mp_out = os.path.join(tmp, "mpfp.obj"), os.path.join(tmp, "mpfp_exact.obj")
            write_obj(mp, W, faces)
            subprocess.run([args.binary, "planarize", mp, "-o", mp_out], check=True,
                           capture_output=True)
            X = read_obj_vertices(mp_out)
        used = sorted({v for f in faces for v in f})
        move = lambda X: float(np.sum(np.linalg.norm((X - V)[used], axis=1) ** 2) / diag ** 2)
        pm, po = planarity(W, faces), planarity(Q, faces)
        rows.append((name, len(faces), planarity(V, faces)[0], t_mpfp, pm[0], move(W),
                     sorted(times)[1],
                     po[0], move(Q), report.get("stationarity_residual"),
                     planarity(X, faces)[0], move(X)))
        print(f"done {name}", file=sys.stderr)

    print("| mesh | faces | input max % | mpfp ms | mpfp max % | mpfp Σ|d|² | polyaffine ms |"
          " polyaffine max % | polyaffine Σ|d|² | stationarity | Σ|d|² ratio | speed-up |"
          " mpfp exact max % | mpfp exact Σ|d|² | Σ|d|² ratio at equal planarity |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        stat = "–" if r[9] is None else f"{r[9]:.1e}"
        print(f"| {r[0]} | {r[1]} | {r[2]:.3g} | {r[3]:.0f} | {r[4]:.2g} | {r[5]:.3e} | {r[6]:.0f} |"
              f" {r[7]:.2g} | {r[8]:.3e} | {stat} | {r[8] / r[5]:.3f} | {r[3] / r[6]:.1f}× |"
              f" {r[10]:.2g} | {r[11]:.4e} | {r[8] / r[11]:.4f} |")


if __name__ == "__main__":
    main()
