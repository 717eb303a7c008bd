base: &b {w_self: 1.2}
oscillator: *b
