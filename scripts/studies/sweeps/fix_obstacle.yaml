scenario: obstacle
args: [--weights, ../../../out/weights.json]
parameters:
  agent.climb_extension.enabled: [false]  # measured before the climbing leg extension
  world.terrain.obstacle_height_m: [0.175]
  agent.integrator.elevation_after_unload: [true]
seeds: [1, 2, 3]
