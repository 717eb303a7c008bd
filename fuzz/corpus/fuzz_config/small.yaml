oscillator: {w_self: 1.5}
mi_slew_per_step: 0
