scenario: stairs
parameters:
  a..b: [1]
