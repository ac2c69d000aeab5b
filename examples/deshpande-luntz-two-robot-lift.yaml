# Deshpande & Luntz, physically cooperating mobile robots (`004_*`): robot A, on the ground, lifts
# the front of robot B through a massless link hinged on both; B pivots on its rear-bottom corner.
# The paper gives no dimensions: the geometry is the one ../docs/reference.md derives from its
# numbers (4 kg robots, g = 9.81; (h + b_h)/l = 1.24793, link slope 0.5039, A's hinge at the
# middle of its front face, the link one robot length long). Statics do not depend on the scale
# l = 0.1 m. coopdyn gives the traction 31.444 N on each robot, the friction A and B need (1.344,
# 0.571) and A's tipping fraction (-0.210).
name: deshpande-luntz-two-robot-lift
description: Robot A lifts the front of robot B (static lift and the dynamic lift of Fig. 5).
mobile_lift:
  gravity: 9.81
  robots:   # rear to front; positions are measured from each robot's centre, x forward, y up
    - {name: A, mass: 4, half_length: 0.1, half_height: 0.03477, ground: full}
    - {name: B, mass: 4, half_length: 0.1, half_height: 0.03477, ground: rear_corner}
  links:
    # A's hinge at the middle of its front face; B's above its rear-bottom corner, b_h = 0.090023 m
    # above its centre.
    - {rear_hinge: [0.1, 0], front_hinge: [-0.1, 0.090023], length: 0.2000521}
  acceleration_sweep: {from: 0, to: 0.3, steps: 31}   # a/g: both robots accelerate forward (Fig. 5)
  dynamic_lift: {traction_ratio: 2}   # the acceleration at which B pulls twice as hard as A
