psn:
  w_p: .nan
