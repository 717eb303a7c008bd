scenario: flat
