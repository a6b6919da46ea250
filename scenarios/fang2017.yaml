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
# --set orientation.rtl_style=folded the design totals 31 993 ALUTs (paper 25 648: +25 %, was
# +31 %) and 20 353 registers (21 791: -7 %, was +6 %), at the same 10.42 ms (README, Table I).
