# Two planar 3R arms (Tinós & Terra's appendix: links 0.203 m, 0.85/0.85/0.625 kg as uniform
# rods) hold a 2.5 kg bar whose grasps are 0.1 m apart, in a vertical plane (gravity −y). The
# torques balance gravity with a 2 N squeeze; the bar starts with a small twist.
name: two-planar-arms-bar
description: Two planar 3R arms hold a 2.5 kg bar with a 2 N squeeze.
planar: true
gravity: [0, -9.8, 0]
robots:
  - name: arm1
    model: planar3r
    base: {position: [0, 0, 0]}
    ik_seed_deg: [141.4, -82.76, -58.64]
  - name: arm2
    model: planar3r
    base: {position: [0.4, 0, 0]}
    ik_seed_deg: [38.6, 82.76, 58.64]
object:
  name: bar
  mass: 2.5
  inertia: {ixx: 0.0001, iyy: 0.0022, izz: 0.0022}   # kg m^2 about the centre of mass (0.0022 from the paper)
  pose: {position: [0.2, 0.3, 0]}
grasps:
  - {robot: arm1, frame: {position: [-0.05, 0, 0]}, contact: rigid}
  - {robot: arm2, frame: {position: [0.05, 0, 0], rpy_deg: [0, 0, 180]}, contact: rigid}
task:
  duration: 2.0
  time_step: 0.001
  torques: hold
  squeeze_N: 2
  initial_object_twist: [0.02, 0.01, 0, 0, 0, 0.1]
output:
  record_every: 20
