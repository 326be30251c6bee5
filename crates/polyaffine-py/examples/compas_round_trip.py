"""COMPAS round trip: a compas Mesh -> numpy -> planarize -> a compas Mesh.

    pip install compas
    python crates/polyaffine-py/examples/compas_round_trip.py
"""

import pathlib

import polyaffine as pa
from polyaffine.compas import from_compas, to_compas

HERE = pathlib.Path(__file__).resolve().parent
MESH = HERE.parents[1] / "polyaffine" / "tests" / "data" / "quadmesh.obj"

V, F = pa.read_mesh(MESH)
mesh = to_compas(V, F)  # a compas.datastructures.Mesh, keys = row indices
print(mesh)

V, F, keys = from_compas(mesh)
X, report = pa.planarize(V, F)
print(f"planarity {report['input_planarity']['max']:.3f} % -> {report['output_planarity']['max']:.1e} %")

# Write the result back onto the COMPAS mesh through its own keys.
for row, key in enumerate(keys):
    mesh.vertex_attributes(key, "xyz", X[row].tolist())
print(f"{mesh.number_of_vertices()} vertices updated")
result = to_compas(X, F)
print(result)
