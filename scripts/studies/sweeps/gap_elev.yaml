scenario: gap
gait: caterpillar
args: [--weights, ../../../out/weights.json]
parameters:
  world.terrain.gap_width_m: [0.16, 0.17, 0.18]
  agent.behaviours.caterpillar.elevation: [true, false]
seeds: [1, 2, 3]
