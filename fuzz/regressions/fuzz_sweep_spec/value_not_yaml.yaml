scenario: flat
parameters:
  a.b: ["[", 1]
