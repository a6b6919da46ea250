# A minimal single-level design: the smallest accelerator that still extracts ORB's steered
# features from a VGA frame: one pyramid level, one serial descriptor engine, the units folded
# as far as they go without costing the frame time, small buffers, and a driver on the ARM that
# programs and starts the level itself (as simple designs are driven) instead of a command list
# run by the Control Unit. On 8 real VGA frames, beside the paper's (fang2017.yaml); the README's
# architecture table compares them (docs/architecture.md).
name: minimal
description: one level, one serial descriptor engine, folded units, small buffers, per-level driver
frames:
  folder: frames/tum_fr3_office          # the bundled TUM fr3 office frames, 640x480, as fang2017's
  count: 8
parameters:
  clock.hz: 203e6                        # paper, section IV.B: 203 MHz on Stratix V (the same fabric as fang2017)
  pyramid.levels: 1                      # the family's definition (assumption: a front end at one scale, as simple FAST + BRIEF designs): no RESIZE, RAM1 holds one image
  frame.max_width: 640                   # TUM fr3's 640x480, the paper's VGA: RAM1 and the line buffers no larger
  frame.max_height: 480                  # TUM fr3's 640x480, the paper's VGA
  fast.threshold: 20                     # paper silent; OpenCV's and ORB-SLAM2's default, as fang2017
  orientation.word_length: 8             # paper, section IV.A: N = 8
  orientation.rtl_style: iterative       # Table I (README): the smallest style, 624 ALUTs / 191 registers at N = 8; a feature every 58-71 clocks, well inside the serial descriptor's 256 + 2
  moments.cycles_per_feature: 16         # Yosys (rtl/synth_results_moments.csv): the most folded moments unit synthesized (7 914 ALUTs, 104 registers); a corner every 16 clocks: the densest row of these frames (20 corners) takes 320 of the 646 clocks it streams
  descriptor.engines: 1                  # paper, section III.B: one descriptor computing module
  descriptor.tests_per_cycle: 1          # paper silent; a serial unit, one BRIEF test a clock (the smallest), as fang2017
  descriptor.pattern_region: disc        # paper, section III.B: LB3 stores 31 lines, RB3 31x31 bytes (the square region's rotated reach needs 43)
  descriptor.buffering: synchronized     # paper, section III.B: LB2/LB3 held while the descriptor works, no frame-sized smoothed image
  pipeline.pixels_per_clock: 1           # Vitis Vision FAST / GaussianBlur at XF_NPPC1: 1 pixel per clock
  ram.port_bytes: 1                      # Vitis Vision XF_NPPC1 XF_8UC1: one 8-bit pixel per memory port per clock
  ram1.ports: 2                          # Stratix V M20K in true dual-port mode (Intel Stratix V handbook): a single-port RAM saves no block
  features.max_per_level: 2048           # RAM3's capacity: assumption: 1.7x the 1 236 features of the densest of these 8 frames (frames[].features_per_level), so none is dropped
  output.buffer_records: 16              # assumption: 16 records (768 bytes, inside one M20K's 2 560) before the DMA drains them, a quarter of the default 64; no slower here (5.842 ms, 64: 5.851)
  output.path: ddr                       # assumption: the records over the bus to DDR, no cache-coherent port (the paper's L2 path needs the ACP)
  input.path: ddr                        # the frame from DDR, as fang2017 argues for the paper (a camera stream would count the sensor's readout)
  driver.mode: per_level                 # assumption: as simple designs are driven, the ARM programs the level, starts it and waits for its interrupt
