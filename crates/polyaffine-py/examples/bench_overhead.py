"""Python overhead of Deformer.solve against the same solve in Rust.

    python crates/polyaffine-py/examples/bench_overhead.py ../shared/data/YasIsland.off --runs 30

The README's benchmark edit (`slab_bend`, 60°), cold start every run (`reset()`), as
`polyaffine bench deform` does. Per run it takes the wall time of the Python call
`Deformer.solve()` (argument conversion, GIL release, the solve, numpy output, report dict)
and the Rust solver's own time of that solve (`report["timings_ms"]["total"]`); medians of
both and the overhead ratio are printed as JSON. With `--cli PATH` it also runs
`PATH bench deform MESH --runs N` and prints that standalone Rust median.
"""

import argparse
import json
import statistics
import subprocess
import time

import polyaffine as pa

parser = argparse.ArgumentParser()
parser.add_argument("mesh")
parser.add_argument("--runs", type=int, default=30)
parser.add_argument("--cli", default=None, help="polyaffine binary for the standalone Rust run")
args = parser.parse_args()

V, F = pa.read_mesh(args.mesh)
deformer = pa.Deformer(V, F, pa.slab_bend(V, F, 60.0))
deformer.solve()  # warm up caches and allocator
python_ms, rust_ms = [], []
for _ in range(args.runs):
    deformer.reset()
    t0 = time.perf_counter()
    X, report = deformer.solve()
    python_ms.append((time.perf_counter() - t0) * 1e3)
    rust_ms.append(report["timings_ms"]["total"])
result = {
    "mesh": args.mesh,
    "runs": args.runs,
    "iterations": report["iterations"],
    "python_solve_ms": statistics.median(python_ms),
    "rust_solve_ms_same_call": statistics.median(rust_ms),
    "overhead_ms": statistics.median(p - r for p, r in zip(python_ms, rust_ms)),
}
result["overhead_percent"] = 100 * result["overhead_ms"] / result["rust_solve_ms_same_call"]
if args.cli:
    line = subprocess.run(
        [args.cli, "bench", "deform", args.mesh, "--runs", str(args.runs)],
        check=True, capture_output=True, text=True,
    ).stdout.strip().splitlines()[-1]
    result["rust_cli_bench_solve_ms"] = json.loads(line)["solve_ms"]
    result["python_vs_cli_percent"] = 100 * (
        result["python_solve_ms"] / result["rust_cli_bench_solve_ms"] - 1
    )
print(json.dumps(result))
