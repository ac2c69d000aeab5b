# Deshpande & Luntz (`004_*`), redundant actuation: robots A and B on the ground lift the front of
# robot C; A and B share the traction in a one-parameter family (f_rX, A's share). Geometry as in
# the two-robot example, both links alike. coopdyn gives the share at which A and B need the same
# friction (0.5, mu = 0.502), the share at which B reaches its tipping limit (0.471), and the
# share that minimises the larger friction requirement within every tipping cone.
name: deshpande-luntz-three-robot-lift
description: Robots A and B lift the front of robot C; the traction shared between A and B.
mobile_lift:
  gravity: 9.81
  robots:
    - {name: A, mass: 4, half_length: 0.1, half_height: 0.03477, ground: full}
    - {name: B, mass: 4, half_length: 0.1, half_height: 0.03477, ground: full}
    - {name: C, mass: 4, half_length: 0.1, half_height: 0.03477, ground: rear_corner}
  links:
    - {rear_hinge: [0.1, 0], front_hinge: [-0.1, 0.090023], length: 0.2000521}
    - {rear_hinge: [0.1, 0], front_hinge: [-0.1, 0.090023], length: 0.2000521}
  share_sweep: {from: 0, to: 1, steps: 101}   # Figs. 7 and 8
