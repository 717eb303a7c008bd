# The gap near its limit over ten seeds: backbone control on and off
# (docs/results.md, "How the gap limit reached 0.18 m").
scenario: gap
gait: caterpillar
args: [--weights, ../../../out/weights.json]
parameters:
  world.terrain.gap_width_m: [0.16, 0.17, 0.18]
  agent.ablation.backbone: [true, false]
seeds: {from: 1, count: 10}
