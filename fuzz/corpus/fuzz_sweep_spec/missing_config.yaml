scenario: uneven
config: missing.yaml
