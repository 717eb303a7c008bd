# The climbing leg extension (agent.climb_extension) on and off at the obstacle near its limit,
# seeds 1-20 (docs/results.md, "The climbing leg extension"). Weights: neurohex
# train --out out/weights.json --seed 1 (paths are relative to this file).
scenario: obstacle
args: [--weights, ../../../out/weights.json]
parameters:
  world.terrain.obstacle_height_m: [0.15, 0.16, 0.17, 0.175, 0.18, 0.185, 0.19]
  agent.climb_extension.enabled: [false, true]
seeds: {from: 1, count: 20}
