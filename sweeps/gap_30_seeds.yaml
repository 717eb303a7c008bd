# The 15 cm gap with the full system on seeds 1..30 (docs/results.md, "every seed"):
#   neurohex sweep --spec sweeps/gap_30_seeds.yaml --out out/gap30 --jobs 2
# Needs out/weights.json in the source folder (scripts/demo, or neurohex train --out
# out/weights.json); paths in `args` are relative to this file.
scenario: gap
args: [--weights, ../out/weights.json]
seeds: {from: 1, count: 30}
