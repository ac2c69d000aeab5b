# Mattone & De Luca's finishing cell (002_*, Section 3): a 6-DOF parallel platform (a Gough-Stewart
# hexapod standing for the SmartEE: six U-P-S legs, their universal and spherical joints passive)
# presents a workpiece to a 4-DOF SCARA (the catalogue's RRPR, standing for the IBM 7545) whose
# milling tool slides on the workpiece's cylindrical crest with viscous friction (eq. 17). The
# hybrid controller of eq. 9 drives the ten task quantities independently: the platform lifts the
# workpiece 2 cm and tilts it 0.05 rad (s_LD), the tool runs 0.1 m along the crest at 0.03 m/s on
# average (s_F) pressing with 10 N (lambda_RP), its heading held (s_K). 1 kHz sampling on noisy
# encoders and force sensors. The paper gives no numbers: every value below is assumed
# (../docs/general_contacts.md).
name: mattone-deluca-finishing-cell
description: A hexapod presents a workpiece while a SCARA's tool runs 0.1 m along it pressing with 10 N.
gravity: [0, 0, -9.81]
platform:
  hexapod:
    base_radius: 0.3              # m
    plate_radius: 0.2
    base_half_angle_deg: 10       # the legs' pairs, +-10 deg about 0/120/240 (base), 60/180/300 (plate)
    plate_half_angle_deg: 10
    stroke: [0.35, 0.6]           # shortest and longest leg (m)
robots:
  - name: scara
    model: scara
    base: {position: [-0.45, 0.1, 0.8]}
    ik_seed_deg: [-30, -60, 0, 17]
object:
  name: workpiece                 # the plate with the part on it; its frame is the plate's
  mass: 8
  com: [0, 0, 0.06]
  inertia: {ixx: 0.1217, iyy: 0.1217, izz: 0.2133}   # kg m^2, a 0.4 x 0.4 x 0.15 m box
  pose: {position: [0, 0, 0.42]}
surfaces:
  - name: crest                   # the part's top: a cylinder along the plate's -x, its crest at phi = 0
    cylinder:
      frame: {position: [0, 0, 0.1], rpy_deg: [0, -90, 0]}
      radius: 0.08
      axial_range: [-0.15, 0.15]  # m along the axis
      angle_range_deg: [-34, 34]
contacts:
  - robot: scara
    sliding:
      surface: crest
      start: [0.02, 0.0]          # s_F (m): along the axis, arc length around it
      free_rotations: [[0, 0, 1]] # the SCARA's heading, a kinematic variable
      friction: {viscous_K_F: [5, 5]}   # s/m: an effective mu of 0.15 at 0.03 m/s
task:
  duration: 3.4
  time_step: 0.001
  object_trajectory:
    interpolation: quintic
    waypoints:
      - {time: 0.0, position: [0, 0, 0.42]}
      - {time: 2.0, position: [0, 0, 0.44], rpy_deg: [2.8648, 0, 0]}
      - {time: 3.4, position: [0, 0, 0.44], rpy_deg: [2.8648, 0, 0]}
controller:
  type: hybrid_motion_force
  period_s: 0.001
  gains:
    position: {stiffness: 400, damping: 40}      # 1/s^2, 1/s on the workpiece's pose
    orientation: {stiffness: 400, damping: 40}
    surface: {stiffness: 400, damping: 40}       # on the tool's path s_F
    free_rotation: {stiffness: 400, damping: 40} # on the heading s_K
    normal_force_integral: 20                    # K_I (1/s)
  sliding:
    - robot: scara
      normal_force_N: 10
      path:
        - {time: 0.0, s_F: [0.02, 0.0]}
        - {time: 3.4, s_F: [-0.08, 0.0]}
  noise:
    seed: 11
    joint_position: 1.0e-5        # rad (or m)
    joint_velocity: 1.0e-4        # rad/s (or m/s)
    force_N: 0.2
  settle_s: 0.05                  # the normal-force error counts from here on
output:
  record_every: 10
