# Two PUMA 560 hold a 2 kg box between their flanges (Unseren's setting: two arms, one rigid
# object, rigid grasps). The torques balance gravity at every instant with the minimum-norm
# contact wrenches plus a 5 N squeeze; the box starts with a small twist and drifts, so the run
# shows the closed chain in motion, its contact wrenches and the squeeze read on the box.
name: two-puma560-box
description: Two PUMA 560 carry a 2 kg box with a 5 N squeeze while it drifts.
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
  # Grasp frames on the box's ±y faces, z into the box: the flange frames meet them.
  - {robot: left, frame: {position: [0, -0.1, 0], rpy_deg: [-90, 0, 0]}, contact: rigid}
  - {robot: right, frame: {position: [0, 0.1, 0], rpy_deg: [90, 0, 0]}, contact: rigid}
task:
  duration: 2.0
  time_step: 0.001
  torques: hold
  squeeze_N: 5
  initial_object_twist: [0.02, 0, 0.01, 0, 0, 0.05]   # m/s and rad/s, world axes, at the centre of mass
output:
  record_every: 20
