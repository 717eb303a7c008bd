# The template predictor (the forward models replaced by the CPG's delayed stance flag) at the
# obstacle near its limit, with the climbing leg extension on and off, seeds 1-20
# (docs/results.md, "The climbing leg extension").
scenario: obstacle
args: [--weights, ../../../out/weights.json, --forward-model, template]
parameters:
  world.terrain.obstacle_height_m: [0.17, 0.175, 0.18, 0.185, 0.19]
  agent.climb_extension.enabled: [false, true]
seeds: {from: 1, count: 20}
