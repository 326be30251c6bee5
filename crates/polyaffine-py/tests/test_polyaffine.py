"""The Python bindings against the CLI (same library, same defaults: results must agree to
1e-12 of the bounding-box diagonal), plus located errors, type checks and GIL release."""

import json
import threading
import time

import numpy as np
import pytest

import polyaffine as pa
from conftest import TEST_DATA, shared

BEND = {
    "roi": "all",
    "relative": True,
    "handles": [
        {"box": {"min": [0, 0, 0], "max": [0.15, 1, 1]}},
        {
            "box": {"min": [0.85, 0, 0], "max": [1, 1, 1]},
            "rotate": {"axis": [0, 1, 0.3], "degrees": 40},
            "translate": [0.1, 0.0, 0.2],
        },
    ],
}


def diag(V):
    return float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))


def assert_close(A, B, V, tol=1e-12):
    assert A.shape == B.shape
    err = float(np.abs(A - B).max()) / diag(V)
    assert err <= tol, f"max difference {err:.3e} × diagonal"


# Keys only a command's report has (docs/reports.md): the input path and deform's solution
# space, which the CLI adds to the library's report (the Python Deformer solves in the
# affine space).
CLI_ONLY = ("mesh", "space")


def without_timings(report):
    r = dict(report)
    for k in ("timings_ms", "time_ms", "solve_ms") + CLI_ONLY:
        r.pop(k, None)
    if "planarize" in r:
        r["planarize"] = without_timings(r["planarize"])
    return r


def test_version():
    assert pa.__version__ == "0.1.0"


# ---------------------------------------------------------------- I/O, info, planarity


def test_read_write_round_trip_is_bit_exact(tmp_path):
    V, F = pa.read_mesh(TEST_DATA / "quadmesh.obj")
    assert V.dtype == np.float64 and V.shape[1] == 3
    for ext in ("obj", "off", "ply"):
        out = tmp_path / f"copy.{ext}"
        pa.write_mesh(out, V, F)
        V2, F2 = pa.read_mesh(out)
        assert np.array_equal(V, V2)
        assert len(F2) == len(F) and all(np.array_equal(a, b) for a, b in zip(F, F2))


def test_info_equals_cli_info_json(cli, generated):
    for path in [TEST_DATA / "quadmesh.obj", TEST_DATA / "chamfer-cube.off", generated["hex"]]:
        expected = without_timings(json.loads(cli("info", "--json", path)))
        assert pa.info(path) == expected
        V, F = pa.read_mesh(path)
        from_arrays = pa.info(V, F)
        assert from_arrays == {**expected, "one_based": False}


def test_planarity_is_the_papers_measure():
    # One quad lifted at a corner: planarity = distance between the diagonals over their
    # mean length, in percent (paper §6), computed here independently.
    h = 0.1
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, h], [0, 1, 0]], dtype=float)
    a, b, c, d = V
    n = np.cross(c - a, d - b)
    dist = abs(np.dot(b - a, n)) / np.linalg.norm(n)
    expected = 100 * dist / ((np.linalg.norm(c - a) + np.linalg.norm(d - b)) / 2)
    p = pa.planarity(V, [[0, 1, 2, 3]])
    assert p.shape == (1,)
    assert abs(p[0] - expected) <= 1e-12 * expected
    # A triangle is always planar.
    assert pa.planarity(V, [[0, 1, 2]])[0] == 0.0


def test_planarity_matches_info_summary(generated):
    V, F = pa.read_mesh(TEST_DATA / "quadmesh.obj")
    p = pa.planarity(V, F)
    quads = np.array([len(f) >= 4 for f in F])
    summary = pa.info(V, F)["planarity"]
    assert p[quads].max() == summary["max"]
    assert abs(p[quads].mean() - summary["mean"]) <= 1e-12 * summary["mean"]


def test_face_forms_are_equivalent():
    V, F = pa.read_mesh(TEST_DATA / "quadmesh.obj")
    csr = pa.faces_to_csr(F)
    grid = np.array([list(f) for f in F]) if len({len(f) for f in F}) == 1 else None
    base = pa.planarity(V, F)
    assert np.array_equal(pa.planarity(V, csr), base)
    assert np.array_equal(pa.planarity(V, [list(map(int, f)) for f in F]), base)
    if grid is not None:
        assert np.array_equal(pa.planarity(V, grid), base)
    _, csr2 = pa.read_mesh(TEST_DATA / "quadmesh.obj", csr=True)
    assert all(np.array_equal(a, b) for a, b in zip(csr, csr2))


# ---------------------------------------------------------------- solvers = CLI


def cli_deform(cli, tmp_path, mesh, setup, *args):
    s = tmp_path / "setup.json"
    s.write_text(json.dumps(setup))
    out, rep = tmp_path / "cli_out.obj", tmp_path / "cli_report.json"
    # The Python Deformer is the affine-space solver; the CLI's default space is auto.
    space = () if "--planarize" in args else ("--space", "affine")
    cli("deform", mesh, "--setup", s, "-o", out, "--report", rep, *space, *args)
    return pa.read_mesh(out)[0], json.loads(rep.read_text())


@pytest.mark.parametrize(
    "energy,extra", [("arap", {}), ("asap", {"lam": 0.3}), ("arap", {"planarize": True})]
)
def test_deform_equals_cli(cli, tmp_path, generated, energy, extra):
    path = generated["net"]
    args = ["--energy", energy]
    if "lam" in extra:
        args += ["--lambda", str(extra["lam"])]
    if extra.get("planarize"):
        args += ["--planarize"]
    expected_V, expected_report = cli_deform(cli, tmp_path, path, BEND, *args)
    V, F = pa.read_mesh(path)
    X, report = pa.Deformer(V, F, BEND, energy=energy, **extra).solve()
    assert_close(X, expected_V, V)
    assert without_timings(report).keys() == without_timings(expected_report).keys()
    for k in ("iterations", "converged", "unknowns", "constraints"):
        assert report[k] == expected_report[k]
    assert abs(report["energy"] - expected_report["energy"]) <= 1e-12 * max(
        1.0, abs(expected_report["energy"])
    )


def test_deform_setup_forms_and_path(tmp_path, generated):
    V, F = pa.read_mesh(generated["net"])
    s = tmp_path / "bend.json"
    s.write_text(json.dumps(BEND))
    a, _ = pa.Deformer(V, F, BEND).solve()
    b, _ = pa.Deformer(V, F, json.dumps(BEND)).solve()
    c, _ = pa.Deformer(V, F, s).solve()
    assert np.array_equal(a, b) and np.array_equal(a, c)


def test_deform_shared_yas_equals_cli(cli, tmp_path):
    path = shared("YasIsland.off")
    V, F = pa.read_mesh(path)
    expected_V, _ = cli_deform(cli, tmp_path, path, BEND)
    X, _ = pa.Deformer(V, F, BEND).solve()
    assert_close(X, expected_V, V)


def test_set_handle_transform_equals_a_fresh_setup(generated):
    V, F = pa.read_mesh(generated["net"])
    d = pa.Deformer(V, F, BEND)
    first, _ = d.solve()
    moved = json.loads(json.dumps(BEND))
    moved["handles"][1] = {
        "box": BEND["handles"][1]["box"],
        "rotate": {"axis": [1, 0, 0], "degrees": -25},
        "scale": 0.9,
    }
    d.set_handle_transform(1, rotate={"axis": [1, 0, 0], "degrees": -25}, scale=0.9)
    d.reset()  # a fresh Deformer starts from rest; so does this solve
    again, _ = d.solve()
    fresh, _ = pa.Deformer(V, F, moved).solve()
    assert np.array_equal(again, fresh)
    assert np.abs(again - first).max() > 1e-3 * diag(V)
    # Explicit targets in handle_vertices order give the same solve.
    targets = d.setup_targets()
    assert targets.shape == (len(d.handle_vertices), 3)
    d.reset()
    explicit, _ = d.solve(targets)
    assert np.array_equal(explicit, fresh)
    # Positions form: each handle vertex to its own target.
    d.set_handle_transform(0, positions=V[d.handles[0]] + [0.0, 0.0, 0.05])
    hv = d.handles[0]
    X, report = d.solve()
    assert np.abs(X[hv] - (V[hv] + [0, 0, 0.05])).max() <= 1e-9 * diag(V)


def test_planarize_equals_cli(cli, tmp_path):
    path = TEST_DATA / "quadmesh.obj"
    out, rep = tmp_path / "p.obj", tmp_path / "p.json"
    cli("planarize", path, "-o", out, "--report", rep)
    V, F = pa.read_mesh(path)
    X, report = pa.planarize(V, F)
    assert_close(X, pa.read_mesh(out)[0], V)
    expected = json.loads(rep.read_text())
    assert without_timings(report) == without_timings(expected)
    assert report["converged"] and pa.planarity(X, F).max() <= 1e-8


def test_planarize_fixed_setup_equals_cli(cli, tmp_path):
    path = TEST_DATA / "quadmesh.obj"
    setup = {
        "roi": "all",
        "relative": True,
        "handles": [{"box": {"min": [0, 0, 0], "max": [0.2, 1, 1]}, "translate": [0, 0, 0.01]}],
    }
    s = tmp_path / "fixed.json"
    s.write_text(json.dumps(setup))
    out = tmp_path / "p.obj"
    cli("planarize", path, "-o", out, "--fixed", s)
    V, F = pa.read_mesh(path)
    X, _ = pa.planarize(V, F, fixed=setup)
    assert_close(X, pa.read_mesh(out)[0], V)


def test_planarize_fixed_indices_stay_bit_for_bit():
    V, F = pa.read_mesh(TEST_DATA / "quadmesh.obj")
    fixed = np.arange(0, len(V), 7)
    X, report = pa.planarize(V, F, fixed=fixed)
    assert np.array_equal(X[fixed], V[fixed])
    assert np.abs(X - V).max() > 0  # something did move


def test_interpolate_equals_cli(cli, tmp_path, generated):
    path = generated["net"]
    V, F = pa.read_mesh(path)
    # A target in the mesh's shape space: every face an exact affine image, so the
    # endpoints are reproduced exactly (an incompatible target is met in least squares).
    target = pa.ShapeSpace(V, F).at(0, 1, 0.1, 0.05)
    tpath = tmp_path / "target.obj"
    pa.write_mesh(tpath, target, F)
    outdir = tmp_path / "frames"
    cli("interpolate", path, tpath, "--t", "-0.5,0.5,1.5", "-o", outdir)
    interp = pa.Interpolator(V, F, target)
    for i, t in enumerate([-0.5, 0.5, 1.5]):
        X = interp.frame(t)
        assert_close(X, pa.read_mesh(outdir / f"frame_{i:03}.obj")[0], V)
    report = json.loads((outdir / "report.json").read_text())
    assert interp.last_report["max_constraint_error"] == report["frames"][2]["max_constraint_error"]
    # Endpoints are exact poses; weights form: (1,) is the target.
    assert_close(interp.frame(weights=[1.0]), target, V, tol=1e-9)
    assert_close(interp.frame(0.0), V, V, tol=1e-9)


def test_shape_space_equals_cli(cli, tmp_path, generated):
    path = generated["net"]
    out = tmp_path / "at.obj"
    cli("explore", path, "--pair", "0,1", "--at", "0.05,-0.03", "-o", out)
    outdir = tmp_path / "modes"
    cli("explore", path, "--modes", "4", "-o", outdir)
    V, F = pa.read_mesh(path)
    space = pa.ShapeSpace(V, F)
    assert_close(space.at(0, 1, 0.05, -0.03), pa.read_mesh(out)[0], V)
    modes_json = json.loads((outdir / "modes.json").read_text())
    space4 = pa.ShapeSpace(V, F, modes=4)
    eig, disp = space4.modes(4)
    assert np.allclose(eig, modes_json["eigenvalues"], rtol=1e-12, atol=0)
    assert disp.shape == (4, len(V), 3)
    # A mode's largest vertex move at amplitude 1 is one bbox diagonal.
    for d in disp:
        assert abs(np.linalg.norm(d, axis=1).max() / diag(V) - 1) <= 1e-9
    # modes(k) beyond what was computed recomputes; the first four agree.
    eig6, _ = space4.modes(6)
    assert len(eig6) == 6 and np.allclose(eig6[:4], eig, rtol=1e-9, atol=1e-14)
    assert space4.report["dimension"] == modes_json["dimension"]


# ---------------------------------------------------------------- ../shared/data


@pytest.mark.parametrize(
    "name", ["YasIsland.off", "six.off", "hex_mesh.obj", "catenoid3.off", "dragon_quad.off"]
)
def test_shared_info_equals_cli(cli, name):
    path = shared(name)
    assert pa.info(path) == without_timings(json.loads(cli("info", "--json", path)))


def test_shared_planarize_six_equals_cli(cli, tmp_path):
    path = shared("six.off")
    out = tmp_path / "p.obj"
    cli("planarize", path, "-o", out)
    V, F = pa.read_mesh(path)
    X, report = pa.planarize(V, F)
    assert_close(X, pa.read_mesh(out)[0], V)
    assert report["converged"]


def test_shared_shape_space_yas_equals_cli(cli, tmp_path):
    path = shared("YasIsland.off")
    out = tmp_path / "at.obj"
    cli("explore", path, "--pair", "1,2", "--at", "0.02,0.01", "-o", out)
    V, F = pa.read_mesh(path)
    assert_close(pa.ShapeSpace(V, F).at(1, 2, 0.02, 0.01), pa.read_mesh(out)[0], V)


# ---------------------------------------------------------------- errors


def test_parse_errors_carry_file_and_line(tmp_path):
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 1 1 oops\nf 1 2 3\n")
    with pytest.raises(ValueError, match=r"bad\.obj:line 3|bad\.obj:3"):
        pa.read_mesh(bad)
    with pytest.raises(FileNotFoundError, match="missing.off"):
        pa.read_mesh(tmp_path / "missing.off")
    V, F = pa.read_mesh(TEST_DATA / "quadmesh.obj")
    with pytest.raises(ValueError, match=r"copy\.stl: unknown mesh format '\.stl'"):
        pa.write_mesh(tmp_path / "copy.stl", V, F)
    assert not (tmp_path / "copy.stl").exists()


def test_invalid_mesh_errors_name_the_element():
    V = np.zeros((4, 3))
    V[:, 0] = [0, 1, 1, 0]
    V[:, 1] = [0, 0, 1, 1]
    with pytest.raises(ValueError, match="face 1 refers to vertex 7, but the mesh has 4 vertices"):
        pa.planarity(V, [[0, 1, 2], [0, 2, 7]])
    with pytest.raises(ValueError, match="face 0 has 2 vertices"):
        pa.info(V, [[0, 1]])
    with pytest.raises(ValueError, match="face 0 has a negative vertex index -1"):
        pa.planarity(V, [[0, 1, -1]])
    W = V.copy()
    W[2, 1] = np.nan
    with pytest.raises(ValueError, match="vertex 2 has a non-finite coordinate"):
        pa.planarity(W, [[0, 1, 2, 3]])
    with pytest.raises(ValueError, match=r"last offset \(3\) must equal the number of indices \(4\)"):
        pa.planarity(V, (np.array([0, 1, 2, 3]), np.array([0, 3])))


def test_setup_errors_are_located(tmp_path, generated):
    V, F = pa.read_mesh(generated["net"])
    with pytest.raises(ValueError, match=r"handle 0: vertex 100000 does not exist"):
        pa.Deformer(V, F, {"roi": "all", "handles": [{"vertices": [100000]}]})
    s = tmp_path / "broken.json"
    s.write_text('{"roi": "all",\n "handles": [ {"vertices": [1], "rotate": 3} ]}')
    with pytest.raises(ValueError, match=r"broken\.json:line 2"):
        pa.Deformer(V, F, s)
    with pytest.raises(ValueError, match="unknown variant `fast`"):
        pa.Deformer(V, F, BEND, energy="fast")
    d = pa.Deformer(V, F, BEND)
    with pytest.raises(IndexError, match="handle 5 does not exist"):
        d.set_handle_transform(5, translate=[1, 0, 0])
    with pytest.raises(ValueError, match="scale must be a positive finite number"):
        d.set_handle_transform(1, scale=-1)
    with pytest.raises(ValueError, match=r"expected \d+ handle targets, got 2"):
        d.solve(np.zeros((2, 3)))


def test_numerical_error_is_exported():
    assert issubclass(pa.NumericalError, RuntimeError)
    assert pa.NumericalError.__module__ == "polyaffine"


# ---------------------------------------------------------------- types and shapes


def test_wrong_types_and_shapes_raise_type_error():
    V, F = pa.read_mesh(TEST_DATA / "quadmesh.obj")
    with pytest.raises(TypeError, match=r"V must have shape \(n, 3\), got shape \(\d+, 2\)"):
        pa.planarity(V[:, :2], F)
    with pytest.raises(TypeError, match="V must be a real numeric array"):
        pa.planarity(V.astype(str), F)
    with pytest.raises(TypeError, match="V must be"):
        pa.planarity("mesh.obj", F)
    with pytest.raises(TypeError, match=r"F\[0\] must hold integers"):
        pa.planarity(V, [np.array([0.0, 1.0, 2.0])])
    with pytest.raises(TypeError, match="F must be a list of integer arrays"):
        pa.planarity(V, 5)
    with pytest.raises(TypeError, match="setup must be"):
        pa.Deformer(V, F, 3.5)
    with pytest.raises(TypeError, match=r"targets must have shape"):
        pa.Deformer(V, F, {"roi": "all", "handles": [{"vertices": [0]}]}).solve(np.zeros(3))
    # Other real dtypes and layouts are converted, not rejected.
    p = pa.planarity(V, F)
    assert np.array_equal(pa.planarity(np.asfortranarray(V), F), p)
    assert np.array_equal(pa.planarity(V.tolist(), F), p)
    # The native layer itself refuses other dtypes with a TypeError, not a crash.
    idx, off = pa.faces_to_csr(F)
    with pytest.raises(TypeError):
        pa._native.planarity(V.astype(np.float32), idx, off)
    with pytest.raises(TypeError):
        pa._native.planarity(V, idx.astype(np.int32), off)


# ---------------------------------------------------------------- GIL


def test_solves_release_the_gil(cli, tmp_path_factory):
    path = tmp_path_factory.mktemp("big") / "net.obj"
    cli("generate", "translational", "--nx", "90", "--ny", "90", "-o", path)
    V, F = pa.read_mesh(path)
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.002)

    result = {}

    def work():
        t0 = time.perf_counter()
        d = pa.Deformer(V, F, BEND)
        d.solve()
        result["span"] = (t0, time.perf_counter())

    ticker = threading.Thread(target=tick)
    ticker.start()
    worker = threading.Thread(target=work)
    worker.start()
    worker.join()
    stop.set()
    ticker.join()
    t0, t1 = result["span"]
    assert t1 - t0 > 0.1, "the solve is too quick to tell"
    during = [t for t in ticks if t0 < t < t1]
    # With the GIL held for the whole native call the ticker could not run at all; the
    # longest gap between ticks would be the solve itself.
    gaps = np.diff([t0, *during, t1])
    assert len(during) >= 0.25 * (t1 - t0) / 0.002, (len(during), t1 - t0)
    assert gaps.max() < 0.5 * (t1 - t0)


# ---------------------------------------------------------------- COMPAS


def test_import_does_not_need_compas():
    import subprocess
    import sys

    code = "import sys, polyaffine; print('compas' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_compas_round_trip(generated):
    pytest.importorskip("compas")
    from polyaffine.compas import from_compas, to_compas

    V, F = pa.read_mesh(generated["hex"])
    mesh = to_compas(V, F)
    assert mesh.number_of_vertices() == len(V) and mesh.number_of_faces() == len(F)
    V2, F2, keys = from_compas(mesh)
    assert keys == list(range(len(V)))
    assert np.array_equal(V2, V)
    assert all(np.array_equal(a, b) for a, b in zip(F2, F))
    # Non-contiguous COMPAS keys map through `keys`.
    mesh.delete_face(0)
    mesh.remove_unused_vertices()
    V3, F3, keys3 = from_compas(mesh)
    assert len(V3) == len(keys3) and max(max(f) for f in F3) < len(V3)
    X, report = pa.planarize(V3, F3)
    assert report["converged"]


# ---------------------------------------------------------------- docs


def test_readme_example_runs_as_written(monkeypatch):
    from conftest import ROOT

    text = (ROOT / "README.md").read_text()
    start = text.index("```python\n", text.index("## Python")) + len("```python\n")
    code = text[start : text.index("```", start)]
    monkeypatch.chdir(ROOT)
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    assert namespace["prep"]["converged"]
    assert namespace["X"].shape == namespace["V"].shape
