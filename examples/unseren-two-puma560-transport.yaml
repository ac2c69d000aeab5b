# Unseren's setting under closed-loop control: two PUMA 560 carry the 2 kg box of
# two-puma560-box.yaml about 0.3 m along a curved path, turning it 30 degrees, in 3 s, through
# waypoints it does not stop at. They hold a 10 N squeeze that steps to 20 N at 1.5 s. The
# decoupled controller (001_*, eqs. 4.52-4.69) runs at 1 kHz on noisy joint and wrist force
# readings; set `type: object_computed_torque` for the baseline, and `object_mass_scale: 1.2`
# under `model_error` for a controller that believes the box 20 % heavier than it is.
name: unseren-two-puma560-transport
description: Two PUMA 560 carry a box along a curved path under Unseren's decoupled controller.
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
  duration: 3.5
  time_step: 0.001
  object_trajectory:
    interpolation: quintic_spline   # through the waypoints without stopping
    waypoints:
      - {time: 0.0, position: [0.45, 0.00, 0.20], rpy_deg: [0, 0, 0]}
      - {time: 1.0, position: [0.52, 0.04, 0.27], rpy_deg: [0, 0, 8]}
      - {time: 2.0, position: [0.55, 0.09, 0.36], rpy_deg: [0, 0, 20]}
      - {time: 3.0, position: [0.50, 0.10, 0.45], rpy_deg: [0, 0, 30]}
controller:
  type: decoupled                   # or object_computed_torque
  period_s: 0.001                   # 1 kHz, a whole number of time steps
  gains:
    position: {stiffness: 400, damping: 40}      # 1/s^2, 1/s: critically damped at 20 rad/s
    orientation: {stiffness: 400, damping: 40}
    internal_force_integral: 20                  # 1/s, on the measured internal-force error
  internal_forces: orthogonal       # or master_slave
  squeeze:
    initial_N: 10
    changes: [{time: 1.5, value_N: 20, ramp_s: 0}]
  noise:                            # standard deviations; the seed makes a run repeatable
    seed: 7
    joint_position: 2.0e-5          # rad: a 17-bit encoder
    joint_velocity: 2.0e-3          # rad/s
    force_N: 0.3                    # each axis of each wrist sensor
    moment_Nm: 0.02
  model_error: {object_mass_scale: 1.0}
output:
  record_every: 10
