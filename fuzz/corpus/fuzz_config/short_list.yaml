oscillator:
  initial_output: [0.1]
