scenario: /proc/self/cwd/scenarios/default.yaml
fit:
  clock.hz: {min: 100e6, max: 300e6}
  clock.hz: {min: 100e6, max: 300e6}
measurements:
  - name: a
    latency_ms: 10
    check: {energy_per_frame_mj: 68}
  - name: b
    set: {orientation.word_length: 8}
    resources.blocks.orientation.aluts: 848
