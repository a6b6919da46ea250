scenario: /proc/self/cwd/scenarios/default.yaml
grid:
  clock.hz: [100e6, 203e6]
  fast.threshold: {from: 10, to: 30, step: 10}
objectives: [latency_ms, energy_per_frame_mj]
