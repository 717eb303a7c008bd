scenario: gap
gait: caterpillar
args: [--weights, ../../../out/weights.json]
parameters:
  world.terrain.gap_width_m: [0.16, 0.17, 0.18]
  agent.integrator.elevation_after_unload: [true]
seeds: [1, 2, 3]
