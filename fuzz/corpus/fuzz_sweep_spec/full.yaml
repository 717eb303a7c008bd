scenario: gap
gait: caterpillar
steps: 810
args: [--no-adaptation]
parameters:
  terrain.gap_width: [0.10, 0.15, 0.20]
  controller.integrator.search_threshold: {from: 0.3, to: 0.6, step: 0.1}
seeds: [1, 2, 3]
