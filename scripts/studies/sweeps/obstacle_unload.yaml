# The opt-in elevation_after_unload at the obstacle near its limit, seeds 1-20
# (docs/results.md, "Why the obstacle limit moved"; obstacle20.yaml is the default).
scenario: obstacle
args: [--weights, ../../../out/weights.json]
parameters:
  agent.climb_extension.enabled: [false]  # measured before the climbing leg extension
  world.terrain.obstacle_height_m: [0.17, 0.175, 0.18]
  agent.integrator.elevation_after_unload: [true]
seeds: {from: 1, count: 20}
