"""Shared fixtures: the CLI binary (results are compared with it), a scratch directory,
generated meshes, the repository's MIT meshes, and ../shared/data when it exists."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
TEST_DATA = ROOT / "crates" / "polyaffine" / "tests" / "data"
SHARED_DATA = ROOT.parent / "shared" / "data"


def _cli_path():
    env = os.environ.get("POLYAFFINE_CLI")
    if env:
        return pathlib.Path(env)
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "polyaffine"
        if p.exists():
            return p
    return None


@pytest.fixture(scope="session")
def cli():
    """Runs the polyaffine CLI; fails the test if it exits non-zero."""
    path = _cli_path()
    if path is None or not path.exists():
        if os.environ.get("POLYAFFINE_CLI"):
            pytest.fail(f"POLYAFFINE_CLI={path} does not exist")
        pytest.skip("no polyaffine CLI binary (build it with cargo build)")

    def run(*args):
        r = subprocess.run([str(path), *map(str, args)], capture_output=True, text=True)
        assert r.returncode == 0, f"polyaffine {' '.join(map(str, args))}: {r.stderr}"
        return r.stdout

    return run


@pytest.fixture(scope="session")
def generated(tmp_path_factory, cli):
    """Small exactly planar meshes written by `polyaffine generate`."""
    d = tmp_path_factory.mktemp("generated")
    meshes = {
        "net": ("translational", "--nx", "9", "--ny", "7"),
        "hex": ("planar-hex",),
        "revolution": ("revolution",),
    }
    out = {}
    for name, args in meshes.items():
        path = d / f"{name}.obj"
        cli("generate", *args, "-o", path)
        out[name] = path
    return out


def shared(name):
    """A ../shared/data mesh, or skip (a clone has no shared/)."""
    p = SHARED_DATA / name
    if not p.exists():
        pytest.skip(f"{p} not present")
    return p
