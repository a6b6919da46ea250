scenario: /proc/self/cwd/scenarios/default.yaml
random: {samples: 4, ranges: {fast.threshold: [1, 1e300]}}
