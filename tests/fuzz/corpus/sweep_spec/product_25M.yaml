scenario: /proc/self/cwd/scenarios/default.yaml
grid:
  fast.threshold: {from: 1, to: 160, step: 1}
  features.max_per_level: {from: 1, to: 160, step: 1}
random: {samples: 1000, ranges: {clock.hz: [100e6, 200e6]}}
