# The wave gait's reflexes switched off one at a time at the obstacle near its limit, seeds 1-10
# (docs/results.md, "Why the obstacle limit moved"; obstacle20.yaml is the default).
scenario: obstacle
args: [--weights, ../../../out/weights.json]
parameters:
  agent.climb_extension.enabled: [false]  # measured before the climbing leg extension
  world.terrain.obstacle_height_m: [0.17, 0.175, 0.18]
  agent.behaviours.wave.elevation: [true, false]
  agent.behaviours.wave.searching: [true, false]
seeds: {from: 1, count: 10}
