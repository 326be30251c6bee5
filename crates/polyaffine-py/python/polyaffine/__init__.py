"""polyaffine: polyhedral (planar-face) mesh modelling with per-face affine maps.

Python bindings of the polyaffine Rust library (after Vaxman, "Modeling Polyhedral Meshes
with Affine Maps", SGP 2012). Meshes are numpy arrays:

- ``V``: float64 array of shape (n, 3), the vertex positions;
- ``F``: the faces, either a list of integer arrays/lists (one per face, any degree >= 3,
  0-based vertex indices in cyclic order) or a pair ``(indices, offsets)`` in compressed
  row form: face f is ``indices[offsets[f]:offsets[f + 1]]`` and ``offsets[0] == 0``.

Bad input raises ``ValueError`` with the library's located message (file and line, or the
face/vertex/handle it is about), wrong types or shapes raise ``TypeError``, a missing file
``FileNotFoundError``, and a numerical breakdown :class:`NumericalError`. Every solver
releases the GIL while it computes, so other Python threads keep running.

Objects mirror the library, with its names and defaults: :class:`Deformer` (paper §3),
:func:`planarize`, :class:`Interpolator` (§4) and :class:`ShapeSpace` (§5). Their reports
are dicts with the same keys as the CLI's JSON reports.
"""

from __future__ import annotations

import json as _json
import os as _os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as _np

from . import _polyaffine as _native
from ._polyaffine import NumericalError, __version__

__all__ = [
    "__version__",
    "NumericalError",
    "read_mesh",
    "write_mesh",
    "info",
    "planarity",
    "slab_bend",
    "Deformer",
    "planarize",
    "Interpolator",
    "ShapeSpace",
    "faces_to_csr",
    "faces_to_list",
]

Faces = Union[Sequence[Sequence[int]], Tuple[Any, Any]]
PathLike = Union[str, "_os.PathLike[str]"]


def _positions(V: Any, name: str = "V") -> _np.ndarray:
    """V as a C-contiguous float64 (n, 3) array (no copy when it already is one)."""
    if isinstance(V, (str, bytes)) or V is None:
        raise TypeError(f"{name} must be an array of shape (n, 3), got {type(V).__name__}")
    a = V if isinstance(V, _np.ndarray) else _np.asarray(V)
    if a.dtype.kind not in "fiu":
        raise TypeError(
            f"{name} must be a real numeric array (float64 preferred), got dtype {a.dtype}"
        )
    if a.ndim != 2 or a.shape[1] != 3:
        raise TypeError(f"{name} must have shape (n, 3), got shape {a.shape}")
    return _np.ascontiguousarray(a, dtype=_np.float64)


def _index_array(a: Any, name: str) -> _np.ndarray:
    arr = a if isinstance(a, _np.ndarray) else _np.asarray(a)
    if arr.size == 0:
        return _np.zeros(0, dtype=_np.int64)
    if arr.dtype.kind not in "iu":
        raise TypeError(f"{name} must hold integers, got dtype {arr.dtype}")
    if arr.ndim != 1:
        raise TypeError(f"{name} must be one-dimensional, got shape {arr.shape}")
    if arr.dtype.kind == "u" and arr.size and int(arr.max()) > _np.iinfo(_np.int64).max:
        raise ValueError(f"{name}: index {int(arr.max())} is too large")
    return _np.ascontiguousarray(arr, dtype=_np.int64)


def faces_to_csr(F: Faces) -> Tuple[_np.ndarray, _np.ndarray]:
    """Faces in either accepted form -> ``(indices, offsets)``, int64 arrays."""
    if isinstance(F, tuple) and len(F) == 2 and all(
        isinstance(x, _np.ndarray) and x.ndim == 1 for x in F
    ):
        return _index_array(F[0], "F indices"), _index_array(F[1], "F offsets")
    if isinstance(F, _np.ndarray) and F.ndim == 2:
        # A uniform-degree face array (m, k), e.g. all quads.
        if F.dtype.kind not in "iu":
            raise TypeError(f"F must hold integers, got dtype {F.dtype}")
        m, k = F.shape
        return (
            _np.ascontiguousarray(F, dtype=_np.int64).reshape(-1),
            _np.arange(0, m * k + 1, k, dtype=_np.int64),
        )
    if isinstance(F, (str, bytes)) or not hasattr(F, "__iter__"):
        raise TypeError(
            "F must be a list of integer arrays (one per face) or a pair (indices, offsets), "
            f"got {type(F).__name__}"
        )
    faces = [_index_array(f, f"F[{i}]") for i, f in enumerate(F)]
    offsets = _np.zeros(len(faces) + 1, dtype=_np.int64)
    if faces:
        offsets[1:] = _np.cumsum([len(f) for f in faces])
        indices = _np.concatenate(faces)
    else:
        indices = _np.zeros(0, dtype=_np.int64)
    return indices, offsets


def faces_to_list(F: Faces) -> List[_np.ndarray]:
    """Faces in either accepted form -> a list of int64 arrays, one per face."""
    indices, offsets = faces_to_csr(F)
    return [indices[offsets[f] : offsets[f + 1]] for f in range(len(offsets) - 1)]


def _mesh(V: Any, F: Faces) -> Tuple[_np.ndarray, _np.ndarray, _np.ndarray]:
    indices, offsets = faces_to_csr(F)
    return _positions(V), indices, offsets


def _setup_args(setup: Any) -> Dict[str, Any]:
    """A setup given as a dict (the JSON object), JSON text, or a path to a JSON file."""
    if setup is None:
        return {}
    if isinstance(setup, dict):
        return {"setup_json": _json.dumps(setup)}
    if isinstance(setup, str) and setup.lstrip().startswith("{"):
        return {"setup_json": setup}
    if isinstance(setup, (str, _os.PathLike)):
        return {"setup_path": _os.fspath(setup)}
    raise TypeError(
        f"setup must be a dict, JSON text or a path to a setup file, got {type(setup).__name__}"
    )


def read_mesh(path: PathLike, csr: bool = False) -> Tuple[_np.ndarray, Faces]:
    """Reads an .obj, .off or .ply file: returns ``(V, F)``.

    ``F`` is a list of int64 arrays, or ``(indices, offsets)`` with ``csr=True``. OFF files
    written with 1-based indices are detected and shifted, as by ``polyaffine info``.
    """
    V, indices, offsets, _one_based = _native.read_mesh(_os.fspath(path))
    return V, ((indices, offsets) if csr else faces_to_list((indices, offsets)))


def write_mesh(path: PathLike, V: Any, F: Faces) -> None:
    """Writes ``(V, F)`` atomically; the format comes from the extension (.obj/.off/.ply).

    Coordinates keep full precision: reading the file back gives the same bits.
    """
    _native.write_mesh(_os.fspath(path), *_mesh(V, F))


def info(V_or_path: Any, F: Optional[Faces] = None) -> Dict[str, Any]:
    """The ``polyaffine info --json`` report of a mesh, as a dict.

    ``info(path)`` reads the file (and reports ``one_based`` as the CLI does);
    ``info(V, F)`` analyses arrays (``one_based`` is False).
    """
    if F is None:
        if isinstance(V_or_path, (str, _os.PathLike)):
            return _json.loads(_native.info_file_json(_os.fspath(V_or_path)))
        raise TypeError("info() takes a path, or V and F")
    return _json.loads(_native.info_json(*_mesh(V_or_path, F)))


def planarity(V: Any, F: Faces) -> _np.ndarray:
    """Per-face planarity in percent (the paper's measure; 0 for triangles), shape (m,)."""
    return _native.planarity(*_mesh(V, F))


def slab_bend(V: Any, F: Faces, degrees: float = 60.0) -> Dict[str, Any]:
    """The README's benchmark setup as a setup dict: along the longest bounding-box axis,
    hold the 10 % slab at one end and rotate the opposite 10 % slab by ``degrees``."""
    return _json.loads(_native.slab_bend_setup(*_mesh(V, F), float(degrees)))


class Deformer:
    """Handle-driven ARAP/ASAP editing with per-face affine maps (paper §3).

    ``Deformer(V, F, setup, energy="arap", lam=1.0, tol=1e-4, max_iters=50,
    weights="inverse-area", anderson=5, planarize=False)`` analyses the mesh, resolves the
    setup and factors the global matrix once. ``setup`` is the ``deform --setup`` JSON
    object as a dict, JSON text, or a path to the file (see the README): region of interest,
    handles, planar curves. ``lam`` is the CLI's ``--lambda``; the other options have the
    CLI's names and defaults. ``planarize=True`` runs ``deform --planarize``: after every
    solve, every face is made exactly planar with the handles and the vertices outside the
    ROI fixed.

    :meth:`solve` returns ``(V, report)``; the report has the keys of ``deform --report``.
    Between solves, :meth:`set_handle_transform` moves a handle without refactoring, so an
    interactive loop only pays for back-substitutions; each solve warm-starts from the
    previous one (:meth:`reset` forgets it).
    """

    def __init__(
        self,
        V: Any,
        F: Faces,
        setup: Any = None,
        energy: str = "arap",
        lam: float = 1.0,
        tol: float = 1e-4,
        max_iters: int = 50,
        weights: str = "inverse-area",
        anderson: int = 5,
        planarize: bool = False,
    ) -> None:
        self._native = _native.Deformer(
            *_mesh(V, F),
            energy=str(energy),
            lam=float(lam),
            tol=float(tol),
            max_iters=int(max_iters),
            weights=str(weights),
            anderson=int(anderson),
            planarize=bool(planarize),
            **_setup_args(setup),
        )

    def solve(self, targets: Any = None) -> Tuple[_np.ndarray, Dict[str, Any]]:
        """Solves and returns ``(V, report)``.

        ``targets``: None for the setup's (current) handle motions, or a (k, 3) array of
        positions for :attr:`handle_vertices`, in that order.
        """
        t = None if targets is None else _positions(targets, "targets")
        V, report = self._native.solve(t)
        return V, _json.loads(report)

    def set_handle_transform(
        self,
        i: int,
        translate: Optional[Sequence[float]] = None,
        rotate: Optional[Dict[str, Any]] = None,
        scale: Optional[float] = None,
        positions: Any = None,
    ) -> None:
        """Gives handle ``i`` a new motion, exactly as a handle object of the setup format.

        ``translate=[x, y, z]``, ``rotate={"axis": [x, y, z], "degrees": a, "center": [x, y,
        z]}`` (centre optional), ``scale=s`` (scale, then rotation, then translation, about
        the handle's rest centroid unless a centre is given), or ``positions`` ((k, 3), one
        per handle vertex). Nothing given: the handle stays at rest. The factorization is
        reused; call :meth:`solve` afterwards.
        """
        spec: Dict[str, Any] = {}
        if translate is not None:
            spec["translate"] = [float(x) for x in translate]
        if rotate is not None:
            if not isinstance(rotate, dict):
                raise TypeError("rotate must be a dict with 'axis', 'degrees' and optional 'center'")
            spec["rotate"] = rotate
        if scale is not None:
            spec["scale"] = float(scale)
        if positions is not None:
            spec["positions"] = _positions(positions, "positions").tolist()
        self._native.set_handle(int(i), _json.dumps(spec))

    @property
    def handle_vertices(self) -> _np.ndarray:
        """All handle vertices, handle by handle: the order :meth:`solve` expects targets."""
        return self._native.handle_vertices

    @property
    def handles(self) -> List[_np.ndarray]:
        """The vertices of each handle, in setup order."""
        return self._native.handles

    def setup_targets(self) -> _np.ndarray:
        """The handle targets the current handle motions give, (k, 3)."""
        return self._native.setup_targets()

    def reset(self) -> None:
        """Forgets the warm start: the next solve starts from the rest pose."""
        self._native.reset()


def planarize(
    V: Any,
    F: Faces,
    fixed: Any = None,
    tol: float = 1e-8,
    closeness: float = 1.0,
    fairness: float = 0.0,
    max_iters: int = 100,
) -> Tuple[_np.ndarray, Dict[str, Any]]:
    """Makes every face planar to ``tol`` percent, with a closeness term that keeps the
    vertices near the input (the CLI's default ``planarize``; not the least-movement KKT
    point, which only ``planarize --least-movement`` computes).

    ``fixed``: None, vertex indices that must not move, or a setup (dict, JSON text or
    path) as ``planarize --fixed``: handles go to their targets and stay there, vertices
    outside the ROI stay where they are. Returns ``(V, report)`` with the keys of
    ``planarize --report``; an impossible fixed set is not an error: the best
    least-squares result comes back with ``report["converged"] == False``.
    """
    kwargs: Dict[str, Any] = dict(
        tol=float(tol), closeness=float(closeness), fairness=float(fairness),
        max_iters=int(max_iters),
    )
    if isinstance(fixed, (dict, str, _os.PathLike)):
        kwargs.update(_setup_args(fixed))
    elif fixed is not None:
        kwargs["fixed"] = _index_array(fixed, "fixed")
    V2, report = _native.planarize(*_mesh(V, F), **kwargs)
    return V2, _json.loads(report)


class Interpolator:
    """Interpolation, extrapolation and blending of poses of one mesh (paper §4).

    ``Interpolator(V, F, targets, lam=1.0, weights="inverse-area")``: ``targets`` is one
    (n, 3) array or a list of them (same connectivity as ``V, F``). :meth:`frame` gives the
    mesh at ``t`` (one target; t = 0 is V, t = 1 the target, outside [0, 1] it
    extrapolates) or for ``weights`` (one per target).
    """

    def __init__(
        self, V: Any, F: Faces, targets: Any, lam: float = 1.0, weights: str = "inverse-area"
    ) -> None:
        if isinstance(targets, _np.ndarray) and targets.ndim == 2:
            targets = [targets]
        if isinstance(targets, (str, bytes)) or not hasattr(targets, "__iter__"):
            raise TypeError("targets must be an (n, 3) array or a list of them")
        ts = [_positions(t, f"targets[{k}]") for k, t in enumerate(targets)]
        self._native = _native.Interpolator(
            *_mesh(V, F), ts, lam=float(lam), weights=str(weights)
        )
        self.last_report: Optional[Dict[str, Any]] = None

    def frame(
        self, t: Optional[float] = None, weights: Optional[Sequence[float]] = None
    ) -> _np.ndarray:
        """The positions at ``t`` or for ``weights`` (give exactly one).

        The frame's report (``output_planarity``, ``max_constraint_error``, ``solve_ms``, as
        in ``interpolate``'s report.json) is kept in :attr:`last_report`.
        """
        if (t is None) == (weights is None):
            raise TypeError("frame() takes exactly one of t or weights")
        if t is not None:
            V, report = self._native.frame(float(t))
        else:
            V, report = self._native.blend([float(w) for w in weights])
        self.last_report = _json.loads(report)
        return V

    @property
    def num_targets(self) -> int:
        return self._native.num_targets


class ShapeSpace:
    """The shape space of a planar mesh (paper §5): its affine null space and its modes. The
    dimension is the numerical rank at a singular-value gap; ``.report["dimension_exact"]``
    is true only for a gap of at least 1e3 (and false in the sparse solver, whose dimension
    is the App. B count).

    ``ShapeSpace(V, F, energy="similarity+dirichlet", modes=8, tol=None,
    trivial="affine", solver="auto")``. ``energy`` is the mix of ``explore --energy`` as a
    dict of weights, or names joined by ``+`` with weight 1 each (the default
    ``"similarity+dirichlet"`` is the CLI's ``similarity=1,dirichlet=1``).
    ``trivial`` is ``"affine"``, ``"similarity"`` or ``"none"``; ``solver`` ``"auto"``,
    ``"dense"`` or ``"sparse"``.
    """

    def __init__(
        self,
        V: Any,
        F: Faces,
        energy: Union[str, Dict[str, float]] = "similarity+dirichlet",
        modes: int = 8,
        tol: Optional[float] = None,
        trivial: str = "affine",
        solver: str = "auto",
    ) -> None:
        mix = _energy_mix(energy)
        self._native = _native.ShapeSpace(
            *_mesh(V, F),
            similarity=mix["similarity"],
            dirichlet=mix["dirichlet"],
            modes=int(modes),
            tol=None if tol is None else float(tol),
            trivial=str(trivial),
            solver=str(solver),
        )

    def modes(self, k: int) -> Tuple[_np.ndarray, _np.ndarray]:
        """The k lowest non-trivial modes: ``(eigenvalues (k,), displacements (k, n, 3))``.

        A displacement is the motion at amplitude 1, in mesh units (its largest vertex move
        is one bounding-box diagonal). More modes than computed recomputes the space.
        """
        return self._native.modes(int(k))

    def at(self, i: int, j: int, u: float, v: float) -> _np.ndarray:
        """The mesh at ``origin + u·mode_i + v·mode_j`` (u, v in bbox diagonals)."""
        return self._native.at(int(i), int(j), float(u), float(v))

    def origin(self) -> _np.ndarray:
        """The expansion point of the modes (the input mesh, relaxed), (n, 3)."""
        return self._native.origin()

    @property
    def report(self) -> Dict[str, Any]:
        """Dimension, eigenvalues, tolerances, timings: the keys of explore's modes.json."""
        return _json.loads(self._native.report_json())


def _energy_mix(energy: Union[str, Dict[str, float]]) -> Dict[str, float]:
    if isinstance(energy, str):
        names = [n.strip() for n in energy.split("+") if n.strip()]
        mix = {"similarity": 0.0, "dirichlet": 0.0}
        for n in names:
            if n not in mix:
                raise ValueError(f"energy: unknown energy '{n}' (use similarity and/or dirichlet)")
            mix[n] = 1.0
        return mix
    if isinstance(energy, dict):
        unknown = set(energy) - {"similarity", "dirichlet"}
        if unknown:
            raise ValueError(
                f"energy: unknown energy '{sorted(unknown)[0]}' (use similarity and/or dirichlet)"
            )
        return {
            "similarity": float(energy.get("similarity", 0.0)),
            "dirichlet": float(energy.get("dirichlet", 0.0)),
        }
    raise TypeError(f"energy must be a dict or a name, got {type(energy).__name__}")
