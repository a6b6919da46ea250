scenario: /proc/self/cwd/scenarios/default.yaml
set: {camera.fps: 60}
random: {samples: 3, seed: 1, ranges: {ddr.t_cl_ns: [10, 200], fast.threshold: [5, 40]}}
