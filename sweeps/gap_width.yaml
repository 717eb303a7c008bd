# Gap width × ablation-free adaptive controller, 3 seeds each: 15 runs.
#   neurohex sweep --spec sweeps/gap_width.yaml --out out/sweep-gap --jobs 2
# (paths in `args` are relative to this file: ../out/weights.json is the demo's, made by
#  scripts/demo or `neurohex train --out out/weights.json` in the source folder)
scenario: gap
args: [--weights, ../out/weights.json]
parameters:
  world.terrain.gap_width_m: {from: 0.10, to: 0.18, step: 0.02}
seeds: [1, 2, 3]
