"""Type stubs of the native module. Use the documented wrappers in ``polyaffine`` instead:
they accept every face form and coerce dtypes; these take exactly float64 (n, 3) positions
and int64 CSR faces ``(indices, offsets)``. Reports come back as JSON text."""

from os import PathLike
from typing import List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

class NumericalError(RuntimeError): ...

_F64 = npt.NDArray[np.float64]
_I64 = npt.NDArray[np.int64]
_Path = Union[str, PathLike[str]]

def read_mesh(path: _Path) -> Tuple[_F64, _I64, _I64, bool]: ...
def write_mesh(path: _Path, v: _F64, indices: _I64, offsets: _I64) -> None: ...
def info_json(v: _F64, indices: _I64, offsets: _I64) -> str: ...
def info_file_json(path: _Path) -> str: ...
def planarity(v: _F64, indices: _I64, offsets: _I64) -> _F64: ...
def slab_bend_setup(v: _F64, indices: _I64, offsets: _I64, degrees: float) -> str: ...
def planarize(
    v: _F64,
    indices: _I64,
    offsets: _I64,
    fixed: Optional[_I64] = None,
    setup_json: Optional[str] = None,
    setup_path: Optional[_Path] = None,
    tol: float = 1e-8,
    closeness: float = 1.0,
    fairness: float = 0.0,
    max_iters: int = 100,
) -> Tuple[_F64, str]: ...

class Deformer:
    def __init__(
        self,
        v: _F64,
        indices: _I64,
        offsets: _I64,
        setup_json: Optional[str] = None,
        setup_path: Optional[_Path] = None,
        energy: str = "arap",
        lam: float = 1.0,
        tol: float = 1e-4,
        max_iters: int = 50,
        weights: str = "inverse-area",
        anderson: int = 5,
        planarize: bool = False,
    ) -> None: ...
    def solve(self, targets: Optional[_F64] = None) -> Tuple[_F64, str]: ...
    def set_handle(self, i: int, spec_json: str) -> None: ...
    @property
    def handle_vertices(self) -> _I64: ...
    @property
    def handles(self) -> List[_I64]: ...
    def setup_targets(self) -> _F64: ...
    def reset(self) -> None: ...

class Interpolator:
    def __init__(
        self,
        v: _F64,
        indices: _I64,
        offsets: _I64,
        targets: List[_F64],
        lam: float = 1.0,
        weights: str = "inverse-area",
    ) -> None: ...
    def frame(self, t: float) -> Tuple[_F64, str]: ...
    def blend(self, weights: List[float]) -> Tuple[_F64, str]: ...
    @property
    def num_targets(self) -> int: ...

class ShapeSpace:
    def __init__(
        self,
        v: _F64,
        indices: _I64,
        offsets: _I64,
        similarity: float = 1.0,
        dirichlet: float = 1.0,
        modes: int = 8,
        tol: Optional[float] = None,
        trivial: str = "affine",
        solver: str = "auto",
    ) -> None: ...
    def modes(self, k: int) -> Tuple[_F64, npt.NDArray[np.float64]]: ...
    def at(self, i: int, j: int, u: float, v: float) -> _F64: ...
    def origin(self) -> _F64: ...
    def report_json(self) -> str: ...
