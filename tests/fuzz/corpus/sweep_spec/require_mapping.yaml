scenario: /proc/self/cwd/scenarios/default.yaml
find: {parameter: clock.hz, min: 50e6, max: 400e6, tolerance: 1e6, require: {a: 1}}
