parameters:
  fast.threshold: 30
  fast.threshold: 40
