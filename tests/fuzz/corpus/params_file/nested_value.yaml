parameters:
  fast.threshold: [1, 2]
