# The gap near its limit over ten seeds: the reservoir against the template predictor
# (docs/results.md, "How the gap limit reached 0.18 m").
scenario: gap
gait: caterpillar
args: [--weights, ../../../out/weights.json]
parameters:
  world.terrain.gap_width_m: [0.16, 0.17, 0.18]
  agent.forward_model.predictor: [reservoir, template]
seeds: {from: 1, count: 10}
