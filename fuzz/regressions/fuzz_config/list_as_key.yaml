oscillator:
  ? [w_self]
  : 1
