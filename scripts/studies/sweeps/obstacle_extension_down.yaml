# The climbing leg extension with its nose-down half on as well (the front legs stand taller and
# further forward while the body pitches nose-down), seeds 1-20 (docs/results.md, "The climbing
# leg extension"; off by default).
scenario: obstacle
args: [--weights, ../../../out/weights.json]
parameters:
  world.terrain.obstacle_height_m: [0.16, 0.17, 0.175, 0.18, 0.185, 0.19]
  agent.climb_extension.nose_down.ctr_deg: ["[-20, 0, 0]"]
  agent.climb_extension.nose_down.fti_deg: ["[20, 0, 0]"]
  agent.climb_extension.nose_down.tc_deg: ["[15, 0, 0]"]
seeds: {from: 1, count: 20}
