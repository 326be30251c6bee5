#!/usr/bin/env python3
"""polyaffine's planar space (`deform --space planar`) against ShapeOp on the edits of the
planar-space docs (docs/planar-space.md): exact planarity against a soft solver.

Not part of the test suite. Needs a release build (`cargo build --release`) and, in a venv,
`pip install compas_shapeop==0.1.2 compas numpy` (ShapeOp's Python wrapper from PyPI). The
meshes are read from /work/shared/data (or --data).

The edits (each solver gets the same held vertices and the same target positions):
  * six: six_planarized.obj, hold the larger boundary loop (the outer rim), lift the
    other (the hole) by 1 in z;
  * quadmesh: quadmesh_planar.obj, hold the 10 % slab at the low end of the longest bbox
    axis, rotate the 10 % slab at the high end by 45 degrees about the middle axis through
    its centroid (the slab bend of `bench deform`, at 45 degrees);
  * yas: YasIsland.off, the same slab bend.

ShapeOp, as in the issue: an edge-strain constraint (range [1, 1], weight 1) on every edge,
a plane constraint (weight 1) on every face of degree >= 4, a closeness constraint with
position (weight 1e5) on every held vertex, `init()`, `solve(1000)`; its handle vertices
are then reported as they end (not snapped). polyaffine: `deform --space planar` with the
setup written as explicit vertex lists.

Measured on the result: planarity max (percent, the paper's measure as polyaffine computes
it) over the faces with a free vertex, mean and max edge strain | |e|/|e0| - 1 |, max and
min edge ratio, max vertex move over the handle move, max handle error over the diagonal,
and time (polyaffine: the whole `deform` command, its report's timings_ms.total: read,
affine warm start, planar solve, write; ShapeOp: init + solve); for polyaffine also its
SQP iterations, factorizations, convergence and stationarity. Prints one JSON line per
(edit, solver).

    /tmp/venv/bin/python scripts/compare_shapeop.py [--data DIR] [--iterations 1000]
        [--no-shapeop] [--only NAME] [--deform-args "--face-weight 0.5 --bending 1"] [--trace]
        [--repeat N] [--affine-time]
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

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# POLYAFFINE_BIN overrides the binary (e.g. a saved "before" build, to alternate the two).
POLYAFFINE = os.environ.get("POLYAFFINE_BIN", os.path.join(ROOT, "target", "release", "polyaffine"))


def read_mesh(path):
    v, f = [], []
    with open(path) as fh:
        if path.endswith(".off"):
            toks = fh.read().split()
            assert toks[0] == "OFF"
            nv, nf = int(toks[1]), int(toks[2])
            i = 4
            for _ in range(nv):
                v.append([float(t) for t in toks[i:i + 3]])
                i += 3
            for _ in range(nf):
                n = int(toks[i])
                f.append([int(t) for t in toks[i + 1:i + 1 + n]])
                i += 1 + n
        else:
            for line in fh:
                s = line.split()
                if not s:
                    continue
                if s[0] == "v":
                    v.append([float(t) for t in s[1:4]])
                elif s[0] == "f":
                    f.append([int(t.split("/")[0]) - 1 for t in s[1:]])
    return np.array(v), f


def edges(faces):
    e = set()
    for f in faces:
        for i in range(len(f)):
            a, b = f[i], f[(i + 1) % len(f)]
            e.add((min(a, b), max(a, b)))
    return np.array(sorted(e))


def boundary_loops(faces):
    count = {}
    nxt = {}
    for f in faces:
        for i in range(len(f)):
            a, b = f[i], f[(i + 1) % len(f)]
            key = (min(a, b), max(a, b))
            count[key] = count.get(key, 0) + 1
            nxt.setdefault(a, []).append(b)
    adj = {}
    for (a, b), c in count.items():
        if c == 1:
            adj.setdefault(a, []).append(b)
            adj.setdefault(b, []).append(a)
    seen, loops = set(), []
    for s in adj:
        if s in seen:
            continue
        loop, prev, cur = [], None, s
        while cur not in seen:
            seen.add(cur)
            loop.append(cur)
            nb = [u for u in adj[cur] if u != prev and u not in seen]
            if not nb:
                break
            prev, cur = cur, nb[0]
        loops.append(loop)
    return loops


def quad_planarity(a, b, c, d):
    d1, d2 = c - a, d - b
    mean_len = 0.5 * (np.linalg.norm(d1) + np.linalg.norm(d2))
    if mean_len == 0.0:
        return 0.0
    diag = np.cross(d1, d2)
    vol = abs(np.dot(b - a, diag))
    corners = max(
        np.linalg.norm(np.cross(b - a, d - a)),
        np.linalg.norm(np.cross(c - b, a - b)),
        np.linalg.norm(np.cross(d - c, b - c)),
        np.linalg.norm(np.cross(a - d, c - d)),
    )
    den = max(np.linalg.norm(diag), 0.1 * corners)
    return 0.0 if den == 0.0 else 100.0 * vol / den / mean_len


def polygon_planarity(p):
    n = len(p)
    if n <= 3:
        return 0.0
    if n == 4:
        return quad_planarity(*p)
    return sum(quad_planarity(p[i], p[(i + 1) % n], p[(i + 2) % n], p[(i + 3) % n]) for i in range(n)) / n


def rotation(axis, degrees):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    t = math.radians(degrees)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(t) * k + (1 - math.cos(t)) * k @ k


def lift_edit(v, f):
    loops = sorted(boundary_loops(f), key=len, reverse=True)
    held, lifted = loops[0], loops[1]
    targets = {i: v[i] for i in held}
    targets.update({i: v[i] + np.array([0.0, 0.0, 1.0]) for i in lifted})
    return targets, 1.0


def slab_bend(v, degrees=45.0):
    lo, hi = v.min(axis=0), v.max(axis=0)
    ext = hi - lo
    axes = sorted(range(3), key=lambda a: -ext[a])
    long, mid = axes[0], axes[1]
    t = (v[:, long] - lo[long]) / ext[long]
    low = [i for i in range(len(v)) if t[i] <= 0.1]
    high = [i for i in range(len(v)) if t[i] >= 0.9]
    axis = np.zeros(3)
    axis[mid] = 1.0
    r = rotation(axis, degrees)
    c = v[high].mean(axis=0)
    targets = {i: v[i] for i in low}
    targets.update({i: c + r @ (v[i] - c) for i in high})
    move = max(np.linalg.norm(targets[i] - v[i]) for i in high)
    return targets, move


def metrics(name, solver, rest, faces, out, targets, handle_move, seconds):
    e = edges(faces)
    l0 = np.linalg.norm(rest[e[:, 0]] - rest[e[:, 1]], axis=1)
    l1 = np.linalg.norm(out[e[:, 0]] - out[e[:, 1]], axis=1)
    ratio = l1 / l0
    strain = np.abs(ratio - 1.0)
    held = set(targets)
    planarity = max(
        (polygon_planarity([out[i] for i in f]) for f in faces if len(f) >= 4 and any(i not in held for i in f)),
        default=0.0,
    )
    diag = np.linalg.norm(rest.max(axis=0) - rest.min(axis=0))
    handle_error = max(np.linalg.norm(out[i] - t) for i, t in targets.items()) / diag
    return {
        "edit": name,
        "solver": solver,
        "planarity_max_percent": planarity,
        "mean_edge_strain": float(strain.mean()),
        "max_edge_strain": float(strain.max()),
        "max_edge_ratio": float(ratio.max()),
        "min_edge_ratio": float(ratio.min()),
        "max_move_over_handle_move": float(np.linalg.norm(out - rest, axis=1).max() / handle_move),
        "max_handle_error_over_diagonal": float(handle_error),
        "time_s": seconds,
    }


def run_polyaffine(mesh_path, targets, tmp, extra=(), trace=False, space="planar"):
    # (A vertex selection is resolved in increasing index order: positions follow it.)
    order = sorted(targets)
    setup = {
        "roi": "all",
        "handles": [{"vertices": [int(i) for i in order], "positions": [list(map(float, targets[i])) for i in order]}],
    }
    sp = os.path.join(tmp, "setup.json")
    with open(sp, "w") as fh:
        json.dump(setup, fh)
    ext = os.path.splitext(mesh_path)[1]
    out = os.path.join(tmp, "out" + ext)
    rep = os.path.join(tmp, "report.json")
    cmd = [POLYAFFINE, "deform", mesh_path, "--setup", sp, "--space", space, "-o", out, "--report", rep, *extra]
    env = dict(os.environ, POLYAFFINE_PLANARIZE_TRACE="1") if trace else None
    done = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed: {done.stderr}")
    with open(rep) as fh:
        report = json.load(fh)
    positions, _ = read_mesh(out)
    # The whole command (read, affine warm start, planar solve, write): timings_ms.total.
    space = report["space"]
    if trace:
        # The trace's factorization counts per cause (warm start, then the SQP's).
        space["factorizations_by_cause"] = [
            line for line in done.stderr.splitlines() if "warm-start retraction" in line or "factorizations:" in line
        ]
    return positions, report["timings_ms"]["total"] / 1e3, space


def run_shapeop(rest, faces, targets, iterations):
    from compas_shapeop.shapeop import Solver

    t0 = time.perf_counter()
    s = Solver()
    s.points = rest.copy()
    for a, b in edges(faces):
        s.add_edge_strain_constraint(int(a), int(b), 1.0, 1.0, 1.0)
    for f in faces:
        if len(f) >= 4:
            s.add_plane_constraint([int(i) for i in f], 1.0)
    for i, t in targets.items():
        s.add_closeness_constraint_with_position(int(i), 1e5, float(t[0]), float(t[1]), float(t[2]))
    s.init()
    s.solve(iterations)
    out = np.array(s.points, dtype=float).copy()
    return out, time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", default="/work/shared/data")
    ap.add_argument("--iterations", type=int, default=1000)
    ap.add_argument("--no-shapeop", action="store_true", help="only run polyaffine")
    ap.add_argument("--only", help="only the edits whose name contains this")
    ap.add_argument("--deform-args", default="", help="extra `deform` arguments (space-separated)")
    ap.add_argument(
        "--repeat",
        type=int,
        default=1,
        help="run polyaffine N times and report the shortest time (the machine is shared)",
    )
    ap.add_argument(
        "--affine-time",
        action="store_true",
        help="also time `deform --space affine` on the same setup (key affine_time_s, same --repeat)",
    )
    ap.add_argument(
        "--trace",
        action="store_true",
        help="run `deform` with POLYAFFINE_PLANARIZE_TRACE=1 and report its factorizations per cause",
    )
    args = ap.parse_args()
    if not os.path.exists(POLYAFFINE):
        sys.exit(f"{POLYAFFINE} not found: run `cargo build --release` first")
    edits = [
        ("six lift", "six_planarized.obj", lift_edit),
        ("quadmesh bend 45", "quadmesh_planar.obj", lambda v, f: slab_bend(v)),
        ("YasIsland bend 45", "YasIsland.off", lambda v, f: slab_bend(v)),
    ]
    with tempfile.TemporaryDirectory() as tmp:
        for name, file, edit in edits:
            if args.only and args.only not in name:
                continue
            path = os.path.join(args.data, file)
            rest, faces = read_mesh(path)
            targets, move = edit(rest, faces)
            out, secs, space = run_polyaffine(path, targets, tmp, args.deform_args.split(), args.trace)
            for _ in range(args.repeat - 1):
                secs = min(secs, run_polyaffine(path, targets, tmp, args.deform_args.split())[1])
            affine_secs = None
            if args.affine_time:
                affine_secs = min(
                    run_polyaffine(path, targets, tmp, args.deform_args.split(), space="affine")[1]
                    for _ in range(args.repeat)
                )
            m = metrics(name, "polyaffine planar", rest, faces, out, targets, move, secs)
            m["converged"] = space["converged"]
            m["stationarity_residual"] = space.get("stationarity_residual")
            m["iterations"] = space["iterations"]
            m["factorizations"] = space.get("factorizations")
            if affine_secs is not None:
                m["affine_time_s"] = affine_secs
                m["time_over_affine"] = secs / affine_secs
            if args.trace:
                m["factorizations_by_cause"] = space["factorizations_by_cause"]
            print(json.dumps(m), flush=True)
            if args.no_shapeop:
                continue
            out, secs = run_shapeop(rest, faces, targets, args.iterations)
            print(json.dumps(metrics(name, f"shapeop {args.iterations} it", rest, faces, out, targets, move, secs)), flush=True)


if __name__ == "__main__":
    main()
