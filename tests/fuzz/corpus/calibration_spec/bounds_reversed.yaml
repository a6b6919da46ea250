scenario: /proc/self/cwd/scenarios/default.yaml
fit:
  pipeline.pixels_per_clock: {min: 2, max: 0.1}
measurements:
  - name: a
    latency_ms: 10
    check: {energy_per_frame_mj: 68}
  - name: b
    set: {orientation.word_length: 8}
    resources.blocks.orientation.aluts: 848
