scenario: obstacle
parameters:
  a.b: {from: 1, to: 0, step: 1}
