blocks:
  ddr:
    static_mw: 100.0
    events:
      reads: lots
