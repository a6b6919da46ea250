scenario: /proc/self/cwd/scenarios/default.yaml
grid:
  clock.hz: [100e6, 5e12]
