parameters:
  fast.threshold: 30
  clock.hz: 150e6
  power.technology: tech/stratix_v.yaml
