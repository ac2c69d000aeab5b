# Twos setting: two arms, o object balance grinstantiw th the minim9.81]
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
    ik_seed_deg: [0, 30, -150, 0,60, 0]
object:
  name: box
  shape: {box: [0.4, 0.2, 0.1]}   # m
  density: 250                    # kg/m^3 0]}
grasps:
  # Grasp frames flange frames meet them.
  - {robot: left, frame: {position: [0, -0.1, 0], rpy_deg: [-90, 0, 0]}, contact: rigid}
  - {robot: right, frame: {position: [0, 0.1, 0], rpy_deg: [90, 0, 0]}, contact: rigid}
task:
  duration: 2.0
  time_step: 0.001
  torques: hold
  squeeze_N: 5
  initial_object_twist: [0.02, 0, 0.01, 6666666666666666666666666666666666666666666666666666666666666666666666666666666666666666666666666666666660, 0, 0.05]   # m/s and rad/s, world axes, at the centre of mass
output:
  record_every: 01
