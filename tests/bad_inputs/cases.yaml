# Bad inputs to the `neurohex` CLI and what they must get.
#
# Each case runs `neurohex ARGV` in a fresh, empty folder (so file names are relative) after
# its `setup` steps, and must exit with `exit` (2 = bad input; never 1, never a signal), write
# nothing to stdout and have `stderr` as a substring of its standard error.
# tests/bad_inputs/test_bad_inputs.cpp runs them all; scripts/bad-inputs-doc prints
# docs/bad-inputs.md from them (the test checks that the doc names every id).
#
# setup steps (in order, names relative to the case's folder):
#   {write: NAME, text: TEXT}                   a text file
#   {write: NAME, hex: "00ff..."}               a file of raw bytes
#   {mkdir: NAME}                               a folder
#   {weights: NAME}                             a valid weights file (neurohex train, 1 step per
#                                               gait; made once per build and copied)
#   {neurohex: [ARGS...]}                       run neurohex ARGS (must exit 0)
#   {truncate: NAME, from: SRC, bytes: N}       the first N bytes of SRC
#   {json_set: NAME, from: SRC, pointer: /a/0, value: JSON}
#                                               SRC with the JSON value at the pointer replaced
#   {json_remove: NAME, from: SRC, pointer: /a} SRC without the member at the pointer
#   {fifo: NAME}                                a FIFO (named pipe); must still be one after
#   {symlink: NAME, to: TARGET}                 a symbolic link (may dangle); must still be one
# In argv and setup, {data} is the folder of the AMOS-II recordings ($NEUROHEX_DATA_DIR/amos2-...).
cases:
  # ---- the command line itself ------------------------------------------------------------
  - id: no-subcommand
    about: no sub-command at all
    argv: []
    exit: 2
    stderr: "neurohex: give a command: adapt, config, course, fm, gait, limits, mjcf, reproduce, run, sweep, train"
  - id: unknown-subcommand
    about: a sub-command that does not exist
    argv: [fly]
    exit: 2
    stderr: "neurohex fly: unknown command; valid: "

  # ---- changes of the body, the senses and the ground (run --change, adapt) -------------
  - id: change-unknown-kind
    about: a change kind that does not exist
    argv: [run, --no-adaptation, --change, wobble:1]
    exit: 2
    stderr: "change 'wobble:1': unknown change kind 'wobble'; valid: foot-gain:LEG:G"
  - id: change-unknown-leg
    about: a change on a leg that does not exist
    argv: [run, --no-adaptation, --change, foot-gain:L7:0.5]
    exit: 2
    stderr: "change 'foot-gain:L7:0.5': unknown leg 'L7'; valid: R1, R2, R3, L1, L2, L3"
  - id: change-gain-range
    about: a foot gain outside (0, 2]
    argv: [run, --no-adaptation, --change, foot-gain:L1:3]
    exit: 2
    stderr: "gain G = 3 is outside (0, 2]"
  - id: change-mass-range
    about: a payload outside (0, 3] kg
    argv: [run, --no-adaptation, --change, payload:5]
    exit: 2
    stderr: "mass KG = 5 is outside (0, 3]"
  - id: change-offset-range
    about: a payload beyond the rear segment
    argv: [run, --no-adaptation, --change, payload:1:0.5]
    exit: 2
    stderr: "offset X = 0.5 is outside [-0.155, 0.155]"
  - id: change-scale-range
    about: a tibia scale outside [0.4, 1)
    argv: [run, --no-adaptation, --change, leg-short:R2:0.1]
    exit: 2
    stderr: "scale S = 0.1 is outside [0.4, 1)"
  - id: change-angle-range
    about: a slope outside ±15°
    argv: [run, --no-adaptation, --change, slope:30]
    exit: 2
    stderr: "angle DEG = 30 is outside [-15, 15]"
  - id: change-stiffness-range
    about: a ground stiffness scale outside [0.02, 1)
    argv: [run, --no-adaptation, --change, soft-ground:2]
    exit: 2
    stderr: "stiffness scale K = 2 is outside [0.02, 1)"
  - id: change-arguments
    about: a change with too few arguments
    argv: [run, --no-adaptation, --change, foot-gain:L1]
    exit: 2
    stderr: "'foot-gain' takes 2 arguments, got 1"
  - id: change-onset-not-number
    about: an onset that is not a number
    argv: [run, --no-adaptation, --change, slope:5@soon]
    exit: 2
    stderr: "onset T 'soon' is not a number"
  - id: change-onset-after-end
    about: a change that begins after the run's end
    argv: [run, --no-adaptation, --steps, "100", --change, foot-gain:L1:0.5@40]
    exit: 2
    stderr: "onset T = 40 s is after the run's end (3.7037 s)"
  - id: change-duplicate
    about: two changes of the same kind on the same leg
    argv: [run, --no-adaptation, --change, foot-gain:L1:0.5, --change, foot-gain:L1:0.8@10]
    exit: 2
    stderr: "a second 'foot-gain' change on L1 (the first: 'foot-gain:L1:0.5')"
  - id: change-scenario
    about: a change the scenario cannot take
    argv: [run, --no-adaptation, --scenario, gap, --change, slope:5]
    exit: 2
    stderr: "the scenario cannot take a slope: only 'flat' can"
  - id: adapt-no-change
    about: adapt without a change
    argv: [adapt, --weights, w.json]
    exit: 2
    stderr: "--change is required"
  - id: adapt-course-without-course
    about: adapt on the course scenario without saying which course
    setup:
      - {weights: w.json}
    argv: [adapt, --weights, w.json, --scenario, course, --change, "foot-gain:L1:0.3"]
    exit: 2
    stderr: "adapt.world.terrain: the course scenario needs a course: --course FILE.yaml or a preset (mixed, hills)"
  - id: adapt-course-on-another-scenario
    about: adapt with --course on a scenario that is not a course
    setup:
      - {weights: w.json}
    argv: [adapt, --weights, w.json, --course, mixed, --change, "foot-gain:L1:0.3"]
    exit: 2
    stderr: "course = 'mixed' is only used by --scenario course (scenario here: flat)"

  # ---- run: options -----------------------------------------------------------------------
  - id: run-unknown-option
    about: an option run does not have
    argv: [run, --frobnicate, --no-adaptation]
    exit: 2
    stderr: "--frobnicate"
  - id: run-unknown-scenario
    about: a scenario that does not exist
    argv: [run, --scenario, moon, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "moon"
  - id: run-unknown-gait
    about: a gait that does not exist
    argv: [run, --gait, gallop, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "gallop"
  - id: run-steps-zero
    about: "--steps below its range [1, 10^7]"
    argv: [run, --no-adaptation, --steps, "0", --out, out]
    exit: 2
    stderr: "--steps"
  - id: run-steps-not-a-number
    about: "--steps that is not an integer"
    argv: [run, --no-adaptation, --steps, ten, --out, out]
    exit: 2
    stderr: "--steps"
  - id: run-seed-negative
    about: "--seed below 0"
    argv: [run, --no-adaptation, --steps, "2", --seed, "-1", --out, out]
    exit: 2
    stderr: "--seed"
  - id: run-gap-width-range
    about: "--gap-width outside [0, 1] m"
    argv: [run, --scenario, gap, --no-adaptation, --steps, "2", --gap-width, "2", --out, out]
    exit: 2
    stderr: "--gap-width"
  - id: run-gap-width-nan
    about: "--gap-width nan"
    argv: [run, --scenario, gap, --no-adaptation, --steps, "2", --gap-width, nan, --out, out]
    exit: 2
    stderr: "gap-width"
  - id: run-gap-depth-zero
    about: "--gap-depth outside (0, 20] m"
    argv: [run, --scenario, gap, --no-adaptation, --steps, "2", --gap-depth, "0", --out, out]
    exit: 2
    stderr: "--gap-depth"
  - id: run-obstacle-height-zero
    about: "--obstacle-height outside (0, 0.5] m"
    argv: [run, --scenario, obstacle, --no-adaptation, --steps, "2", --obstacle-height, "0",
           --out, out]
    exit: 2
    stderr: "--obstacle-height"
  - id: run-stairs-steps-range
    about: "--stairs-steps outside 1…20"
    argv: [run, --scenario, stairs, --no-adaptation, --steps, "2", --stairs-steps, "50",
           --out, out]
    exit: 2
    stderr: "--stairs-steps"
  - id: run-relief-negative
    about: "--relief outside [0, 0.2] m"
    argv: [run, --scenario, uneven, --no-adaptation, --steps, "2", --relief, "-0.1", --out, out]
    exit: 2
    stderr: "--relief"
  - id: run-unknown-ablation
    about: "--ablate with a name that is not an ablation"
    argv: [run, --ablate, legs, --forward-model, template, --steps, "2", --out, out]
    exit: 2
    stderr: "valid: reflexes, backbone"
  - id: run-unknown-forward-model
    about: "--forward-model that does not exist"
    argv: [run, --forward-model, lstm, --steps, "2", --out, out]
    exit: 2
    stderr: "valid: reservoir, template"
  - id: run-snapshot-malformed
    about: "--snapshot without STEP:FILE.png"
    argv: [run, --no-adaptation, --steps, "2", --snapshot, picture.png, --out, out]
    exit: 2
    stderr: "--snapshot"
  - id: run-snapshot-after-end
    about: "--snapshot of a step after the last one"
    argv: [run, --no-adaptation, --steps, "2", --snapshot, "100:x.png", --out, out]
    exit: 2
    stderr: "after the last step 2"
  - id: run-unknown-view
    about: "--view that is not a camera preset"
    argv: [run, --no-adaptation, --steps, "2", --view, sky, --snapshot, "1:x.png", --out, out]
    exit: 2
    stderr: "sky"
  - id: run-out-under-a-file
    about: "--out inside a regular file"
    setup:
      - {write: file.txt, text: "not a folder\n"}
    argv: [run, --no-adaptation, --steps, "2", --out, file.txt/run]
    exit: 2
    stderr: "--out file.txt/run"
  - id: run-video-unwritable
    about: "--video in a folder that does not exist"
    argv: [run, --no-adaptation, --steps, "2", --video, nodir/run.mp4, --out, out]
    exit: 2
    stderr: "nodir/run.mp4"

  # ---- run: weights -----------------------------------------------------------------------
  - id: run-adaptive-no-weights
    about: the adaptive controller without --weights
    argv: [run, --scenario, gap, --steps, "2", --out, out]
    exit: 2
    stderr: "neurohex train --out"
  - id: run-weights-missing
    about: "--weights names no file"
    argv: [run, --scenario, gap, --weights, nope.json, --steps, "2", --out, out]
    exit: 2
    stderr: "nope.json not found"
  - id: run-weights-directory
    about: "--weights names a folder"
    setup:
      - {mkdir: wdir}
    argv: [run, --scenario, gap, --weights, wdir, --steps, "2", --out, out]
    exit: 2
    stderr: "wdir: is a folder"
  - id: run-weights-truncated
    about: a weights file cut off after 1000 bytes
    setup:
      - {weights: W.json}
      - {truncate: T.json, from: W.json, bytes: 1000}
    argv: [run, --scenario, gap, --weights, T.json, --steps, "2", --out, out]
    exit: 2
    stderr: "T.json: not valid JSON"
  - id: run-weights-empty
    about: an empty weights file
    setup:
      - {write: E.json, text: ""}
    argv: [run, --scenario, gap, --weights, E.json, --steps, "2", --out, out]
    exit: 2
    stderr: "E.json: not valid JSON"
  - id: run-weights-not-json
    about: a weights file that is plain text
    setup:
      - {write: W.json, text: "these are my weights\n"}
    argv: [run, --scenario, gap, --weights, W.json, --steps, "2", --out, out]
    exit: 2
    stderr: "W.json: not valid JSON"
  - id: run-weights-json-array
    about: a weights file that is a JSON list
    setup:
      - {write: W.json, text: "[1, 2, 3]\n"}
    argv: [run, --scenario, gap, --weights, W.json, --steps, "2", --out, out]
    exit: 2
    stderr: "W.json: must be a JSON object"
  - id: run-weights-number-overflow
    about: "a number too large for a double (1e999)"
    setup:
      - {write: W.json, text: "{\"format\": \"neurohex-forward-models\", \"version\": 1e999}\n"}
    argv: [run, --scenario, gap, --weights, W.json, --steps, "2", --out, out]
    exit: 2
    stderr: "W.json: not valid JSON"
  - id: run-weights-format-not-text
    about: "a weights header whose format is a number"
    setup:
      - {write: W.json, text: "{\"format\": 1}\n"}
    argv: [run, --scenario, gap, --weights, W.json, --steps, "2", --out, out]
    exit: 2
    stderr: "W.json: key 'format' must be text"
  - id: run-weights-is-a-model
    about: a single reservoir model (fm eval --save) given as weights
    setup:
      - {neurohex: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
                    "{data}/TargetData_4000.txt", --save, M.json]}
    argv: [run, --scenario, gap, --weights, M.json, --steps, "2", --out, out]
    exit: 2
    stderr: "make weights with 'neurohex train --out FILE'"
  - id: run-weights-wrong-version
    about: a weights file of version 99
    setup:
      - {weights: W.json}
      - {json_set: V.json, from: W.json, pointer: /version, value: "99"}
    argv: [run, --scenario, gap, --weights, V.json, --steps, "2", --out, out]
    exit: 2
    stderr: "V.json: unsupported version 99"
  - id: run-weights-gait-count
    about: weights trained for two gaits instead of four
    setup:
      - {weights: W.json}
      - {json_set: G.json, from: W.json, pointer: /gaits, value: "[\"wave\", \"tetrapod\"]"}
    argv: [run, --scenario, gap, --weights, G.json, --steps, "2", --out, out]
    exit: 2
    stderr: "do not match the gaits"
  - id: run-weights-missing-leg
    about: weights without leg L3
    setup:
      - {weights: W.json}
      - {json_remove: L.json, from: W.json, pointer: /legs/L3}
    argv: [run, --scenario, gap, --weights, L.json, --steps, "2", --out, out]
    exit: 2
    stderr: "missing leg 'L3'"
  - id: run-weights-reservoir-shape
    about: "leg R1 says 20 neurons, its matrices have 30"
    setup:
      - {weights: W.json}
      - {json_set: S.json, from: W.json, pointer: /legs/R1/params/reservoir/size, value: "20"}
    argv: [run, --scenario, gap, --weights, S.json, --steps, "2", --out, out]
    exit: 2
    stderr: "legs.R1: weights.weights: has 30 rows, expected 20"
  - id: run-weights-output-count
    about: "leg R2 with 2 outputs instead of one per trained gait"
    setup:
      - {weights: W.json}
      - {json_set: O.json, from: W.json, pointer: /legs/R2/outputs, value: "2"}
    argv: [run, --scenario, gap, --weights, O.json, --steps, "2", --out, out]
    exit: 2
    stderr: "legs.R2"
  - id: run-weights-not-finite
    about: "a weight that is the text \"nan\" instead of a number"
    setup:
      - {weights: W.json}
      - {json_set: N.json, from: W.json, pointer: /legs/L1/weights/gain/0, value: "\"nan\""}
    argv: [run, --scenario, gap, --weights, N.json, --steps, "2", --out, out]
    exit: 2
    stderr: "weights.gain[0]: must be a finite number"
  - id: run-weights-of-an-older-build
    about: "weights trained before tripod was (three gaits) on flat ground, whose gait is tripod"
    setup:
      - {weights: W.json}
      - {json_set: O.json, from: W.json, pointer: /gaits, value: "[\"wave\", \"tetrapod\", \"caterpillar\"]"}
    argv: [run, --scenario, flat, --weights, O.json, --steps, "2", --out, out]
    exit: 2
    stderr: "(a file from an older neurohex?); make new weights with 'neurohex train --out FILE'"

  # ---- run: YAML config -------------------------------------------------------------------
  - id: config-missing
    about: "--config names no file"
    argv: [run, --no-adaptation, --steps, "2", --config, nope.yaml, --out, out]
    exit: 2
    stderr: "nope.yaml: file not found"
  - id: config-directory
    about: "--config names a folder"
    setup:
      - {mkdir: conf}
    argv: [run, --no-adaptation, --steps, "2", --config, conf, --out, out]
    exit: 2
    stderr: "conf: is a folder, expected a file"
  - id: config-empty
    about: an empty config file
    setup:
      - {write: c.yaml, text: ""}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "c.yaml: must be a mapping"
  - id: config-binary
    about: binary garbage as config
    setup:
      - {write: c.yaml, hex: "00fffe0122bad0c0ffee5c9b0a"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "c.yaml:1:3: YAML syntax error: unknown escape character: \\x"
  - id: config-syntax-error
    about: an unclosed YAML list
    setup:
      - {write: c.yaml, text: "world: [1, 2\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "c.yaml:2:1: YAML syntax error"
  - id: config-unknown-key
    about: a key the agent section does not have
    setup:
      - {write: c.yaml, text: "agent:\n  nonsense: 1\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "c.yaml.agent: unknown key 'nonsense'; valid keys:"
  - id: config-misspelt-top-key
    about: a misspelt top-level key
    setup:
      - {write: c.yaml, text: "sceanrio: gap\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "unknown key 'sceanrio'"
  - id: config-fault-unknown-leg
    about: an injected fault on a leg that does not exist
    setup:
      - {write: c.yaml, text: "world:\n  faults:\n    foot: {legs: [R7], mode: nan}\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "world.faults.foot: legs: unknown leg 'R7'"
  - id: config-fault-mode-without-legs
    about: a fault mode with no leg to break
    setup:
      - {write: c.yaml, text: "world:\n  faults:\n    foot: {mode: stuck}\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "needs at least one leg"
  - id: config-fault-unknown-mode
    about: an unknown fault mode
    setup:
      - {write: c.yaml, text: "world:\n  faults:\n    range: {sides: [left], mode: broken}\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "unknown value 'broken'"
  - id: config-wrong-type
    about: "steps: many"
    setup:
      - {write: c.yaml, text: "steps: many\n"}
    argv: [run, --no-adaptation, --config, c.yaml, --out, out]
    exit: 2
    stderr: "key 'steps' cannot read 'many' as an integer"
  - id: config-section-not-mapping
    about: "world: 3"
    setup:
      - {write: c.yaml, text: "world: 3\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "key 'world' must be a mapping"
  - id: config-list-as-key
    about: a YAML key that is a list
    setup:
      - {write: c.yaml, text: "? [a, b]\n: 1\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "c.yaml:1:3: a key must be plain text"
  - id: config-out-of-range
    about: "contact_threshold: 1.5 (allowed: (0, 1))"
    setup:
      - {write: c.yaml, text: "contact_threshold: 1.5\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "contact_threshold"
  - id: config-nan
    about: "a NaN gap width in the config"
    setup:
      - {write: c.yaml, text: "world:\n  terrain:\n    gap_width_m: .nan\n"}
    argv: [run, --scenario, gap, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "gap_width_m"
  - id: config-unknown-enum
    about: "a scenario name in the config that does not exist"
    setup:
      - {write: c.yaml, text: "scenario: moon\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "moon"

  - id: config-heading-integral-gain
    about: "agent.cpg.heading.tetrapod.integral_gain: 3 (allowed: [0, 1])"
    setup:
      - {write: c.yaml, text: "agent:\n  cpg:\n    heading:\n      tetrapod:\n        integral_gain: 3\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "c.yaml.agent.cpg.heading.tetrapod: integral_gain = 3 is outside the allowed range [0, 1]"
  - id: config-heading-old-gain-key
    about: "agent.cpg.heading.gain (the gains are per gait now: heading.<gait>.gain)"
    setup:
      - {write: c.yaml, text: "agent:\n  cpg:\n    heading:\n      gain: 2\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "gain"
  - id: config-foot-force-mean-not-bool
    about: "world.sensors.foot_force_mean: maybe"
    setup:
      - {write: c.yaml, text: "world:\n  sensors:\n    foot_force_mean: maybe\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "key 'foot_force_mean' cannot read 'maybe' as true/false"

  # ---- train ------------------------------------------------------------------------------
  - id: train-no-out
    about: train without --out
    argv: [train]
    exit: 2
    stderr: "--out is required"
  - id: train-steps-zero
    about: "--steps-per-gait 0 (allowed: 1…10^7)"
    argv: [train, --out, W.json, --steps-per-gait, "0"]
    exit: 2
    stderr: "--steps-per-gait"
  - id: train-transition-negative
    about: "--transition-steps -1 (allowed: 0…10^7)"
    argv: [train, --out, W.json, --transition-steps, "-1"]
    exit: 2
    stderr: "--transition-steps"
  - id: train-unknown-protocol
    about: "--protocol that does not exist"
    argv: [train, --out, W.json, --protocol, magic]
    exit: 2
    stderr: "valid: gated, paper"
  - id: train-out-no-folder
    about: "--out in a folder that does not exist"
    argv: [train, --out, nodir/W.json, --steps-per-gait, "1", --eval-steps, "1"]
    exit: 2
    stderr: "nodir/W.json: folder nodir does not exist"
  - id: train-out-is-folder
    about: "--out names a folder"
    setup:
      - {mkdir: W.json}
    argv: [train, --out, W.json, --steps-per-gait, "1", --eval-steps, "1"]
    exit: 2
    stderr: "W.json: is a folder, expected a file"
  - id: train-config-unknown-key
    about: a train config with an unknown key
    setup:
      - {write: c.yaml, text: "world:\n  gravity: 3\n"}
    argv: [train, --out, W.json, --config, c.yaml]
    exit: 2
    stderr: "unknown key 'gravity'"

  # ---- fm eval / fm predict ---------------------------------------------------------------
  - id: fm-no-subcommand
    about: fm without eval or predict
    argv: [fm]
    exit: 2
    stderr: "neurohex fm: give a command: eval, predict"
  - id: fm-unknown-subcommand
    about: fm with a sub-command it does not have
    argv: [fm, train]
    exit: 2
    stderr: "neurohex fm train: unknown command; valid: eval, predict"
  - id: fm-eval-seed-negative
    about: "fm eval --seed -1 (seeds are ≥ 0)"
    argv: [fm, eval, --input, "{data}/InputData_4000.txt", --target, "{data}/TargetData_4000.txt",
           --seed, "-1"]
    exit: 2
    stderr: "--seed"
  - id: fm-eval-input-missing
    about: "--input names no file"
    setup:
      - {write: t.txt, text: "0\n1\n"}
    argv: [fm, eval, --input, nope.txt, --target, t.txt]
    exit: 2
    stderr: "nope.txt: file not found"
  - id: fm-eval-input-directory
    about: "--input names a folder"
    setup:
      - {mkdir: in}
      - {write: t.txt, text: "0\n1\n"}
    argv: [fm, eval, --input, in, --target, t.txt]
    exit: 2
    stderr: "in: is a folder"
  - id: fm-eval-non-numeric
    about: a data file with a word on line 3
    setup:
      - {write: in.txt, text: "0.1\n0.2\nabc\n0.4\n"}
      - {write: t.txt, text: "0\n1\n0\n1\n"}
    argv: [fm, eval, --input, in.txt, --target, t.txt]
    exit: 2
    stderr: "in.txt:3: not a number: 'abc'"
  - id: fm-eval-nan
    about: a data file with NaN
    setup:
      - {write: in.txt, text: "0.1\nnan\n0.3\n"}
      - {write: t.txt, text: "0\n1\n0\n"}
    argv: [fm, eval, --input, in.txt, --target, t.txt]
    exit: 2
    stderr: "in.txt:2: value 'nan' is not finite"
  - id: fm-eval-empty-file
    about: an empty data file
    setup:
      - {write: in.txt, text: ""}
      - {write: t.txt, text: "0\n1\n"}
    argv: [fm, eval, --input, in.txt, --target, t.txt]
    exit: 2
    stderr: "in.txt: the file holds no values"
  - id: fm-eval-empty-line
    about: a data file with an empty line in the middle
    setup:
      - {write: in.txt, text: "0.1\n\n0.3\n"}
      - {write: t.txt, text: "0\n1\n0\n"}
    argv: [fm, eval, --input, in.txt, --target, t.txt]
    exit: 2
    stderr: "in.txt:2: empty line"
  - id: fm-eval-binary-data
    about: binary garbage as a data file
    setup:
      - {write: in.txt, hex: "7f454c460201010000ff00"}
      - {write: t.txt, text: "0\n"}
    argv: [fm, eval, --input, in.txt, --target, t.txt]
    exit: 2
    stderr: "in.txt:1: not a number: '\\x7fELF\\x02"
  - id: fm-eval-input-device
    about: a device (never-ending /dev/zero) as a data file
    setup:
      - {write: t.txt, text: "0\n"}
    argv: [fm, eval, --input, /dev/zero, --target, t.txt]
    exit: 2
    stderr: "/dev/zero: not a regular file"
  - id: config-device
    about: a device (never-ending /dev/zero) as a config file
    argv: [run, --no-adaptation, --steps, "2", --config, /dev/zero, --out, out]
    exit: 2
    stderr: "/dev/zero: not a regular file"
  - id: fm-eval-length-mismatch
    about: input and target of different lengths
    setup:
      - {write: in.txt, text: "0.1\n0.2\n0.3\n"}
      - {write: t.txt, text: "0\n1\n"}
    argv: [fm, eval, --input, in.txt, --target, t.txt]
    exit: 2
    stderr: "in.txt has 3 lines but t.txt has 2"
  - id: fm-eval-train-fraction
    about: "--train-fraction 1.5 (allowed: (0, 1))"
    argv: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
           "{data}/TargetData_4000.txt", --train-fraction, "1.5"]
    exit: 2
    stderr: "--train-fraction"
  - id: fm-eval-seeds-zero
    about: "--seeds 0 (allowed: 1…100000)"
    argv: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
           "{data}/TargetData_4000.txt", --seeds, "0"]
    exit: 2
    stderr: "--seeds"
  - id: fm-eval-config-unknown-key
    about: a reservoir config with an unknown key
    setup:
      - {write: esn.yaml, text: "reservoir:\n  neurons: 30\n"}
    argv: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
           "{data}/TargetData_4000.txt", --config, esn.yaml]
    exit: 2
    stderr: "esn.yaml.reservoir: unknown key 'neurons'"
  - id: fm-eval-config-out-of-range
    about: "a reservoir of 0 neurons"
    setup:
      - {write: esn.yaml, text: "reservoir:\n  size: 0\n"}
    argv: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
           "{data}/TargetData_4000.txt", --config, esn.yaml]
    exit: 2
    stderr: "size"
  - id: fm-eval-save-unwritable
    about: "--save in a folder that does not exist"
    argv: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
           "{data}/TargetData_4000.txt", --save, nodir/m.json]
    exit: 2
    stderr: "nodir/m.json: folder nodir does not exist"
  - id: fm-predict-model-missing
    about: "--model names no file"
    argv: [fm, predict, --model, nope.json, --input, "{data}/InputData_4000.txt"]
    exit: 2
    stderr: "nope.json: file not found"
  - id: fm-predict-model-truncated
    about: a model file cut off after 500 bytes
    setup:
      - {neurohex: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
                    "{data}/TargetData_4000.txt", --save, M.json]}
      - {truncate: T.json, from: M.json, bytes: 500}
    argv: [fm, predict, --model, T.json, --input, "{data}/InputData_4000.txt"]
    exit: 2
    stderr: "T.json: not a valid JSON model"
  - id: fm-predict-model-is-weights
    about: a weights file (neurohex train) given as a model
    setup:
      - {weights: W.json}
    argv: [fm, predict, --model, W.json, --input, "{data}/InputData_4000.txt"]
    exit: 2
    stderr: "W.json: format: is not 'neurohex-esn'"
  - id: fm-predict-model-wrong-version
    about: a model file of version 7
    setup:
      - {neurohex: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
                    "{data}/TargetData_4000.txt", --save, M.json]}
      - {json_set: V.json, from: M.json, pointer: /version, value: "7"}
    argv: [fm, predict, --model, V.json, --input, "{data}/InputData_4000.txt"]
    exit: 2
    stderr: "V.json: version: 7 is not supported"
  - id: fm-predict-model-shape
    about: "a model that says 10 neurons, its matrices have 30"
    setup:
      - {neurohex: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
                    "{data}/TargetData_4000.txt", --save, M.json]}
      - {json_set: S.json, from: M.json, pointer: /params/reservoir/size, value: "10"}
    argv: [fm, predict, --model, S.json, --input, "{data}/InputData_4000.txt"]
    exit: 2
    stderr: "S.json: weights.weights: has 30 rows, expected 10"
  - id: fm-predict-model-number-overflow
    about: "a model with a number too large for a double (1e999)"
    setup:
      - {write: M.json, text: "{\"format\": \"neurohex-esn\", \"version\": 1e999}\n"}
    argv: [fm, predict, --model, M.json, --input, "{data}/InputData_4000.txt"]
    exit: 2
    stderr: "M.json: not a valid JSON model"
  - id: fm-predict-input-non-numeric
    about: "a predict input with a word on line 2"
    setup:
      - {neurohex: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
                    "{data}/TargetData_4000.txt", --save, M.json]}
      - {write: in.txt, text: "0.5\nfoot\n"}
    argv: [fm, predict, --model, M.json, --input, in.txt]
    exit: 2
    stderr: "in.txt:2: not a number: 'foot'"
  - id: fm-predict-out-unwritable
    about: "--out in a folder that does not exist"
    setup:
      - {neurohex: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
                    "{data}/TargetData_4000.txt", --save, M.json]}
    argv: [fm, predict, --model, M.json, --input, "{data}/InputData_4000.txt", --out,
           nodir/p.txt]
    exit: 2
    stderr: "nodir/p.txt"

  # ---- gait -------------------------------------------------------------------------------
  - id: gait-nothing
    about: gait without --gait or --mi
    argv: [gait]
    exit: 2
    stderr: "give --gait NAME"
  - id: gait-unknown
    about: a gait that does not exist
    argv: [gait, --gait, gallop]
    exit: 2
    stderr: "gallop"
  - id: gait-mi-range
    about: "--mi 0.9 (allowed: [0, 0.5])"
    argv: [gait, --mi, "0.9"]
    exit: 2
    stderr: "--mi"
  - id: gait-and-mi
    about: both --gait and --mi
    argv: [gait, --gait, wave, --mi, "0.1"]
    exit: 2
    stderr: "excludes"
  - id: gait-steps-zero
    about: "--steps 0 (at least 1)"
    argv: [gait, --gait, wave, --steps, "0"]
    exit: 2
    stderr: "--steps"
  - id: gait-config-scalar
    about: a config file that is one word, not a mapping
    setup:
      - {write: c.yaml, text: "hello\n"}
    argv: [gait, --gait, wave, --config, c.yaml]
    exit: 2
    stderr: "c.yaml: must be a mapping"
  - id: gait-config-unknown-key
    about: an agent.cpg section with an unknown key
    setup:
      - {write: c.yaml, text: "agent:\n  cpg:\n    rhythm: 3\n"}
    argv: [gait, --gait, wave, --config, c.yaml]
    exit: 2
    stderr: "unknown key 'rhythm'"
  - id: gait-config-old-layout
    about: "the old top-level 'cpg:' of gait --config (now agent.cpg of the run config)"
    setup:
      - {write: c.yaml, text: "cpg:\n  oscillator:\n    w_cross: 0.3\n"}
    argv: [gait, --gait, wave, --config, c.yaml]
    exit: 2
    stderr: "the run config now, whose CPG section is agent.cpg"
  - id: gait-config-misspelt-section
    about: "a misspelt section (agent.cgp) in gait --config"
    setup:
      - {write: c.yaml, text: "agent:\n  cgp:\n    oscillator: {}\n"}
    argv: [gait, --gait, wave, --config, c.yaml]
    exit: 2
    stderr: "unknown key 'cgp'"
  - id: gait-steps-huge
    about: "--steps above 1000000"
    argv: [gait, --gait, wave, --steps, "2000000"]
    exit: 2
    stderr: "--steps"
  - id: gait-too-few-steps
    about: "--steps too few to measure a period"
    argv: [gait, --mi, "0.12", --steps, "100"]
    exit: 2
    stderr: "too few steps to measure the gait"
  - id: gait-csv-unwritable
    about: "--csv in a folder that does not exist"
    argv: [gait, --gait, wave, --steps, "10", --csv, nodir/g.csv]
    exit: 2
    stderr: "nodir/g.csv: folder nodir does not exist"

  # ---- limits -----------------------------------------------------------------------------
  - id: limits-no-scenario
    about: limits without --scenario
    argv: [limits]
    exit: 2
    stderr: "--scenario is required"
  - id: limits-flat
    about: limits on a scenario without a size
    argv: [limits, --scenario, flat]
    exit: 2
    stderr: "--scenario flat: valid: gap, obstacle"
  - id: limits-unknown-ablation
    about: "--ablation that does not exist"
    argv: [limits, --scenario, gap, --ablation, legs]
    exit: 2
    stderr: "--ablation legs: unknown ablation"
  - id: limits-gap-depth-negative
    about: "--gap-depth outside (0, 20] m"
    argv: [limits, --scenario, gap, --gap-depth, "-0.1"]
    exit: 2
    stderr: "--gap-depth"
  - id: limits-seeds-zero
    about: "--seeds 0 (allowed: 1…1000)"
    argv: [limits, --scenario, gap, --seeds, "0"]
    exit: 2
    stderr: "--seeds"
  - id: limits-min-above-max
    about: "--min above --max"
    argv: [limits, --scenario, gap, --ablation, pure_cpg, --min, "0.3", --max, "0.1"]
    exit: 2
    stderr: "--min/--max/--resolution"
  - id: limits-no-weights
    about: the full system without --weights
    argv: [limits, --scenario, gap]
    exit: 2
    stderr: "neurohex train --out"
  - id: limits-weights-corrupt
    about: a weights file that is not JSON
    setup:
      - {write: W.json, text: "{ \"format\": \n"}
    argv: [limits, --scenario, obstacle, --weights, W.json]
    exit: 2
    stderr: "W.json: not valid JSON"

  # ---- reproduce --------------------------------------------------------------------------
  - id: reproduce-no-out
    about: reproduce without --out
    argv: [reproduce, --quick]
    exit: 2
    stderr: "--out is required"
  - id: reproduce-threads-zero
    about: "--threads 0 (allowed: 1…64)"
    argv: [reproduce, --quick, --out, rep, --threads, "0"]
    exit: 2
    stderr: "--threads"
  - id: reproduce-weights-missing
    about: "--weights names no file"
    argv: [reproduce, --quick, --out, rep, --weights, nope.json]
    exit: 2
    stderr: "--weights nope.json: not found"
  - id: reproduce-weights-corrupt
    about: a weights file cut off after 1000 bytes
    setup:
      - {weights: W.json}
      - {truncate: T.json, from: W.json, bytes: 1000}
    argv: [reproduce, --quick, --out, rep, --weights, T.json]
    exit: 2
    stderr: "T.json: not valid JSON"
  - id: reproduce-weights-log-corrupt
    about: valid weights next to a corrupt W.json.log.json
    setup:
      - {weights: W.json}
      - {write: W.json.log.json, text: "{\"nrmse\": [\n"}
    argv: [reproduce, --quick, --out, rep, --weights, W.json]
    exit: 2
    stderr: "W.json.log.json: not valid JSON"
  - id: reproduce-out-is-file
    about: "--out names a regular file"
    setup:
      - {write: rep, text: "a file\n"}
    argv: [reproduce, --quick, --out, rep]
    exit: 2
    stderr: "--out rep: cannot create"

  # ---- sweep ------------------------------------------------------------------------------
  - id: sweep-no-spec
    about: sweep without --spec
    argv: [sweep, --out, sw]
    exit: 2
    stderr: "--spec and --out are required"
  - id: sweep-spec-missing
    about: "--spec names no file"
    argv: [sweep, --spec, nope.yaml, --out, sw]
    exit: 2
    stderr: "nope.yaml: file not found"
  - id: sweep-spec-not-mapping
    about: a sweep file that is a list
    setup:
      - {write: s.yaml, text: "- gap\n- obstacle\n"}
    argv: [sweep, --spec, s.yaml, --out, sw]
    exit: 2
    stderr: "s.yaml: a sweep file must be a mapping"
  - id: sweep-spec-unknown-key
    about: a sweep file with an unknown key
    setup:
      - {write: s.yaml, text: "scenario: gap\nrepeats: 3\n"}
    argv: [sweep, --spec, s.yaml, --out, sw]
    exit: 2
    stderr: "s.yaml: unknown key 'repeats'; valid keys:"
  - id: sweep-spec-no-scenario
    about: a sweep file without a scenario
    setup:
      - {write: s.yaml, text: "seeds: [1, 2]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw]
    exit: 2
    stderr: "key 'scenario' is required"
  - id: sweep-spec-empty-range
    about: "a range from 0.2 to 0.1"
    setup:
      - {write: s.yaml,
         text: "scenario: gap\nparameters:\n  world.terrain.gap_width_m: {from: 0.2, to: 0.1, step: 0.01}\n"}
    argv: [sweep, --spec, s.yaml, --out, sw]
    exit: 2
    stderr: "is empty or invalid"
  - id: sweep-spec-list-as-key
    about: a parameter key that is a list
    setup:
      - {write: s.yaml, text: "scenario: gap\nparameters:\n  ? [a, b]\n  : [1]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw]
    exit: 2
    stderr: "a key must be plain text"
  - id: sweep-spec-config-missing
    about: a sweep file whose base config does not exist
    setup:
      - {write: s.yaml, text: "scenario: gap\nconfig: base.yaml\n"}
    argv: [sweep, --spec, s.yaml, --out, sw]
    exit: 2
    stderr: "key 'config' names"
  - id: sweep-spec-seed-overflow
    about: a seed range past the largest integer
    setup:
      - {write: s.yaml, text: "scenario: gap\nseeds: {from: 9223372036854775807, count: 2}\n"}
    argv: [sweep, --spec, s.yaml, --out, sw]
    exit: 2
    stderr: "key 'seeds' needs from"
  - id: sweep-spec-too-big
    about: a grid of more than 10^6 points
    setup:
      - {write: s.yaml,
         text: "scenario: gap\nparameters:\n  a.b: {from: 0, to: 999, step: 1}\n  c.d: {from: 0, to: 9999, step: 1}\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --list]
    exit: 2
    stderr: "more than the 1000000 allowed"
  - id: sweep-spec-unknown-parameter
    about: a parameter the run config does not have (the first run refuses it)
    setup:
      - {write: s.yaml,
         text: "scenario: flat\ngait: tripod\nsteps: 2\nargs: [--no-adaptation]\nparameters:\n  world.terrain.moon_dust: [1]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --jobs, "1"]
    exit: 2
    stderr: "unknown key 'moon_dust'"
  - id: sweep-shard-malformed
    about: "--shard 4/4 (K must be below N)"
    setup:
      - {write: s.yaml, text: "scenario: gap\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --shard, 4/4, --list]
    exit: 2
    stderr: "--shard 4/4: expected K/N"
  - id: sweep-jobs-zero
    about: "--jobs 0 (allowed: 1…256)"
    setup:
      - {write: s.yaml, text: "scenario: gap\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --jobs, "0"]
    exit: 2
    stderr: "--jobs"
  - id: sweep-out-under-a-file
    about: "sweep --out inside a regular file"
    setup:
      - {write: s.yaml, text: "scenario: flat\nsteps: 2\nargs: [--no-adaptation]\n"}
      - {write: file.txt, text: "x\n"}
    argv: [sweep, --spec, s.yaml, --out, file.txt/sw]
    exit: 2
    stderr: "--out file.txt/sw: cannot create the folder"
  - id: sweep-merge-missing-folder
    about: sweep merge of a folder that does not exist
    argv: [sweep, merge, nodir, --out, merged]
    exit: 2
    stderr: "nodir"
  - id: sweep-merge-not-a-sweep
    about: sweep merge of a folder without runs/
    setup:
      - {mkdir: empty}
    argv: [sweep, merge, empty, --out, merged]
    exit: 2
    stderr: "empty: not a sweep folder (no runs/ inside)"
  - id: sweep-merge-no-out
    about: sweep merge without --out
    setup:
      - {mkdir: sw/runs}
    argv: [sweep, merge, sw]
    exit: 2
    stderr: "--out is required"
  - id: sweep-merge-out-under-a-file
    about: "sweep merge --out inside a regular file"
    setup:
      - {mkdir: sw/runs}
      - {write: file.txt, text: "x\n"}
    argv: [sweep, merge, sw, --out, file.txt/merged]
    exit: 2
    stderr: "--out file.txt/merged: cannot create the folder"

  # ---- second hardening round: write targets that are not regular files ---------------------
  - id: gait-csv-fifo
    about: "gait --csv onto a FIFO (refused: an atomic writer would replace it with a file)"
    setup:
      - {fifo: out.csv}
    argv: [gait, --gait, wave, --steps, "20", --csv, out.csv]
    exit: 2
    stderr: "out.csv: exists and is a FIFO (named pipe)"
  - id: gait-csv-symlink-to-fifo
    about: "gait --csv onto a symbolic link to a FIFO"
    setup:
      - {fifo: pipe}
      - {symlink: out.csv, to: pipe}
    argv: [gait, --gait, wave, --steps, "20", --csv, out.csv]
    exit: 2
    stderr: "out.csv: exists and is a symbolic link to a FIFO"
  - id: gait-csv-symlink-to-device
    about: "gait --csv onto a symbolic link to a device (the link points at /dev/null, which is only read by lstat/stat)"
    setup:
      - {symlink: out.csv, to: /dev/null}
    argv: [gait, --gait, wave, --steps, "20", --csv, out.csv]
    exit: 2
    stderr: "out.csv: exists and is a symbolic link to a character device"
  - id: gait-csv-dangling-symlink
    about: "gait --csv onto a symbolic link to nothing"
    setup:
      - {symlink: out.csv, to: nowhere/x.csv}
    argv: [gait, --gait, wave, --steps, "20", --csv, out.csv]
    exit: 2
    stderr: "out.csv: exists and is a symbolic link to nothing"
  - id: train-out-fifo
    about: "train --out onto a FIFO"
    setup:
      - {fifo: W.json}
    argv: [train, --steps-per-gait, "1", --eval-steps, "1", --out, W.json]
    exit: 2
    stderr: "W.json: exists and is a FIFO"
  - id: train-sidecar-fifo
    about: "train --out W.json whose W.json.log.json is a FIFO (checked before training)"
    setup:
      - {fifo: W.json.log.json}
    argv: [train, --steps-per-gait, "1", --eval-steps, "1", --out, W.json]
    exit: 2
    stderr: "W.json.log.json: exists and is a FIFO"
  - id: train-weights-csv-symlink-to-fifo
    about: "train --out W.json whose W.json.weights.csv links to a FIFO"
    setup:
      - {fifo: pipe}
      - {symlink: W.json.weights.csv, to: pipe}
    argv: [train, --steps-per-gait, "1", --eval-steps, "1", --out, W.json]
    exit: 2
    stderr: "W.json.weights.csv: exists and is a symbolic link to a FIFO"
  - id: fm-eval-save-fifo
    about: "fm eval --save onto a FIFO"
    setup:
      - {fifo: M.json}
    argv: [fm, eval, --input, "{data}/InputData_4000.txt", --target, "{data}/TargetData_4000.txt",
           --save, M.json]
    exit: 2
    stderr: "M.json: exists and is a FIFO"
  - id: fm-predict-out-fifo
    about: "fm predict --out onto a FIFO"
    setup:
      - {neurohex: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
                    "{data}/TargetData_4000.txt", --save, M.json]}
      - {fifo: p.txt}
    argv: [fm, predict, --model, M.json, --input, "{data}/InputData_4000.txt", --out, p.txt]
    exit: 2
    stderr: "p.txt: exists and is a FIFO"
  - id: run-snapshot-fifo
    about: "run --snapshot onto a FIFO"
    setup:
      - {fifo: s.png}
    argv: [run, --no-adaptation, --steps, "2", --snapshot, "1:s.png", --out, out]
    exit: 2
    stderr: "s.png: exists and is a FIFO"
  - id: run-out-summary-fifo
    about: "run --out D whose D/summary.json is a FIFO"
    setup:
      - {mkdir: out}
      - {fifo: out/summary.json}
    argv: [run, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "out/summary.json: exists and is a FIFO"

  # ---- height-field limits ------------------------------------------------------------------
  - id: run-uneven-cell-1e-9
    about: "uneven_cell_m 1e-9 (rows × cols overflowed int: a segfault)"
    setup:
      - {write: c.yaml, text: "world:\n  terrain:\n    uneven_cell_m: 1e-9\n"}
    argv: [run, --scenario, uneven, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "uneven_cell_m = 1e-09 is outside the allowed range [0.001, 1]"
  - id: run-uneven-cell-1e-300
    about: "uneven_cell_m 1e-300 (lround overflowed to a 1 × 1 field, status ok)"
    setup:
      - {write: c.yaml, text: "world:\n  terrain:\n    uneven_cell_m: 1e-300\n"}
    argv: [run, --scenario, uneven, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "uneven_cell_m = 1e-300 is outside"
  - id: run-uneven-cells-too-many
    about: "uneven_cell_m 1.5e-3 on a 20 m patch: 667 × 13334 cells (MuJoCo ran out of memory, its handler asked for Enter)"
    setup:
      - {write: c.yaml, text: "world:\n  terrain:\n    uneven_length_m: 20\n    uneven_cell_m: 1.5e-3\n"}
    argv: [run, --scenario, uneven, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "cells); at most 1e+06 cells"
  - id: run-uneven-filter-too-long
    about: "uneven_smoothing_m 1 over 3 mm cells: a box filter of ~10^11 additions (ran for hours)"
    setup:
      - {write: c.yaml, text: "world:\n  terrain:\n    uneven_cell_m: 3e-3\n    uneven_smoothing_m: 1.0\n"}
    argv: [run, --scenario, uneven, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "uneven_smoothing_m = 1 over cells of 0.003 m"

  # ---- duplicate YAML keys ------------------------------------------------------------------
  - id: config-duplicate-key
    about: "a config with seed twice (the first won silently)"
    setup:
      - {write: c.yaml, text: "seed: 1\nseed: 2\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "c.yaml:2:1: duplicate key 'seed' (first at line 1)"
  - id: config-duplicate-section
    about: "a config with a second world: section (it was dropped whole)"
    setup:
      - {write: c.yaml, text: "world:\n  terrain:\n    gap_width_m: 0.2\nworld:\n  sensors:\n    noise_sigma: 0.1\n"}
    argv: [run, --scenario, gap, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "c.yaml:4:1: duplicate key 'world' (first at line 1)"
  - id: config-duplicate-nested-key
    about: "a duplicate key deep inside a section"
    setup:
      - {write: c.yaml, text: "world:\n  robot:\n    leg_kp_nm_per_rad: 20\n    leg_kp_nm_per_rad: 30\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "c.yaml:4:5: duplicate key 'leg_kp_nm_per_rad' (first at line 3)"
  - id: sweep-duplicate-parameter
    about: "a sweep spec naming a parameter twice (results.csv said 20, the run used 30)"
    setup:
      - {write: s.yaml, text: "scenario: flat\nsteps: 3\nargs: [--no-adaptation]\nparameters:\n  world.robot.leg_kp_nm_per_rad: [20]\n  world.robot.leg_kp_nm_per_rad: [30]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --jobs, "1"]
    exit: 2
    stderr: "s.yaml:6:3: duplicate key 'world.robot.leg_kp_nm_per_rad' (first at line 5)"
  - id: sweep-duplicate-top-key
    about: "a sweep spec with steps twice"
    setup:
      - {write: s.yaml, text: "scenario: flat\nsteps: 3\nsteps: 4\nargs: [--no-adaptation]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --list]
    exit: 2
    stderr: "s.yaml:3:1: duplicate key 'steps'"

  # ---- sweep parameters that the run's command line would override ---------------------------
  - id: sweep-parameter-steps
    about: "sweeping steps while the spec sets steps: (every run got --steps 3)"
    setup:
      - {write: s.yaml, text: "scenario: flat\nsteps: 3\nargs: [--no-adaptation]\nparameters:\n  steps: [2, 3]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --jobs, "1"]
    exit: 2
    stderr: "key 'parameters.steps': every run also gets --steps"
  - id: sweep-parameter-seed
    about: "sweeping seed as a parameter (every run got --seed from seeds:)"
    setup:
      - {write: s.yaml, text: "scenario: flat\nsteps: 3\nargs: [--no-adaptation]\nparameters:\n  seed: [5, 6]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --jobs, "1"]
    exit: 2
    stderr: "key 'parameters.seed': every run also gets --seed"
  - id: sweep-parameter-scenario
    about: "sweeping scenario as a parameter (every run got --scenario flat)"
    setup:
      - {write: s.yaml, text: "scenario: flat\nsteps: 3\nargs: [--no-adaptation]\nparameters:\n  scenario: [gap, obstacle]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --jobs, "1"]
    exit: 2
    stderr: "key 'parameters.scenario': every run also gets --scenario"
  - id: sweep-parameter-gait
    about: "sweeping gait while the spec sets gait:"
    setup:
      - {write: s.yaml, text: "scenario: flat\ngait: tripod\nsteps: 3\nargs: [--no-adaptation]\nparameters:\n  gait: [wave, caterpillar]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --jobs, "1"]
    exit: 2
    stderr: "key 'parameters.gait': every run also gets --gait"
  - id: sweep-parameter-set-by-args
    about: "sweeping gap width while args: holds --gap-width (both runs used 0.1)"
    setup:
      - {write: s.yaml, text: "scenario: gap\nsteps: 3\nargs: [--no-adaptation, --gap-width, \"0.1\"]\nparameters:\n  world.terrain.gap_width_m: [0.2, 0.3]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --jobs, "1"]
    exit: 2
    stderr: "key 'parameters.world.terrain.gap_width_m': every run also gets --gap-width (in `args:`)"
  - id: sweep-args-own-option
    about: "args: holding --seed, which the sweep passes itself"
    setup:
      - {write: s.yaml, text: "scenario: flat\nsteps: 3\nargs: [--no-adaptation, --seed, \"3\"]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --jobs, "1"]
    exit: 2
    stderr: "key 'args' holds --seed, which the sweep passes to every run itself"

  # ---- duplicate points, reused and obstructed sweep folders ---------------------------------
  - id: sweep-seeds-duplicate
    about: "seeds: [1, 1] (reported 2 ran, wrote one row)"
    setup:
      - {write: s.yaml, text: "scenario: flat\nsteps: 3\nargs: [--no-adaptation]\nseeds: [1, 1]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --jobs, "1"]
    exit: 2
    stderr: "key 'seeds': seed 1 appears twice"
  - id: sweep-values-duplicate
    about: "a parameter value listed twice"
    setup:
      - {write: s.yaml, text: "scenario: flat\nsteps: 3\nargs: [--no-adaptation]\nparameters:\n  world.robot.leg_kp_nm_per_rad: [20, 20]\n"}
    argv: [sweep, --spec, s.yaml, --out, sw, --list]
    exit: 2
    stderr: "value '20' appears twice"
  - id: sweep-out-other-spec
    about: "sweep --out reused with another spec (results.csv mixed both grids, index 0 twice)"
    setup:
      - {write: a.yaml, text: "scenario: flat\nsteps: 2\nargs: [--no-adaptation]\nparameters:\n  world.robot.leg_kp_nm_per_rad: [20]\n"}
      - {write: b.yaml, text: "scenario: flat\nsteps: 2\nargs: [--no-adaptation]\nparameters:\n  world.robot.leg_kp_nm_per_rad: [30]\n"}
      - {neurohex: [sweep, --spec, a.yaml, --out, sw, --jobs, "1"]}
    argv: [sweep, --spec, b.yaml, --out, sw, --jobs, "1"]
    exit: 2
    stderr: "--out sw: the folder holds the results of another sweep grid"
  - id: sweep-merge-different-grids
    about: "sweep merge of two folders of different sweeps"
    setup:
      - {write: a.yaml, text: "scenario: flat\nsteps: 2\nargs: [--no-adaptation]\nparameters:\n  world.robot.leg_kp_nm_per_rad: [20]\n"}
      - {write: b.yaml, text: "scenario: flat\nsteps: 2\nargs: [--no-adaptation]\nparameters:\n  world.robot.leg_kp_nm_per_rad: [30]\n"}
      - {neurohex: [sweep, --spec, a.yaml, --out, swa, --jobs, "1"]}
      - {neurohex: [sweep, --spec, b.yaml, --out, swb, --jobs, "1"]}
    argv: [sweep, merge, swa, swb, --out, merged]
    exit: 2
    stderr: "sweep merge: swa and swb hold different sweep grids"
  - id: sweep-runs-is-a-file
    about: "sweep --out S where S/runs is a file (raw filesystem text, exit 1)"
    setup:
      - {write: s.yaml, text: "scenario: flat\nsteps: 2\nargs: [--no-adaptation]\n"}
      - {write: S/runs, text: "x\n"}
    argv: [sweep, --spec, s.yaml, --out, S, --jobs, "1"]
    exit: 2
    stderr: "--out S: cannot create the folder S/runs"

  # ---- loaded networks outside their range ---------------------------------------------------
  - id: fm-predict-model-state-huge
    about: "a model whose reservoir state is 1e308 (a tanh state lies in [-1, 1]; predicted -nan, exit 0)"
    setup:
      - {neurohex: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
                    "{data}/TargetData_4000.txt", --save, M.json]}
      - {json_set: M2.json, from: M.json, pointer: /state/x/0, value: "1e308"}
    argv: [fm, predict, --model, M2.json, --input, "{data}/InputData_4000.txt", --out, p.txt]
    exit: 2
    stderr: "M2.json: state.x (a tanh state)[0]: 1e+308 is out of range"
  - id: run-weights-state-huge
    about: "weights whose leg R1 state is 1e308 (NaN errors in every row, status ok)"
    setup:
      - {weights: W.json}
      - {json_set: S.json, from: W.json, pointer: /legs/R1/state/x/0, value: "1e308"}
    argv: [run, --scenario, gap, --weights, S.json, --steps, "2", --out, out]
    exit: 2
    stderr: "legs.R1: state.x (a tanh state)[0]: 1e+308 is out of range"
  - id: run-weights-readout-huge
    about: "weights whose readout holds 1e308 (predictions of 1e306, silently)"
    setup:
      - {weights: W.json}
      - {json_set: S.json, from: W.json, pointer: /legs/R2/weights/readout/0/0, value: "1e308"}
    argv: [run, --scenario, gap, --weights, S.json, --steps, "2", --out, out]
    exit: 2
    stderr: "legs.R2: weights.readout: row 0[0]: 1e+308 is out of range"
  - id: fm-predict-model-unknown-key
    about: "a model with a key it does not have"
    setup:
      - {neurohex: [fm, eval, --input, "{data}/InputData_4000.txt", --target,
                    "{data}/TargetData_4000.txt", --save, M.json]}
      - {json_set: M2.json, from: M.json, pointer: /state/momentum, value: "1"}
    argv: [fm, predict, --model, M2.json, --input, "{data}/InputData_4000.txt"]
    exit: 2
    stderr: "M2.json: state: unknown key 'momentum'"
  - id: fm-predict-model-utf16
    about: "a model file in UTF-16 (nlohmann's message echoed the raw byte 0xff)"
    setup:
      - {write: M.json, hex: "fffe7b000a00"}
    argv: [fm, predict, --model, M.json, --input, "{data}/InputData_4000.txt"]
    exit: 2
    stderr: "last read: '\\xff'"
  - id: run-weights-utf16
    about: "a weights file in UTF-16"
    setup:
      - {write: W.json, hex: "fffe7b000a00"}
    argv: [run, --scenario, gap, --weights, W.json, --steps, "2", --out, out]
    exit: 2
    stderr: "last read: '\\xff'"

  # ---- weights: unknown keys, the recorded controller -----------------------------------------
  - id: run-weights-extra-leg
    about: "weights with a seventh leg R7"
    setup:
      - {weights: W.json}
      - {json_set: S.json, from: W.json, pointer: /legs/R7, value: "{}"}
    argv: [run, --scenario, gap, --weights, S.json, --steps, "2", --out, out]
    exit: 2
    stderr: "legs: unknown leg 'R7'"
  - id: run-weights-unknown-top-key
    about: "weights with an unknown top-level key"
    setup:
      - {weights: W.json}
      - {json_set: S.json, from: W.json, pointer: /extra, value: "1"}
    argv: [run, --scenario, gap, --weights, S.json, --steps, "2", --out, out]
    exit: 2
    stderr: "S.json: unknown key 'extra'"
  - id: run-weights-leg-unknown-key
    about: "weights whose leg L3 has an unknown key"
    setup:
      - {weights: W.json}
      - {json_set: S.json, from: W.json, pointer: /legs/L3/extra, value: "1"}
    argv: [run, --scenario, gap, --weights, S.json, --steps, "2", --out, out]
    exit: 2
    stderr: "legs.L3: model: unknown key 'extra'"
  - id: run-weights-controller-yaml-corrupt
    about: "weights whose recorded controller config is not YAML"
    setup:
      - {weights: W.json}
      - {json_set: S.json, from: W.json, pointer: /meta/controller_yaml, value: "\"cpg: [\""}
    argv: [run, --scenario, gap, --weights, S.json, --steps, "2", --out, out]
    exit: 2
    stderr: "S.json: meta.controller_yaml"
  - id: run-weights-controller-yaml-unknown-key
    about: "weights whose recorded controller config has a misspelt section"
    setup:
      - {weights: W.json}
      - {json_set: S.json, from: W.json, pointer: /meta/controller_yaml, value: "\"cgp: {}\""}
    argv: [run, --scenario, gap, --weights, S.json, --steps, "2", --out, out]
    exit: 2
    stderr: "unknown key 'cgp'"
  - id: run-weights-controller-yaml-out-of-range
    about: "weights whose recorded controller config is out of range"
    setup:
      - {weights: W.json}
      - {json_set: S.json, from: W.json, pointer: /meta/controller_yaml, value: "\"integrator:\\n  warmup_steps: -5\\n\""}
    argv: [run, --scenario, gap, --weights, S.json, --steps, "2", --out, out]
    exit: 2
    stderr: "S.json: meta.controller_yaml"
  - id: run-weights-network-size-mismatch
    about: "default weights (30 neurons) under a config that says 10 (config.yaml claimed the wrong size)"
    setup:
      - {weights: W.json}
      - {write: c.yaml, text: "agent:\n  forward_model:\n    esn:\n      reservoir:\n        size: 10\n"}
    argv: [run, --scenario, gap, --weights, W.json, --config, c.yaml, --steps, "2", --out, out]
    exit: 2
    stderr: "agent.forward_model.esn.reservoir.size: trained 30, this run 10"

  # ---- in-range values that MuJoCo's compiler refused with raw text about the generated MJCF ----
  - id: run-robot-segment-mass-tiny
    about: "segment_mass_kg 1e-9 (MuJoCo: body mass is too small … Object name = R2_tibia)"
    setup:
      - {write: c.yaml, text: "world:\n  robot:\n    segment_mass_kg: 1e-9\n"}
    argv: [run, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "segment_mass_kg = 1e-09 is outside the allowed range [0.001, 10]"
  - id: run-robot-segment-radius-tiny
    about: "segment_radius_m 1e-12"
    setup:
      - {write: c.yaml, text: "world:\n  robot:\n    segment_radius_m: 1e-12\n"}
    argv: [run, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "segment_radius_m = 1e-12 is outside the allowed range [0.001, 1]"
  - id: run-robot-torque-limit-tiny
    about: "leg_torque_limit_nm 1e-12"
    setup:
      - {write: c.yaml, text: "world:\n  robot:\n    leg_torque_limit_nm: 1e-12\n"}
    argv: [run, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "leg_torque_limit_nm = 1e-12 is outside the allowed range"
  - id: run-robot-range-empty
    about: "joint_limits.tc_deg [0, 1e-12]: a joint range of no width"
    setup:
      - {write: c.yaml, text: "world:\n  robot:\n    joint_limits: {tc_deg: [0, 1e-12]}\n"}
    argv: [run, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "robot.joint_limits: tc_deg[1] = 1e-12 is outside the allowed range [0.1, 90]"
  - id: run-robot-range-old-key
    about: "the joint-range keys of earlier versions (tc_range: {lo_deg, hi_deg}) name their replacement"
    setup:
      - {write: c.yaml, text: "world:\n  robot:\n    tc_range: {lo_deg: -60, hi_deg: 60}\n"}
    argv: [run, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "'tc_range' is a key of an earlier version; it was replaced by joint_limits.tc_deg"
  - id: run-controller-limits-beyond-joint
    about: "agent.cpg.joints.limits.fti_deg beyond a half turn"
    setup:
      - {write: c.yaml, text: "agent:\n  cpg:\n    joints:\n      limits: {fti_deg: [-200, -20]}\n"}
    argv: [run, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "joints.limits: fti_deg[0] = -200 is outside the allowed range [-180, 180]"
  - id: run-terrain-gap-floor-tiny
    about: "gap_floor_depth_m 1e-12 (a box of no height)"
    setup:
      - {write: c.yaml, text: "world:\n  terrain:\n    gap_floor_depth_m: 1e-12\n"}
    argv: [run, --scenario, gap, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "gap_floor_depth_m = 1e-12 is outside the allowed range [0.001, 20]"
  - id: run-terrain-stairs-rise-tiny
    about: "stairs_rise_m 1e-12"
    setup:
      - {write: c.yaml, text: "world:\n  terrain:\n    stairs_rise_m: 1e-12\n"}
    argv: [run, --scenario, stairs, --no-adaptation, --steps, "3", --config, c.yaml, --out, out]
    exit: 2
    stderr: "stairs_rise_m = 1e-12 is outside the allowed range [0.001, 0.3]"
  # ---- one vocabulary: ablations, config keys, run folders --------------------------------
  - id: run-ablation-unknown
    about: "--ablation with a name that does not exist"
    argv: [run, --scenario, gap, --ablation, reflex, --steps, "2", --out, out]
    exit: 2
    stderr: "--ablation reflex: unknown ablation; valid: full, pure_cpg, no_reflexes"
  - id: run-config-second-bj-rest-key
    about: "agent.gap.normal_command set apart from the one BJ rest key agent.cpg.joints.bj_normal"
    setup:
      - {write: c.yaml, text: "agent:\n  gap:\n    normal_command: 0.2\n"}
    argv: [run, --config, c.yaml, --ablation, pure_cpg, --steps, "2", --out, out]
    exit: 2
    stderr: "set it there and drop agent.gap.normal_command"
  - id: run-out-holds-another-run
    about: "--out a folder that holds another run's files"
    setup:
      - {neurohex: [run, --scenario, flat, --ablation, pure_cpg, --steps, "2", --out, out]}
    argv: [run, --scenario, flat, --ablation, template, --steps, "2", --out, out]
    exit: 2
    stderr: "holds another run"
  - id: limits-config-unknown-key
    about: "limits --config with a misspelt section"
    setup:
      - {write: c.yaml, text: "agent:\n  cgp: {}\n"}
    argv: [limits, --scenario, gap, --config, c.yaml]
    exit: 2
    stderr: "unknown key 'cgp'"
  - id: config-no-action
    about: "config without --defaults"
    argv: [config]
    exit: 2
    stderr: "give --defaults"
  # ---- courses (run --scenario course, neurohex course) -----------------------------------
  - id: run-course-without-scenario
    about: --course with another scenario
    argv: [run, --scenario, flat, --course, mixed, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "--course: run.world.terrain: course = 'mixed' is only used by --scenario course"
  - id: run-course-scenario-without-course
    about: --scenario course without --course
    argv: [run, --scenario, course, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "the course scenario needs a course: --course FILE.yaml or a preset (mixed, hills)"
  - id: course-unknown-preset
    about: a course name that is neither a preset nor a file
    argv: [run, --scenario, course, --course, moon, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "'moon' is neither a preset (mixed, hills) nor a .yaml file"
  - id: course-unknown-kind
    about: a section kind that does not exist
    setup:
      - {write: c.yaml, text: "sections:\n  - {kind: flat, length_m: 1}\n  - {kind: lava, length_m: 1}\n"}
    argv: [run, --scenario, course, --course, c.yaml, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "c.yaml:3: sections[1]: kind = 'lava' is not a section kind; valid: flat, uneven, gap, obstacle, stairs, slope"
  - id: course-missing-size
    about: a gap without its width
    setup:
      - {write: c.yaml, text: "sections:\n  - {kind: gap}\n"}
    argv: [run, --scenario, course, --course, c.yaml, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "c.yaml:2: sections[0]: a gap section needs 'width_m'"
  - id: course-non-positive-size
    about: an obstacle of height 0
    setup:
      - {write: c.yaml, text: "sections:\n  - {kind: obstacle, height_m: 0, depth_m: 0.3}\n"}
    argv: [run, --scenario, course, --course, c.yaml, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "height_m"
  - id: course-unknown-key
    about: a key a section kind does not have
    setup:
      - {write: c.yaml, text: "sections:\n  - {kind: flat, length_m: 1, relief_m: 0.1}\n"}
    argv: [run, --scenario, course, --course, c.yaml, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "unknown key 'relief_m' for a flat section; allowed: kind, length_m"
  - id: course-no-sections
    about: a course file with an empty section list
    setup:
      - {write: c.yaml, text: "sections: []\n"}
    argv: [run, --scenario, course, --course, c.yaml, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "'sections' must be a list of at least one section"
  - id: course-too-long
    about: a course longer than the 30 m maximum
    setup:
      - {write: c.yaml, text: "sections:\n  - {kind: flat, length_m: 9}\n  - {kind: flat, length_m: 9}\n  - {kind: flat, length_m: 9}\n  - {kind: flat, length_m: 9}\n"}
    argv: [run, --scenario, course, --course, c.yaml, --no-adaptation, --steps, "2", --out, out]
    exit: 2
    stderr: "total length (m) = 36 is outside the allowed range [0, 30]"
  - id: course-command-without-course
    about: neurohex course without --course
    argv: [course, --seed, "1"]
    exit: 2
    stderr: "--course is required"
  # ---- mjcf ---------------------------------------------------------------------------------
  - id: mjcf-no-out
    about: mjcf without the file to write
    argv: [mjcf, --scenario, gap]
    exit: 2
    stderr: "--out is required"
  - id: mjcf-unknown-scenario
    about: mjcf of a scenario that does not exist
    argv: [mjcf, --scenario, moon, --out, scene.xml]
    exit: 2
    stderr: "moon"
  - id: mjcf-bad-gap-width
    about: mjcf with a gap width out of range
    argv: [mjcf, --scenario, gap, --gap-width, "3", --out, scene.xml]
    exit: 2
    stderr: "gap_width_m"
  - id: mjcf-unwritable-out
    about: mjcf into a folder that does not exist
    argv: [mjcf, --scenario, flat, --out, missing/scene.xml]
    exit: 2
    stderr: "missing"
  # ---- claims (h-claims): the integrator's opt-in elevation_after_unload -------------------
  - id: config-unload-level-out-of-range
    about: the unload level of elevation_after_unload is a foot-signal value in [-1, 1]
    setup:
      - {write: c.yaml, text: "agent:\n  integrator: {elevation_after_unload: true, unload_level: 1.5}\n"}
    argv: [run, --no-adaptation, --steps, "2", --config, c.yaml, --out, out]
    exit: 2
    stderr: "agent.integrator: unload_level = 1.5 is outside the allowed range [-1, 1]"
  # ---- course helper: --gait auto and its selector ------------------------------------------
  - id: auto-weights-lack-a-gait
    about: "--gait auto with weights whose forward models lack a gait the selector walks"
    setup:
      - {weights: w.json}
      - {json_set: w2.json, from: w.json, pointer: /gaits, value: "[\"wave\", \"tetrapod\"]"}
    argv: [run, --scenario, course, --course, mixed, --gait, auto, --weights, w2.json, --steps, "2", --out, out]
    exit: 2
    stderr: "lack caterpillar, which --gait auto walks in its cruise mode; make weights that cover every gait with 'neurohex train --out w2.json'"
  - id: auto-selector-bad-threshold
    about: a selector threshold out of range in the run config
    setup:
      - {write: c.yaml, text: "gait_selector:\n  gap_pitch_deg: 120\n"}
    argv: [run, --scenario, course, --course, mixed, --gait, auto, --forward-model, template, --config, c.yaml, --steps, "2", --out, out]
    exit: 2
    stderr: "gait_selector: gap_pitch_deg = 120 is outside"
