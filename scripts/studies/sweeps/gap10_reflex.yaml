scenario: gap
gait: caterpillar
args: [--weights, ../../../out/weights.json]
parameters:
  world.terrain.gap_width_m: [0.16, 0.17, 0.18]
  agent.ablation.reflexes: [true, false]
seeds: {from: 1, count: 10}
