"""Zhao, Ren & Huang (2000): two PUMA 262 carry a disk; joint torques of one arm alone, of the
minimum-torque and of the minimum-input-power distribution, and the energy each costs.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/zhao_comparison.py
"""
import pathlib

import coopdyn

scenario = coopdyn.load_scenario(pathlib.Path(__file__).parents[1] / "zhao2000-two-puma262-disk.yaml")
result = coopdyn.run(scenario)
table = result.tables["distribution.csv"]
print(f"{scenario.name}: {len(table)} samples over {table['time_s'][-1]:.2f} s")
for criterion in ("single", "min_torque", "min_power"):
    columns = [c for c in table.columns if c.endswith(f".tau_{criterion}_Nm")]
    peak = max(abs(table[c]).max() for c in columns)
    print(f"  {criterion:10s} peak |tau| {peak:7.3f} N m")
for key, value in result.summary.items():
    if key.startswith("energy") or key.endswith("_J"):
        print(f"  {key}: {value}")
