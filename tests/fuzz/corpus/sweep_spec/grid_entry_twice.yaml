scenario: /proc/self/cwd/scenarios/default.yaml
grid:
  fast.threshold: [20]
  fast.threshold: [30]
