# Which gait copes best with rougher ground? Four gaits x six reliefs, seeds 1-5, full system.
# docs/results.md, "Tetrapod against caterpillar on uneven ground".
scenario: uneven
args: [--weights, ../../../out/weights.json]
parameters:
  gait: [wave, tetrapod, caterpillar, tripod]
  world.terrain.uneven_relief_m: [0.03, 0.05, 0.07, 0.09, 0.12, 0.15]
seeds: {from: 1, count: 5}
