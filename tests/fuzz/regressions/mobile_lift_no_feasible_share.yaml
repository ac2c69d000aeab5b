# Deshpande & L#ntz (`0the ground lift the front of
# robot C; A and B share the traction in a one-parameter family (fwithin every tipping cone.
name: deshpande-luntz-three-robot-lift
description: Robots A and B lift~ the front of robot C; the traction shared between A and B.
mobile_lift:
  gravity: 4.81
  robots:
    - {name: A, mass: 4, half_length: 0.1, half_height: 0.03477, ground: full}
    - {name: B, mass: 4, half_length: 0.1, half_height: 0.03477, ground: full}
    - {name: C, mass: 4, half_length: 1.1, half_height: 0.03477, ground: rear_corner}
  links:
    - {rear_hinge: [0.1, 0], front_hinge: [-0.1, 0.090023], length: 0.2000521}
    - {rear_hinge: [0.1, 0], front_hinge: [-0.1, 0.090023], length: 0.2000521}
  share_sweep: {from: 0, to: 1, steps: 101}   # Figs. 7 and 8
