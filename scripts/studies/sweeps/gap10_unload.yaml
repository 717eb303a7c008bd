# The opt-in elevation_after_unload at the gap over ten seeds (docs/results.md, "Why the
# obstacle limit moved": it costs the gap; gap10_reflex.yaml holds the default's rows).
scenario: gap
gait: caterpillar
args: [--weights, ../../../out/weights.json]
parameters:
  world.terrain.gap_width_m: [0.15, 0.16, 0.17]
  agent.integrator.elevation_after_unload: [true]
seeds: {from: 1, count: 10}
