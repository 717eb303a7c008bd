scenario: flat
seeds: {from: 1, count: 10}
