"""The Python call overhead (issue 18's figure): rnea on the PUMA 560 with preallocated arrays.

The call from Python (timeit) and the same call in a C++ loop inside this process
(coopdyn._coopdyn._benchmark) are timed in alternating batches, so that both meet the shared
machine's slow spells alike; the figures are the medians over the batches.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py
"""
import statistics
import timeit

import numpy as np

import coopdyn
from coopdyn._coopdyn import _benchmark

BATCHES = 21
CALLS = 20_000


def main():
    model = coopdyn.puma560()
    data = coopdyn.RobotData(model)
    q, v, a = np.random.default_rng(1).uniform(-1, 1, (3, 6))
    names = {"rnea": coopdyn.rnea, "crba": coopdyn.crba, "model": model, "data": data, "q": q, "v": v, "a": a}
    python_rnea, python_crba, cpp_rnea = [], [], []
    for _ in range(BATCHES):
        python_rnea.append(timeit.timeit("rnea(model, data, q, v, a)", globals=names, number=CALLS) / CALLS)
        cpp_rnea.append(_benchmark.rnea_seconds_per_call(model, data, q, v, a, CALLS))
        python_crba.append(timeit.timeit("crba(model, data, q)", globals=names, number=CALLS) / CALLS)
    overhead = [p - c for p, c in zip(python_rnea, cpp_rnea)]
    rows = [("rnea from Python", python_rnea), ("rnea in C++ (same process)", cpp_rnea),
            ("Python call overhead", overhead), ("crba from Python", python_crba)]
    print(f"PUMA 560, median (min) of {BATCHES} alternating batches of {CALLS} calls")
    for name, values in rows:
        print(f"  {name:28s} {statistics.median(values) * 1e6:6.3f} µs ({min(values) * 1e6:.3f})")


if __name__ == "__main__":
    main()
