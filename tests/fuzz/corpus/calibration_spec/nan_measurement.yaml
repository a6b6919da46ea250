scenario: /proc/self/cwd/scenarios/default.yaml
fit:
  cpu.ipc: {min: 0.02, max: 4}
measurements:
  - name: a
    latency_ms: .nan
