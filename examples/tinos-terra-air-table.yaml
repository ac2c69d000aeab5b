# Tinós & Terra's hardware case (003_*, Section 4): two planar 3R arms (UARM II) on an air table,
# gravity perpendicular to the plane, a 0.025 kg load, joint 1 of arm 2 passive, the controller
# sampling at 0.06 s. The paper says the robots' parameters are those of its simulated system: the
# arms here are the simulation's planar 3R (source); the gains, the motion and the noise are assumed. With no gravity in
# the plane only the arms' and the load's inertia resist; the slow sampling asks for low gains.
# Sensing differs from the paper's hardware, which had no force sensors (it estimated the
# end-effector forces from the kinematic and dynamic models) and got the joint velocities by
# differentiating the encoder readings: here the controller reads noisy wrist force sensors and
# joint velocities directly (noise below).
name: tinos-terra-air-table
description: Two planar 3R arms on an air table, joint 1 of arm 2 passive, move a 25 g load at 0.06 s sampling.
planar: true
gravity: [0, 0, -9.8]               # perpendicular to the plane: the air table carries it
robots:
  - name: arm1
    model: planar3r
    base: {position: [0, 0, 0]}
    ik_seed_deg: [141.4, -82.76, -58.64]
  - name: arm2
    model: planar3r
    base: {position: [0.4, 0, 0]}
    passive_joints: [0]             # joint 1 of arm 2 swings free
    ik_seed_deg: [38.6, 82.76, 58.64]
object:
  name: load
  mass: 0.025
  inertia: {ixx: 1.0e-6, iyy: 2.1e-5, izz: 2.1e-5}   # kg m^2: a uniform 0.1 m bar of 25 g (assumed)
  pose: {position: [0.2, 0.3, 0]}
grasps:
  - {robot: arm1, frame: {position: [-0.05, 0, 0]}, contact: rigid}
  - {robot: arm2, frame: {position: [0.05, 0, 0], rpy_deg: [0, 0, 180]}, contact: rigid}
task:
  duration: 12.0
  time_step: 0.001
  object_trajectory:
    interpolation: quintic
    waypoints:
      - {time: 0.0, position: [0.20, 0.30, 0]}
      - {time: 0.3, position: [0.23, 0.31, 0], rpy_deg: [0, 0, 5], step: true}
      - {time: 5.0, position: [0.23, 0.31, 0], rpy_deg: [0, 0, 5]}
      - {time: 10.0, position: [0.18, 0.33, 0], rpy_deg: [0, 0, -5]}
      - {time: 12.0, position: [0.18, 0.33, 0], rpy_deg: [0, 0, -5]}
controller:
  type: passive_joint
  period_s: 0.06                    # the hardware's sample period
  gains:                            # N/m, N s/m; N m/rad, N m s/rad
    position: {stiffness: 20, damping: 8}
    orientation: {stiffness: 0.4, damping: 0.12}
    internal_force_integral: 1      # 1/s
  squeeze:
    initial_N: 1
  noise:
    seed: 5
    joint_position: 1.0e-3          # rad
    joint_velocity: 1.0e-2          # rad/s
    force_N: 0.05
    moment_Nm: 0.002
output:
  record_every: 20
