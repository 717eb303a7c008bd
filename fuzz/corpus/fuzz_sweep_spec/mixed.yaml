scenario: gap
parameters:
  x: [1, "two", 3.5e-1]
  y.z: {from: -1, to: 1, step: 0.5}
seeds: [0, 5]
