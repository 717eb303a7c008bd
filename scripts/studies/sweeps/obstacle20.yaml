# Per-seed success of the full system at the obstacle near its limit (docs/results.md,
# "Why the obstacle limit moved"), before the climbing leg extension (obstacle_extension.yaml
# has it on and off). Weights: neurohex train --out out/weights.json --seed 1
# (paths are relative to this file).
scenario: obstacle
args: [--weights, ../../../out/weights.json]
parameters:
  agent.climb_extension.enabled: [false]  # measured before the climbing leg extension
  world.terrain.obstacle_height_m: [0.15, 0.16, 0.17, 0.175, 0.18]
seeds: {from: 1, count: 20}
