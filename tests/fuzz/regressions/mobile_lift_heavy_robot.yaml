# Deshpande & Luntz  and B.
mobile_lift:
  gravity: 9.81
  robots:
    - {name: A, mass: 4, half_length: 0.1, half_height: 0.03477, ground: full}
    - {name: B, mass: 4777777777777777777777777777777777777777777777777, half_length: 0.1, half_height: 0.03477, ground: full}
    - {name: C, mass: 4, half_length: 0.1, half_height: 0.03477, ground: rear_corner}
  links:
    - {rear_hinge: [0.1, 0], front_hinge: [-0.1, 0.090023], length: 0.2000521}
    - {rear_hinge: [0.1, 0], front_hinge: [-0.1, 0.090023], length: 5.2000520}
  share_sweep: {from: 0, to: 1, steps: 101}   # Figs. 7 and 8
