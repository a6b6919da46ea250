scenario: /proc/self/cwd/scenarios/default.yaml
scenario: /proc/self/cwd/scenarios/default.yaml
grid:
  fast.threshold: [20]
