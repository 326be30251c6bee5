#!/usr/bin/env python3
"""Per-iteration cost of polyaffine's ARAP against libigl's igl.ARAP, in one run.

Not part of the test suite. Needs `pip install libigl==2.6.3 numpy` and a release build
(`cargo build --release`). The problem: a 200 x 200-vertex height-field grid
over the unit square, every quad split into two triangles (40k vertices, 79k triangles),
the slab x < 0.1 held and the slab x > 0.9 rotated by 45 degrees about the y axis through
its centroid. Both solvers get the same handle vertices and the same explicit target
positions (written into the setup as "positions").

  * polyaffine: `polyaffine deform GRID --setup SETUP -o OUT --report R --max-iters K`;
    the report's `timings_ms.per_iteration` (setup and factorization excluded).
  * libigl: `igl.ARAPData()` with `max_iter = K`, `igl.arap_precomputation(V, F, 3, b, data)`
    (excluded), then `igl.arap_solve(bc, data, U0)` timed and divided by K (libigl 2.6.3's
    Python bindings expose ARAP this way; its default energy for triangle meshes is
    spokes-and-rims).

The energies differ (polyaffine: face-based ARAP of the affine maps plus the Dirichlet
term, eq. 6; libigl: its default spokes-and-rims ARAP), so this compares the cost of an
iteration, not the shapes. Prints one JSON line per solver and the ratio.

    python3 scripts/compare_libigl_arap.py [--n 200] [--iters 10] [--repeat 3]
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np


def grid(n):
    xs = np.linspace(0.0, 1.0, n)
    x, y = np.meshgrid(xs, xs, indexing="xy")
    z = 0.08 * np.sin(3.0 * x) * np.cos(2.0 * y)
    v = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    f = []
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            b, c, d = a + 1, a + n + 1, a + n
            f.append([a, b, c])
            f.append([a, c, d])
    return v, np.array(f, dtype=np.int64)


def rotate_y(points, degrees):
    c = points.mean(axis=0)
    t = math.radians(degrees)
    r = np.array([[math.cos(t), 0.0, math.sin(t)], [0.0, 1.0, 0.0], [-math.sin(t), 0.0, math.cos(t)]])
    return (points - c) @ r.T + c


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--iters", type=int, default=10)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--bin", default=os.path.join(os.path.dirname(__file__), "..", "target", "release", "polyaffine"))
    args = ap.parse_args()

    import igl  # noqa: E402 (only needed here)

    v, f = grid(args.n)
    held = np.nonzero(v[:, 0] < 0.1)[0]
    moved = np.nonzero(v[:, 0] > 0.9)[0]
    target_moved = rotate_y(v[moved], 45.0)

    with tempfile.TemporaryDirectory() as tmp:
        mesh = os.path.join(tmp, "grid.obj")
        with open(mesh, "w") as fh:
            fh.writelines(f"v {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}\n" for p in v)
            fh.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in f)
        setup = os.path.join(tmp, "setup.json")
        with open(setup, "w") as fh:
            json.dump({"roi": "all", "handles": [
                {"vertices": held.tolist()},
                {"vertices": moved.tolist(), "positions": target_moved.tolist()}]}, fh)
        ours = []
        for _ in range(args.repeat):
            out, rep = os.path.join(tmp, "out.obj"), os.path.join(tmp, "r.json")
            for p in (out, rep):
                if os.path.exists(p):
                    os.remove(p)
            subprocess.run([args.bin, "deform", mesh, "--setup", setup, "-o", out, "--report", rep,
                            "--max-iters", str(args.iters), "--tol", "1e-12"], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            with open(rep) as fh:
                r = json.load(fh)
            ours.append(r["timings_ms"]["per_iteration"])
            ours_factor = r["timings_ms"]["factorize"]
            ours_steps = r.get("profile")

    b = np.concatenate([held, moved]).astype(np.int32)
    bc = np.concatenate([v[held], target_moved])
    data = igl.ARAPData()
    data.max_iter = args.iters
    t0 = time.perf_counter()
    igl.arap_precomputation(v, f, 3, b, data)
    igl_pre = (time.perf_counter() - t0) * 1e3
    theirs = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        igl.arap_solve(bc, data, v.copy())
        theirs.append((time.perf_counter() - t0) * 1e3 / args.iters)

    med = lambda xs: sorted(xs)[len(xs) // 2]
    print(json.dumps({"solver": "polyaffine", "per_iteration_ms": med(ours), "runs": ours,
                      "factorize_ms": ours_factor, "step_ms": ours_steps}))
    print(json.dumps({"solver": "libigl igl.ARAP", "per_iteration_ms": med(theirs), "runs": theirs,
                      "precompute_ms": igl_pre}))
    print(json.dumps({"ratio_ours_over_libigl": med(ours) / med(theirs),
                      "vertices": len(v), "triangles": len(f), "iterations": args.iters,
                      "load_average": os.getloadavg()[0]}))


if __name__ == "__main__":
    sys.exit(main())
