"""Deform a near-planar hexagon-dominant mesh with numpy arrays, then planarize it exactly.

    python crates/polyaffine-py/examples/deform_and_planarize.py [MESH] [-o OUT.obj]

Without MESH it uses the repository's MIT-licensed six_planarized.obj.
"""

import argparse
import pathlib

import numpy as np

import polyaffine as pa

HERE = pathlib.Path(__file__).resolve().parent
DEFAULT = HERE.parents[1] / "polyaffine" / "tests" / "data" / "six_planarized.obj"

parser = argparse.ArgumentParser()
parser.add_argument("mesh", nargs="?", default=DEFAULT)
parser.add_argument("-o", "--output", default=None)
args = parser.parse_args()

V, F = pa.read_mesh(args.mesh)
print(f"{len(V)} vertices, {len(F)} faces, planarity max {pa.planarity(V, F).max():.3e} %")

# Hold one end (10 % of the longest axis), lift and turn the other: the deform setup format
# of the CLI, as a dict.
setup = {
    "roi": "all",
    "relative": True,
    "handles": [
        {"box": {"min": [0, 0, 0], "max": [0.1, 1, 1]}},
        {"box": {"min": [0.9, 0, 0], "max": [1, 1, 1]}, "rotate": {"axis": [0, 1, 0], "degrees": 30}},
    ],
}
deformer = pa.Deformer(V, F, setup, energy="arap", lam=1.0)
X, report = deformer.solve()
print(
    f"deform: {report['iterations']} iterations, planarity max "
    f"{report['output_planarity']['max']:.3e} %, rigidity error {report['rigidity_error']:.3f}"
)

# An interactive loop: move the handle, re-solve without refactoring.
for degrees in (35, 40, 45):
    deformer.set_handle_transform(1, rotate={"axis": [0, 1, 0], "degrees": degrees})
    X, report = deformer.solve()
    print(f"  {degrees}°: {report['timings_ms']['total']:.1f} ms")

# Make every face exactly planar again with the least movement.
Y, prep = pa.planarize(X, F)
print(
    f"planarize: planarity max {prep['output_planarity']['max']:.1e} %, "
    f"max move {prep['max_displacement']:.2e} of the diagonal, converged {prep['converged']}"
)
if args.output:
    pa.write_mesh(args.output, Y, F)
    print(f"wrote {args.output}")
