# Two Franka Panda, the seven-joint arm most labs own, carry a 1.5 kg box side by side under
# Unseren's decoupled controller (001_*, eqs. 4.52-4.69, with N_i = 7 > 6). Each arm's seventh
# joint leaves it a one-dimensional self-motion, which the controller steers in the null space of
# its closure: towards the arm's preferred_joints_deg (which also picks the initial inverse
# kinematics solution) and away from its joint limits, without moving the box or changing its
# squeeze (docs/control.md, "Redundant arms"). The box follows a curved path about 0.13 m up and
# 20 degrees round in 3 s, under a 10 N squeeze that steps to 20 N at 1.5 s, on noisy joint and
# wrist force readings at 1 kHz. At 2 s the left arm's posture reference steps to another
# configuration: its self-motion swings there while the box goes on as before. For the baseline,
# which takes the same posture task, set `type: object_computed_torque` and remove what it has no
# use for: `internal_force_integral` (it holds the squeeze open loop) and the wrist noise
# `force_N` and `moment_Nm` (it reads no wrist sensor).
name: two-panda-transport
description: Two Franka Panda carry a box along a curved path under Unseren's decoupled controller, their self-motion held near a preferred posture.
gravity: [0, 0, -9.81]
robots:
  - name: left
    model: panda
    base: {position: [0, -0.3, 0], rpy_deg: [0, 0, 0]}
    preferred_joints_deg: [0, 0, 0, -90, 90, 90, 0]
  - name: right
    model: panda
    base: {position: [0, 0.3, 0], rpy_deg: [0, 0, 0]}
    preferred_joints_deg: [0, 0, 0, -90, -90, 90, 0]
object:
  name: box
  shape: {box: [0.3, 0.2, 0.1]}
  density: 250
  pose: {position: [0.5, 0, 0.55], rpy_deg: [0, 0, 0]}
grasps:
  - {robot: left, frame: {position: [0, -0.1, 0], rpy_deg: [-90, 0, 0]}, contact: rigid}
  - {robot: right, frame: {position: [0, 0.1, 0], rpy_deg: [90, 0, 0]}, contact: rigid}
task:
  duration: 3.5
  time_step: 0.001
  object_trajectory:
    interpolation: quintic_spline
    waypoints:
      - {time: 0.0, position: [0.50, 0.00, 0.55], rpy_deg: [0, 0, 0]}
      - {time: 1.0, position: [0.55, 0.03, 0.58], rpy_deg: [0, 0, 8]}
      - {time: 2.0, position: [0.58, 0.05, 0.62], rpy_deg: [0, 0, 16]}
      - {time: 3.0, position: [0.55, 0.06, 0.65], rpy_deg: [0, 0, 20]}
controller:
  type: decoupled
  period_s: 0.001
  gains:
    position: {stiffness: 400, damping: 40}
    orientation: {stiffness: 400, damping: 40}
    internal_force_integral: 20
  squeeze:
    initial_N: 10
    changes: [{time: 1.5, value_N: 20, ramp_s: 0}]
  posture:                          # each arm's self-motion, in the null space of its grasp
    stiffness: 25                   # 1/s^2
    damping: 10                     # 1/s
    limit_margin: 0.1               # of each joint's range, where the push off a limit starts
    limit_stiffness: 100            # 1/s^2
    changes:                        # at 2 s the left arm is asked for another elbow posture
      - {time: 2.0, robot: left, preferred_joints_deg: [20, 0, -20, -90, 90, 90, 0]}
  noise:
    seed: 7
    joint_position: 2.0e-5
    joint_velocity: 2.0e-3
    force_N: 0.3
    moment_Nm: 0.02
output:
  record_every: 10
