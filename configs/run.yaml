# Example config for `neurohex run --config configs/run.yaml` (every key optional; absent keys
# keep the model defaults (docs/model.md); unknown keys are refused with exit code 2). Command-line options
# override what is set here. Every run saves its full resolved config as <out>/config.yaml,
# which repeats the run exactly when passed back with --config.
scenario: gap          # flat | gap | obstacle | stairs | uneven
gait: caterpillar      # wave | tetrapod | caterpillar | tripod (default: the scenario's default gait)
steps: 0               # control steps at 27 Hz; 0 = the scenario's time limit (gap: 60 s)
seed: 1                # draws the start pose, the sensor noise and the uneven height field
world:
  terrain:
    gap_width_m: 0.15  # model.md §6 default; --gap-width overrides
  robot:
    leg_kp_nm_per_rad: 25   # servo gain (tuned, docs/sim.md); torque/speed limits are fixed
  sensors:
    noise_sigma: 0.02       # model.md §6: 2 % noise on foot and range signals
agent:
  cpg:
    heading:
      enabled: true         # heading keeper (model.md §2.5)
