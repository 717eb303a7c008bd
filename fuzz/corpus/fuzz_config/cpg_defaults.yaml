oscillator:
  w_self: 1.3999999999999999
  w_cross: 0.17999999999999999
  initial_output:
    - 0.10000000000000001
    - 0.10000000000000001
pcpg:
  threshold: 0.84999999999999998
  initial_phase_steps: 1
psn:
  input_bias: 1
  w_p: 0.5
  w_inh: 5
  w_hid: 0.5
  b_hid: 0.5
  w_out: 3
  b_out: -1.3500000000000001
vrn:
  w: 1.7245999999999999
  b: -2.48285
  gain_x: 1.75
  gain_y: 5
  gain_v: 0.5
premotor:
  gain_tc: -2.5
  gain_ctr: 5
  gain_fti_fh: -5
  gain_fti_mid: 5
  bias: -0.5
legs:
  tc_delay:
    - 32
    - 16
    - 0
    - 80
    - 64
    - 48
  ctr_delay:
    - 34
    - 17
    - 0
    - 82
    - 65
    - 48
  fti_delay:
    - 32
    - 15
    - 0
    - 80
    - 63
    - 48
  fti_scale:
    - -1.5
    - -1.2
    - 1.5
  tc_extra_delay: 0
  swing_rise_threshold: 0
  stance_ctr: -1
joints:
  ranges:
    front:
      tc_deg:
        - 0
        - 50
      ctr_deg:
        - 45
        - 75
      fti_deg:
        - -130
        - -120
    middle:
      tc_deg:
        - -30
        - 20
      ctr_deg:
        - 45
        - 75
      fti_deg:
        - -130
        - -120
    hind:
      tc_deg:
        - -60
        - -10
      ctr_deg:
        - 45
        - 75
      fti_deg:
        - -130
        - -120
  posture:
    ctr_offset_deg:
      - 0
      - 0
    fti_offset_deg:
      - 0
      - 0
  limits:
    tc_deg:
      - -70
      - 70
    tc_middle_deg:
      - -60
      - 60
    ctr_deg:
      - -75
      - 75
    fti_deg:
      - -130
      - -20
    bj_deg:
      - -45
      - 45
  tc_network:
    - -0.91000000000000003
    - 0.91000000000000003
  ctr_network:
    - -1
    - 0.95999999999999996
  fti_network:
    - -1
    - 1
  bj_normal: -0.050000000000000003
  bj_range_deg: 45
  elevation_fti: 0.80000000000000004
heading:
  enabled: true
  wave: {gain: 4.5, integral_gain: 0}
  tetrapod: {gain: 1, integral_gain: 0.005}
  caterpillar: {gain: 4.5, integral_gain: 0}
  tripod: {gain: 4.5, integral_gain: 0}
mi_slew_per_step: 0.001
