# The paper's design (Fang et al. 2017, section III) as far as the paper and public designs fix it,
# on 8 real VGA frames. Its measured latency is 14.8 ms (67 FPS); this structure gives about
# 10.4 ms (96 FPS), 30 % short of it: the paper does not describe structure enough to explain
# the rest, and nothing here is calibrated to close the gap (docs/timing.md has the budget).
# The results go to the L2 as the paper's; the frame comes from DDR: streaming it from the
# camera (input.path=camera_stream) would count the sensor's readout, 30.5 ms at 30 Hz, which
# the paper's 14.8 ms cannot contain (docs/timing.md: 33.3 ms at 30 Hz, 16.8 ms at 60 Hz).
name: fang2017
description: the paper's accelerator, structure from the paper and Vitis Vision, no calibrated value
frames:
  folder: frames/tum_fr3_office          # the paper's test images are not public; TUM fr3 office, 640x480
  count: 8
parameters:
  clock.hz: 203e6                        # paper, section IV.B: 203 MHz on Stratix V
  pyramid.levels: 2                      # paper, section III.B: 2 levels, 640x480 and 533x400
  pyramid.scale: 1.2                     # paper, section III.B: scale factor 1.2
  orientation.word_length: 8             # paper, section IV.A: N = 8
  descriptor.pattern_region: disc        # paper, section III.B: LB3 stores 31 lines, RB3 31x31 bytes
  descriptor.engines: 1                  # paper, section III.B: one descriptor computing module
  descriptor.tests_per_cycle: 1          # paper silent; a serial unit, one BRIEF test per clock (the simplest)
  pipeline.pixels_per_clock: 1           # Vitis Vision FAST / GaussianBlur / resize at XF_NPPC1: 1 pixel per clock
  ram.port_bytes: 1                      # Vitis Vision XF_NPPC1 XF_8UC1: one 8-bit pixel per memory port per clock
  ram1.ports: 2                          # Stratix V M20K in true dual-port mode (Intel Stratix V handbook)
  fast.threshold: 20                     # paper silent; OpenCV's and ORB-SLAM2's default
  output.path: l2                        # paper, section III.A: results in the Output Buffer are finally sent to L2 cache
  input.path: ddr                        # paper, section III.A streams the camera into the Input Buffer, but its 14.8 ms cannot hold a 30 Hz readout
# The orientation unit stays orientation.rtl_style = pipelined, the one structure the paper's
# text names (two multipliers, two dividers, a square root). Its Table I at the paper's N = 8
# points to a shared-step unit instead (folded: 943 ALUTs against 848, where pipelined has
# 2 579), its registers to neither (576: folded 194, pipelined 2 852). With
# --set orientation.rtl_style=folded the design totals 39 133 ALUTs (paper 25 648: +53 %, was
# +59 %) and 20 341 registers (21 791: -7 %, was +6 %), at the same 10.42 ms (README, Table I).
# The moments unit stays moments.cycles_per_feature = 1: the paper says only that feature
# detection "computes the moments of a patch" on RB1. Its Yosys table puts the unfolded unit
# (the whole 749-pixel disc a clock) at 22 914 ALUTs, 89 % of the paper's whole design (25 648),
# so the paper's totals point to a folded one. C = 16 (two of the disc's 31 lines a clock,
# 7 914 ALUTs, 104 registers) is the most folded unit synthesized, and it costs no latency: it
# takes a corner every 16 clocks and the densest row of these frames has 20 corners, 320 clocks
# of the 539-646 a row streams (one pixel a clock).
# Re-derived with both (--set orientation.rtl_style=folded --set moments.cycles_per_feature=16):
# 24 133 ALUTs (paper 25 648: -6 %), 19 607 registers (21 791: -10 %), 672 KB of block RAM in
# 339 M20K blocks, 868 KB of capacity (1.18 MB: -43 % and -26 %), 5 DSPs (8), at 10.42 ms.
# Unexplained: 1.18 MB. The paper names RAM1 (each level's image, 520 400 bytes), RAM2, RAM3,
# LB1-LB3, the Input and Output Buffers and the Instruction Memory, and gives no size but RAM1's
# and the line buffers'. Its "575K bytes ... saved" by the synchronized buffers is 2 x (640 x 480
# - 31 x 640) = 574 720 bytes to 0.05 %: two whole VGA images less two LB3s, where orbvp's
# descriptor.buffering = whole_image holds one (287 360 bytes more). If the paper's design keeps
# two copies of each image in the same way (a frame written while the last is read), a second
# RAM1 makes 1 191 968 bytes, the paper's 1.18 MB within 1 %; the paper does not say so. DSPs:
# orbvp's 5 are the orientation unit's two squares and the resize's three interpolation products.
# Table I gives the orientation unit 3 where its two squares take 2, and the paper's other 5 are
# 2 more than the resize's 3, in no block whose multipliers the paper names (the Gaussian's taps
# are constants: shift-adds here). Unexplained: those 3 DSPs.
