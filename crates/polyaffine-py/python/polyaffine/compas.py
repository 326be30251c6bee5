"""COMPAS adapter: ``compas.datastructures.Mesh`` <-> ``(V, F)`` numpy arrays.

Import this module only where COMPAS is installed (``pip install compas``); ``import
polyaffine`` itself never needs it.
"""

from __future__ import annotations

from typing import Any, Dict, List, Tuple

import numpy as np

try:
    from compas.datastructures import Mesh as _CompasMesh
except ImportError as e:  # pragma: no cover - depends on the environment
    raise ImportError(
        "polyaffine.compas needs COMPAS: pip install compas (or polyaffine[compas])"
    ) from e

from . import faces_to_list

__all__ = ["from_compas", "to_compas"]


def from_compas(mesh: Any) -> Tuple[np.ndarray, List[np.ndarray], List[Any]]:
    """A COMPAS mesh as ``(V, F, keys)``.

    ``V`` is float64 (n, 3) in the order of ``keys`` (the COMPAS vertex keys, which need not
    be 0..n-1), ``F`` a list of int64 arrays of row indices into ``V``, in COMPAS face order.
    ``keys[i]`` is the COMPAS key of row i, so results map back with
    ``{k: X[i] for i, k in enumerate(keys)}``.
    """
    keys = list(mesh.vertices())
    row: Dict[Any, int] = {k: i for i, k in enumerate(keys)}
    V = np.array([mesh.vertex_coordinates(k) for k in keys], dtype=np.float64).reshape(-1, 3)
    F = [
        np.array([row[k] for k in mesh.face_vertices(f)], dtype=np.int64)
        for f in mesh.faces()
    ]
    return V, F, keys


def to_compas(V: Any, F: Any, cls: Any = None) -> Any:
    """``(V, F)`` (either face form) as a COMPAS mesh (``cls``: a Mesh subclass, optional).

    Vertex keys are the row indices of ``V``.
    """
    cls = cls or _CompasMesh
    V = np.asarray(V, dtype=np.float64)
    faces = [[int(v) for v in f] for f in faces_to_list(F)]
    return cls.from_vertices_and_faces(V.tolist(), faces)
