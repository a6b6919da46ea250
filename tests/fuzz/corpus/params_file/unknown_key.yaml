parameters:
  fast.thresold: 30
extra: 1
