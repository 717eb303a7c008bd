scenario: flat
parameters:
  a: ["x|b=y", "x"]
  b: ["z", "y|b=z"]
