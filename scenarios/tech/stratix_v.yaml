# Technology file: Altera Stratix V (28 nm), the paper's device, with the DDR3 memory, the board
# I/O and the two processor cores of the paper's Table II. Technology coefficients only: what a
# block contains and what its events switch is declared by the block (modules/<block>/*_cost.*).
# Each value gives its source or is marked an assumption with its reasoning and its plausible
# range (the assumption's own span, else half to twice the value, narrower where the reasoning
# bounds it). Intel publishes no
# per-resource Stratix V power table (its coefficients live inside the Early Power Estimator
# spreadsheet); the energies are derived from the EPE scenarios Intel publishes for Stratix 10
# ("Designing for Stratix 10 Devices with Power in Mind", Intel doc 683058, section 1.2), scaled
# by an assumed 1.5 for 28 nm planar against 14 nm FinFET. Treat them as EPE "Advance" figures.
technology: "Stratix V 5SGXA7 (28 nm) + DDR3, Stratix 10 EPE scenarios x1.5"
device:
  max_clock_hz: {value: 600e6, source: "Stratix V Device Handbook vol. 1 (Intel 683665), Embedded Memory Features: M20K and MLAB maximum operating frequency 600 MHz; the design's block RAM cannot be clocked faster"}
  static_w: {value: 1.5, range: {low: 1, high: 2}, assumption: "core static power of a mid-size 28 nm Stratix V (5SGXA7, 622K LEs) at T_J 85 C, typical silicon: of the order of 1-2 W in the EPE; the whole die leaks whatever the design uses"}
  aluts: {value: 469440, source: "Stratix V GX A7 product table: 234,720 ALMs, two ALUTs each (Stratix V Device Overview, Intel 683258; recalled, check against the current table)"}
  m20k_blocks: {value: 2560, source: "Stratix V GX A7 product table: 2,560 M20K blocks (Stratix V Device Overview, Intel 683258; recalled)"}
  dsps: {value: 256, source: "Stratix V GX A7 product table: 256 variable-precision DSP blocks (Stratix V Device Overview, Intel 683258; recalled)"}
area:
  m20k_in_aluts: {value: 20, range: {low: 10, high: 40}, assumption: "an M20K block sits in a column one LAB (10 ALMs = 20 ALUTs) tall; used only to share static power out by area"}
  dsp_in_aluts: {value: 60, range: {low: 30, high: 120}, assumption: "a variable-precision DSP block spans about three LAB rows; used only to share static power out by area"}
logic:
  aluts_per_adder_bit: {value: 1, source: "Stratix V ALM in arithmetic mode: two dedicated full adders per ALM, i.e. one adder (or comparator) bit per ALUT (Stratix V Device Handbook vol. 1, Adaptive Logic Module)"}
  mux_inputs_per_alut: {value: 4, source: "a 6-input LUT holds a 4:1 multiplexer (4 data + 2 select inputs)"}
  toggle_rate: {value: 0.125, source: "Intel EPE user guide: default toggle rate 12.5 %, the toggle rate of a 16-bit counter"}
  alut_toggle_pj: {value: 0.86, range: {low: 0.43, high: 1.72}, assumption: "Intel 683058 Table 1: 800K half-ALMs at 312 MHz take 18 W, 0.072 pJ per half-ALM per cycle at 12.5 % toggle, i.e. 0.58 pJ per output toggle incl. routing; x1.5 for 28 nm"}
  register_toggle_pj: {value: 0.2, range: {low: 0.1, high: 0.4}, assumption: "a register's data toggle is about a third of an ALUT's (no LUT, short local routing)"}
dsp:
  max_width: {value: 27, source: "Stratix V variable-precision DSP block: one 27x27 multiplier per block (Stratix V Device Handbook vol. 1, Variable Precision DSP Blocks); wider products take partial products"}
  multiply_pj: {value: 6.5, range: {low: 3.25, high: 13}, assumption: "Intel 683058 Table 3: 2300 DSP blocks at 500 MHz, 15 % toggle, 3 register stages take 5 W = 4.3 pJ per block per cycle; x1.5 for 28 nm"}
m20k:
  bits: {value: 20480, source: "Stratix V Device Handbook vol. 1 (Intel 683665), Embedded Memory Features: 20,480 bits per M20K block including parity"}
  widths: {value: [40, 20, 10, 5, 2, 1], source: "M20K width/depth modes 512x40, 1Kx20, 2Kx10, 4Kx5, 8Kx2, 16Kx1 (Stratix V / Arria V Device Handbook, Embedded Memory Configurations)"}
  depths: {value: [512, 1024, 2048, 4096, 8192, 16384], source: "the depths of the same modes, in order"}
  access_pj: {value: 2.4, range: {low: 1.2, high: 4.8}, assumption: "Intel 683058 Table 2: 4600 M20K, single port, 500 MHz, 70 % enable, 40 % toggle, 5 bits wide take 3.7 W = 2.3 pJ per enabled cycle; x1.5 = 3.4 pJ at 5 bits, split as 2.4 pJ per block access + 0.2 pJ per bit"}
  bit_pj: {value: 0.2, range: {low: 0.1, high: 0.4}, assumption: "the per-bit part of the split above (data lines and output registers)"}
clock:
  register_pj: {value: 0.025, range: {low: 0.0125, high: 0.05}, assumption: "clock-tree energy per register per cycle: an EPE clock network of ~20K registers at 200 MHz is ~0.1 W"}
  m20k_pj: {value: 0.5, range: {low: 0.25, high: 1}, assumption: "clock load of an M20K block per cycle, a fifth of its access energy"}
  dsp_pj: {value: 1.0, range: {low: 0.5, high: 2}, assumption: "clock load of a DSP block with its pipeline registers per cycle, a sixth of its multiply energy"}
io:
  pj_per_byte: {value: 40, range: {low: 20, high: 80}, assumption: "FPGA-side SSTL-15 DDR3 I/O with on-die termination: ~5 pJ per bit transferred"}
ddr:
  pj_per_byte: {value: 100, range: {low: 50, high: 200}, assumption: "DDR3 device read/write energy (IDD4R/IDD4W above standby, Micron TN-41-01 method): ~12 pJ per bit"}
  pj_per_transaction: {value: 2000, range: {low: 1000, high: 4000}, assumption: "one row activate + precharge of a 64-bit DDR3 rank: ~2 nJ (Micron TN-41-01 method, IDD0)"}
  background_w: {value: 0.35, range: {low: 0.2, high: 0.5}, assumption: "DDR3 standby + refresh of one 64-bit rank (~0.2 W) and the FPGA's memory PHY and PLL (~0.15 W), whenever the system runs"}
l2:
  pj_per_byte: {value: 5, range: {low: 2.5, high: 10}, assumption: "the ARM's 512 KB L2 SRAM (28 nm, as the Zynq-7000): a CACTI-class ~0.15 nJ per 32-byte line read or write, ~5 pJ per byte; written by the ACP with output.path=l2, read by the core on a hit"}
cpu:
  krait:
    active_w: {value: 1.0, range: {low: 0.7, high: 1.5}, assumption: "one Krait 400 core busy at 2.26 GHz with its L2 share: ~1 W (public per-core measurements of Snapdragon 800 are 0.75-1.2 W)"}
    idle_w: {value: 0.08, range: {low: 0.04, high: 0.16}, assumption: "a Krait core in WFI with its rail on and the L2 retained"}
    nominal_hz: {value: 2.26e9, source: "the paper's Table II: ARM Krait at 2.26 GHz"}
  core_i5:
    active_w: {value: 20, range: {low: 15, high: 30}, assumption: "package power of a 2.9 GHz quad-core Core i5 (65-95 W TDP) running one busy thread: ~20 W"}
    idle_w: {value: 4, range: {low: 2, high: 8}, assumption: "the same package idle in package C-states with the uncore awake"}
    nominal_hz: {value: 2.9e9, source: "the paper's Table II: Intel Core i5 at 2.9 GHz"}
