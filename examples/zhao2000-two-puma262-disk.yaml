# Zhao, Ren & Huang 2000 (Mechanism and Machine Theory 35, 985-995), section 4: two PUMA 262
# (Table 1, link inertia neglected) carry a solid disk (diameter 180 mm, thickness 10 mm,
# 1000 kg/m^3) from (0, 0, 547.2) mm to (100, -100, 350) mm in 10 s, the path interpolated in
# joint space. The bases and grasps, which the paper does not give, follow the layout in
# ../docs/reference.md (section 1, Zhao): world z from the arms' mounting plane, shoulders
# 330 mm above it, grasps on the rim at +-90 mm along x (the wrist centre, frame 6, at the rim).
# Arm 1's joints follow a quintic from the start to the end configuration (its end found by
# inverse kinematics for the end pose); the disk follows arm 1, and arm 2 follows the disk.
name: zhao2000-two-puma262-disk
description: Two PUMA 262 carry a disk; joint torques single-arm, minimum-torque and minimum-power.
gravity: [0, 0, -9.81]
robots:
  - name: arm1
    model: puma262
    end_effector: dh6
    base: {position: [-0.293, -0.124, 0.330], rpy_deg: [0, 0, 0]}
    initial_joints_deg: [0, -90, 0, 0, 90, 0]
  - name: arm2
    model: puma262
    end_effector: dh6
    base: {position: [0.293, 0.124, 0.330], rpy_deg: [0, 0, 180]}
    initial_joints_deg: [0, -90, 0, 0, 90, 0]
object:
  name: disk
  shape: {cylinder: {radius: 0.09, length: 0.01}}   # m, axis along the object's z
  density: 1000                                      # kg/m^3: 0.2545 kg
  pose: {position: [0, 0, 0.5472], rpy_deg: [0, 0, 0]}
grasps:
  # The wrist-centre frames at the start: arm 1's is Rx(180 deg), arm 2's Ry(180 deg).
  - {robot: arm1, frame: {position: [-0.09, 0, 0], rpy_deg: [180, 0, 0]}, contact: rigid}
  - {robot: arm2, frame: {position: [0.09, 0, 0], rpy_deg: [0, 180, 0]}, contact: rigid}
task:
  analysis: load_distribution
  joint_trajectory:
    robot: arm1
    interpolation: quintic
    waypoints:
      - {time: 0, joints_deg: [0, -90, 0, 0, 90, 0]}
      # Inverse kinematics of arm 1 for the disk at (100, -100, 350) mm, orientation unchanged.
      - {time: 10, joints_deg: [-19.54812391, -51.19302474, 7.793193319, 0, 43.39983143, -19.54812391]}
  load_distribution:
    sample_rate_hz: 100
    criteria: [min_torque, min_power]
    single_robot: arm1
