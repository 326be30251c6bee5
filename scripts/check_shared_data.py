#!/usr/bin/env python3
"""Acceptance check: `polyaffine info --json` on every mesh in ../shared/data must
reproduce the table in ../shared/data/SOURCES.md: V, F, face degrees, boundary loops, chi and
components exactly, planarity max/mean within 1 % relative. Files with a "(welded: ...)"
entry are checked twice, as read and after `--weld TOL`.

Not part of the test suite (CI has no shared folder). Python 3 standard library only.

    cargo build --release && python3 scripts/check_shared_data.py

Exits 1 on any mismatch, 2 if the data or the binary is missing.
"""

import argparse
import json
import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

# Weld tolerances, as fractions of the bounding-box diagonal (`info --weld` snaps to a grid
# of that cell size). SOURCES.md's welded catenoid3.off figures (V=6359, 52 loops, chi -600,
# 37 components) are those of a 1e-7 snap: the soup's copies of one point differ in their
# 6th significant digit, so that small a cell merges only part of them. A cell of 1e-4 or more
# welds it into the clean catenoid annulus (V=3400, 2 loops, chi 0). suzanne.obj's duplicates
# are exact.
WELD_TOL = {"catenoid3.off": 1e-7, "suzanne.obj": 1e-7}
REL_TOL = 0.01


def parse_sources(path):
    """Rows of the SOURCES.md table as dicts of expected figures (one per check)."""
    checks = []
    for line in path.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 6 or not re.search(r"\.(off|obj|ply)$", cells[0]):
            continue
        name, v, f, degrees, topo, plan = cells[:6]
        exp = {
            "vertices": int(v),
            "faces": int(f),
            "face_degrees": {
                d: int(n) for d, n in (p.split(":") for p in degrees.replace(" ", "").split(","))
            },
        }
        m = re.match(r"(open|closed), (\d+) boundary loops, chi (-?\d+), (\d+) comp", topo)
        if not m:
            raise SystemExit(f"cannot parse topology of {name}: {topo!r}")
        exp.update(boundary_loops=int(m[2]), euler_characteristic=int(m[3]), components=int(m[4]))
        pm = re.match(r"([-+0-9.eE]+) / ([-+0-9.eE]+)", plan)
        if pm:
            exp["planarity_max"], exp["planarity_mean"] = float(pm[1]), float(pm[2])
        checks.append((name, None, exp))
        w = re.search(r"welded: V=(\d+), (\d+) loops, chi (-?\d+), (\d+) comp", topo)
        if w:
            wexp = dict(exp)
            wexp.update(
                vertices=int(w[1]),
                boundary_loops=int(w[2]),
                euler_characteristic=int(w[3]),
                components=int(w[4]),
            )
            checks.append((name, WELD_TOL.get(name, 1e-6), wexp))
    return checks


def close(got, want):
    if want == 0:
        return abs(got) <= 1e-12
    return abs(got - want) <= REL_TOL * abs(want)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=REPO / "target/release/polyaffine", type=Path)
    ap.add_argument("--data", default=REPO.parent / "shared/data", type=Path)
    args = ap.parse_args()
    sources = args.data / "SOURCES.md"
    if not sources.is_file():
        print(
            f"no {sources}.\n"
            "This check needs the project's shared mesh collection: a folder with SOURCES.md\n"
            "(the table of expected figures) and the meshes it lists, by default ../shared/data\n"
            "next to the repository. A clone does not include it (the meshes have their own\n"
            "licences); give its location with --data DIR. The test suite does not need it.",
            file=sys.stderr,
        )
        return 2
    if not args.bin.is_file():
        print(f"no binary {args.bin}: run `cargo build --release` first", file=sys.stderr)
        return 2

    failures = 0
    header = f"{'file':42} {'weld':>6}  {'V':>6} {'F':>6} {'loops':>5} {'chi':>5} {'comp':>5} {'plan max':>10} {'plan mean':>10}  result"
    print(header)
    print("-" * len(header))
    for name, weld, exp in parse_sources(sources):
        cmd = [str(args.bin), "info", str(args.data / name), "--json"]
        if weld is not None:
            cmd += ["--weld", repr(weld)]
        run = subprocess.run(cmd, capture_output=True, text=True)
        label = f"{name:42} {'' if weld is None else f'{weld:g}':>6}"
        if run.returncode != 0:
            print(f"{label}  FAILED (exit {run.returncode}): {run.stderr.strip()}")
            failures += 1
            continue
        got = json.loads(run.stdout)
        bad = []
        for key in ("vertices", "faces", "face_degrees", "boundary_loops", "euler_characteristic", "components"):
            if got[key] != exp[key]:
                bad.append(f"{key} {got[key]} != {exp[key]}")
        if "planarity_max" in exp:
            for key in ("max", "mean"):
                g, w = got["planarity"][key], exp[f"planarity_{key}"]
                if not close(g, w):
                    bad.append(f"planarity {key} {g:.4g} vs {w:.4g}")
        elif got["planarity"]["max"] != 0:
            bad.append("expected no planarity (triangles only)")
        p = got["planarity"]
        print(
            f"{label}  {got['vertices']:>6} {got['faces']:>6} {got['boundary_loops']:>5} "
            f"{got['euler_characteristic']:>5} {got['components']:>5} {p['max']:>10.4g} {p['mean']:>10.4g}  "
            + ("ok" if not bad else "MISMATCH: " + "; ".join(bad))
        )
        failures += bool(bad)
    print(f"\n{failures} mismatching check(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
