# Technology file: Altera Stratix V (28 nm), the paper's device. Energy per event (pJ) and static
# power (mW) per block, and the resource cost coefficients. No public per-resource Stratix V
# table exists (shared notes, power-modeling section 4): the figures are derived from Intel's
# Stratix 10 EPE scenarios (0.072 uW/MHz per half-ALM, 1.6 uW/MHz per M20K, 4.3 uW/MHz per
# DSP) scaled by 1.5 for 28 nm vs 14 nm, times the logic an event toggles. Each line says
# which logic. Treat them as early estimates (EPE "Advance" status), not measurements.
technology: "Stratix V 5SGXA7, 28 nm, derived from Stratix 10 EPE scenarios x1.5 (assumption)"
blocks:
  dma:
    static_mw: 0
    events: {bursts: 60.0, bytes_in: 0.5, bytes_out: 0.5}   # AXI master FSM + 64-bit datapath toggles
  resize:
    static_mw: 0
    events: {pixels_out: 6.0, lines_read: 20.0}            # 2 DSP multiplies + ~300 ALUTs per pixel
  feature_detection:
    static_mw: 0
    events:
      pixels: 4.5            # 16 comparators x 2 polarities, quick-reject logic (~400 ALUT toggles)
      segment_tests: 3.0     # contiguity and score tree (~250 ALUTs)
      corners: 2.0           # NMS comparators
      features: 15.0         # RAM3 write + control
      features_dropped: 1.0
      moment_macs: 0.11      # one adder-tree input (13 bits) per disc pixel
      lb1_shifts: 120.0      # one 640-byte line through M20K (write + read ports)
  orientation:
    static_mw: 0
    events: {features: 20.0, multiplies: 8.0, divides: 25.0, square_roots: 25.0}
  gaussian:
    static_mw: 0
    events: {pixels: 5.0, lb2_shifts: 120.0}              # 14 constant-coefficient adders per pixel
  descriptor:
    static_mw: 0
    events: {features: 40.0, bit_tests: 1.2, point_rotations: 3.0, lb3_shifts: 120.0}
  ram:                                                   # any on-chip RAM (M20K): per access and per byte
    static_mw: 0
    events: {reads: 4.0, writes: 5.0, read_bytes: 0.6, write_bytes: 0.7}
  axi:
    static_mw: 0
    events: {beats: 12.0, transactions: 30.0}
  ddr:                                                   # DDR3 device + PHY: ~70 pJ/byte of I/O energy
    static_mw: 0
    events: {reads: 300.0, writes: 300.0, read_bytes: 70.0, write_bytes: 70.0, transactions: 0.0}
  device:
    # Static power while the accelerator processes a frame: FPGA core static at T_J 85 C for a
    # 5SGXA7-class device (~1.9 W), the DDR3 interface and board I/O (~1.6 W), and the clock
    # tree at 203 MHz (~0.3 W). These dominate, as the paper's 4.6 W (68 mJ / 14.8 ms) implies.
    static_mw: 3800.0
    events: {}
clocked:
  # Energy of a block's logic per cycle it is busy, on top of its events: the clock tree and the
  # toggling of its ALUTs and registers. Stratix 10 EPE: 0.072 uW/MHz = 0.072 pJ per cycle per
  # half-ALM at the default 12.5 % toggle, x1.5 for 28 nm; registers' clock load ~0.03 pJ/cycle.
  # An idle block is assumed clock-gated (no cost).
  alut_pj_per_cycle: 0.108
  register_pj_per_cycle: 0.03
resources:
  # Resource coefficients (ALUTs, registers, DSPs) of each block, functions of the parameters
  # in platform/resource_model.cpp. The orientation unit's N^2 terms are fitted to the paper's
  # Table I (21 bits: 2416 ALUTs / 3114 registers; 8 bits: 848 / 576).
  orientation_aluts_base: 582
  orientation_aluts_per_n2: 4.16
  orientation_registers_base: 145
  orientation_registers_per_n2: 6.73
  orientation_dsps: 3                 # 2 multipliers + the square root's multiplier (Table I)
  fast_aluts: 2400                    # 32 comparators, quick reject, 9-arc score tree, NMS
  fast_registers: 600
  moments_aluts_per_disc_pixel: 9     # weighted adder tree over the 721-pixel disc
  moments_registers: 1200
  resize_aluts: 700
  resize_registers: 500
  resize_dsps: 2                      # horizontal and vertical interpolation multipliers
  gaussian_aluts_per_tap: 40          # constant multipliers as adders, 14 taps
  gaussian_registers: 600
  descriptor_aluts_per_test_port: 1200  # a 961:1 byte mux per RB3 read port
  descriptor_registers: 900
  descriptor_dsps: 3                  # pattern rotation multipliers
  control_aluts: 1500                 # Control Unit, register bank, command decoder
  control_registers: 1800
  dma_aluts: 1200
  dma_registers: 1400
