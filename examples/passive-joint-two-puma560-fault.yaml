# Tinós & Terra's method in space, which the paper does not show: the two PUMA 560 of
# unseren-two-puma560-transport.yaml carry the 2 kg box under the passive-joint controller, and at
# 1.2 s the left arm's wrist joint 4 loses its actuator and swings free. From then on the plant
# applies no torque there and the controller drives the box through the 11 joints left (Q is
# 6 x 11) and controls 5 of the squeeze's 6 components. Everything here is assumed.
name: passive-joint-two-puma560-fault
description: Two PUMA 560 carry a box; the left wrist joint 4 fails at 1.2 s and the passive-joint law takes over.
gravity: [0, 0, -9.81]
robots:
  - name: left
    model: puma560
    end_effector: dh6
    base: {position: [0, -0.5, 0], rpy_deg: [0, 0, 90]}
    ik_seed_deg: [0, 30, -150, 0, -60, 0]
  - name: right
    model: puma560
    end_effector: dh6
    base: {position: [0, 0.5, 0], rpy_deg: [0, 0, -90]}
    ik_seed_deg: [0, 30, -150, 0, -60, 0]
object:
  name: box
  shape: {box: [0.4, 0.2, 0.1]}   # m
  density: 250                    # kg/m^3: 2 kg
  pose: {position: [0.45, 0, 0.2], rpy_deg: [0, 0, 0]}
grasps:
  - {robot: left, frame: {position: [0, -0.1, 0], rpy_deg: [-90, 0, 0]}, contact: rigid}
  - {robot: right, frame: {position: [0, 0.1, 0], rpy_deg: [90, 0, 0]}, contact: rigid}
task:
  duration: 4.0
  time_step: 0.001
  object_trajectory:
    interpolation: quintic
    waypoints:
      - {time: 0.0, position: [0.45, 0.00, 0.20], rpy_deg: [0, 0, 0]}
      - {time: 3.0, position: [0.50, 0.08, 0.35], rpy_deg: [0, 0, 20]}
      - {time: 4.0, position: [0.50, 0.08, 0.35], rpy_deg: [0, 0, 20]}
controller:
  type: passive_joint
  period_s: 0.001
  gains:                            # N/m, N s/m; N m/rad, N m s/rad
    position: {stiffness: 2000, damping: 200}
    orientation: {stiffness: 200, damping: 20}
    internal_force_integral: 10     # 1/s
  squeeze:
    initial_N: 10
  faults:
    - {robot: left, joint: 3, time: 1.2}   # the fourth joint (joints are counted from 0)
  noise:
    seed: 11
    joint_position: 2.0e-5          # rad
    joint_velocity: 2.0e-3          # rad/s
    force_N: 0.3
    moment_Nm: 0.02
output:
  record_every: 10
