# Test technology file for tests/tlm/test_energy_model.cpp. Numbers are round on purpose so
# the test can assert exact energies; they are not a real process.
technology: "orbvp test technology (not a real process)"
blocks:
  ddr:
    static_mw: 100.0
    events:
      reads: 1000.0
      writes: 1200.0
      read_bytes: 10.0
      write_bytes: 12.5
      transactions: 0.0
  bus:
    static_mw: 2.5
    events:
      beats: 4.0
      transactions: 1.0
    resources:
      aluts: 1200          # read by the resource model, ignored by EnergyTable
resources_note: "top-level keys other than blocks belong to other readers"
