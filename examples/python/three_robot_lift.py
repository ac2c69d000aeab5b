"""Deshpande & Luntz: three linked mobile robots, A and B on the ground lifting the front one, C;
the force family's redundancy, the least friction any robot needs, and the traction-share sweep
between A and B (Figs. 7–8).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/three_robot_lift.py
"""
import pathlib

import numpy as np

import coopdyn

chain = coopdyn.load_scenario(pathlib.Path(__file__).parents[1] / "deshpande-luntz-three-robot-lift.yaml").chain
family = coopdyn.contact_force_family(chain)
print(f"{chain.num_robots} robots, {family.null_space.shape[1]} free parameter(s) in the contact forces")
optimum = coopdyn.minimise_friction_requirement(chain, family)
for i, demand in enumerate(coopdyn.contact_demands(chain, optimum.forces)):
    print(f"  {chain.robot(i).name}: traction {demand.traction:7.2f} N, normal {demand.normal:7.2f} N, "
          f"needs mu >= {demand.friction_required:.3f}")
# The share sweeps the traction between the standing robots; the lifted one's demand is fixed.
standing = coopdyn.standing_robots(chain)
sweep = coopdyn.share_sweep(chain, family, 0.0, 1.0, 101)
worst = np.array([max(s.demands[i].friction_required for i in standing) for s in sweep])
# A standing robot tips when its ground moment leaves its footprint: |tipping fraction| > 1.
upright = np.array([all(d.tipping_fraction is None or abs(d.tipping_fraction) <= 1 for d in s.demands) for s in sweep])
print(f"tipping-feasible shares: {sweep[np.argmax(upright)].share:.2f} to {sweep[len(sweep) - 1 - np.argmax(upright[::-1])].share:.2f}")
best = int(np.argmin(np.where(upright, worst, np.inf)))
print(f"sweep over the standing robots {[chain.robot(i).name for i in standing]}: least largest friction "
      f"{worst[best]:.3f} at share {sweep[best].share:.2f} (the optimiser over the whole family: {optimum.max_friction:.3f})")
