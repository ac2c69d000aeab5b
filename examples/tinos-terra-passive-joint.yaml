# Tinós & Terra's simulation (003_*, Section 4, Figs. 1-3): two planar 3R arms (the appendix:
# links 0.203 m, 0.85/0.85/0.625 kg as uniform rods) hold the 2.5 kg bar whose grasps are 0.1 m
# apart, in a vertical plane (gravity -y). Joint 1 of arm 1 is passive: 5 actuated joints drive
# the bar's 3 degrees of freedom and 2 of its 3 squeeze components; the moment component is left
# uncontrolled. The controller samples at 8 ms on noisy joint and end-effector force readings.
# The bar's set-point steps by (5 cm, 2 cm, 10 deg) at 0.2 s, then it follows a trajectory; the
# arms hold a 2 N squeeze along the bar. control_object.csv carries Fig. 1 (the bar's pose against
# the reference) and Fig. 2 (arm1.squeeze_* against arm1.squeeze_reference_*), control_joints.csv
# Fig. 3 (tau_applied, zero at arm1.j0). Assumed (the paper gives none): base positions, the bar's
# start, the set-points and trajectory, the gains, the noise (../docs/control.md).
name: tinos-terra-passive-joint
description: Two planar 3R arms, joint 1 of arm 1 passive, move a 2.5 kg bar and hold a 2 N squeeze.
planar: true
gravity: [0, -9.8, 0]
robots:
  - name: arm1
    model: planar3r
    base: {position: [0, 0, 0]}
    passive_joints: [0]             # joint 1 of arm 1 swings free
    ik_seed_deg: [141.4, -82.76, -58.64]
  - name: arm2
    model: planar3r
    base: {position: [0.4, 0, 0]}
    ik_seed_deg: [38.6, 82.76, 58.64]
object:
  name: bar
  mass: 2.5
  inertia: {ixx: 0.0001, iyy: 0.0022, izz: 0.0022}   # kg m^2 (0.0022 from the paper)
  pose: {position: [0.2, 0.3, 0]}
grasps:
  - {robot: arm1, frame: {position: [-0.05, 0, 0]}, contact: rigid}
  - {robot: arm2, frame: {position: [0.05, 0, 0], rpy_deg: [0, 0, 180]}, contact: rigid}
task:
  duration: 7.0
  time_step: 0.001
  object_trajectory:
    interpolation: quintic          # rest to rest; `step: true` jumps to a waypoint at its time
    waypoints:
      - {time: 0.0, position: [0.20, 0.30, 0]}
      - {time: 0.2, position: [0.25, 0.32, 0], rpy_deg: [0, 0, 10], step: true}
      - {time: 3.0, position: [0.25, 0.32, 0], rpy_deg: [0, 0, 10]}
      - {time: 6.0, position: [0.17, 0.33, 0], rpy_deg: [0, 0, -10]}
      - {time: 7.0, position: [0.17, 0.33, 0], rpy_deg: [0, 0, -10]}
controller:
  type: passive_joint
  period_s: 0.008                   # the paper's sample period
  gains:                            # force-level gains of eq. 21 (N/m, N s/m; N m/rad, N m s/rad)
    position: {stiffness: 400, damping: 60}
    orientation: {stiffness: 8, damping: 1.0}
    internal_force_integral: 5      # K_i (1/s) of eq. 26
  squeeze:
    initial_N: 2
  noise:                            # standard deviations (assumed)
    seed: 3
    joint_position: 1.0e-3          # rad
    joint_velocity: 1.0e-2          # rad/s
    force_N: 0.1
    moment_Nm: 0.005
output:
  record_every: 8
