scenario: flat
seeds: {from: 9223372036854775807, count: 2}
