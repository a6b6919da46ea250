# Measurements the platform itself produced at pipeline.pixels_per_clock = 0.4 and
# descriptor.latency_cycles = 20 (one frame, thresholds 10 and 40): the fit must recover them.
scenario: one_frame.yaml
fit:
  pipeline.pixels_per_clock: {min: 0.1, max: 2, start: 1}
  descriptor.latency_cycles: {min: 0, max: 100, start: 6}
measurements:
  - name: t10
    set: {fast.threshold: 10}
    latency_ms: 10.287218358
  - name: t40
    set: {fast.threshold: 40}
    latency_ms: 9.651887508
