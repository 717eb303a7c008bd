bogus: 1
