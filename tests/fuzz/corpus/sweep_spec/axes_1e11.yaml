scenario: /proc/self/cwd/scenarios/default.yaml
grid:
  features.max_per_level: {from: 1, to: 100000, step: 1}
  camera.vblank_lines: {from: 0, to: 9999, step: 1}
  fast.threshold: {from: 0, to: 255, step: 1}
