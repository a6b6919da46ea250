scenario: /proc/self/cwd/scenarios/default.yaml
grid: {fast.threshold: [20]}
objectives: [{a: 1}]
