"""The Python call overhead (issue 18's figure): rnea on the PUMA 560 with preallocated arrays,
timed with timeit, beside the C++ call measured by Google Benchmark in the same run.

    PYTHONPATH=build/python /usr/bin/python3 python/bench_overhead.py [build]
"""
import json
import pathlib
import subprocess
import sys
import timeit

import numpy as np

import coopdyn


def python_time(statement, namespace, calls=200_000):
    """Seconds per call: the best of five repeats (the least disturbed by other work)."""
    return min(timeit.repeat(statement, globals=namespace, number=calls, repeat=5)) / calls


def cpp_time(build):
    out = subprocess.run([str(build / "bench" / "bench_single_robot"), "--benchmark_filter=^coopdyn/puma560_rnea$",
                          "--benchmark_format=json", "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true"],
                         capture_output=True, text=True, check=True).stdout
    runs = json.loads(out)["benchmarks"]
    return next(r for r in runs if r["aggregate_name"] == "median")["real_time"] * 1e-9


def main():
    build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[1] / "build")
    model = coopdyn.puma560()
    data = coopdyn.RobotData(model)
    q, v, a = np.random.default_rng(1).uniform(-1, 1, (3, 6))
    namespace = {"rnea": coopdyn.rnea, "crba": coopdyn.crba, "model": model, "data": data, "q": q, "v": v, "a": a}
    rows = [("rnea (Python)", python_time("rnea(model, data, q, v, a)", namespace)),
            ("crba (Python)", python_time("crba(model, data, q)", namespace)),
            ("rnea (C++, Google Benchmark)", cpp_time(build))]
    for name, seconds in rows:
        print(f"{name:32s} {seconds * 1e6:7.3f} µs")
    print(f"{'Python call overhead (rnea)':32s} {(rows[0][1] - rows[2][1]) * 1e6:7.3f} µs")


if __name__ == "__main__":
    main()
