blocks:
  ddr:
    static_mw: 1.0
    stattic_mw: 2.0
