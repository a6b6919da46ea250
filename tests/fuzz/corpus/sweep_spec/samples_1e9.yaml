scenario: /proc/self/cwd/scenarios/default.yaml
random: {samples: 1000000000, ranges: {clock.hz: [100e6, 200e6]}}
