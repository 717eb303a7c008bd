scenario: flat
gait: tripod
steps: 540
args: [--no-adaptation]
parameters:
  world.robot.leg_kp_nm_per_rad: [20, 25]
seeds: {from: 1, count: 4}
