# The gap near its limit over ten seeds: the reservoir against the template predictor
# (docs/results.md, "Why the full system is behind its ablations at the gap").
scenario: gap
gait: caterpillar
args: [--weights, ../../../out/weights.json]
parameters:
  world.terrain.gap_width_m: [0.16, 0.17]
  agent.forward_model.predictor: [reservoir, template]
seeds: {from: 1, count: 10}
