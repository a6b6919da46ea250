# A streamed design of the family published since the paper: no frame store on chip, each
# pyramid level streams from DDR through FAST, the Gaussian and the resize at once and the
# resized level goes back to DDR as the next level's stream; a decoupled descriptor engine that
# takes each feature from a queue while the stream moves on; steering by rotating the bits of a
# rotationally symmetric pattern (RS-BRIEF: eSLAM, Liu et al. 2019, arXiv:1906.05096, which
# "reformed [the pattern] as a rotational symmetric manner"). Everything else is fang2017's, so
# the two scenarios differ in structure alone at the same frames, clock and memory widths
# (docs/architecture.md, "Architecture families").
# features.selection stays raster: top_n and grid select once the level's detection is done,
# which needs descriptor.buffering = whole_image (the decoupled queue describes each feature as
# its row passes, before the level's last corner is known), and the platform refuses them with
# the decoupled engine. --set descriptor.buffering=whole_image --set features.selection=top_n
# runs the selecting variant (500 features a level, 10.4 ms: the descriptors then wait for the
# whole level).
name: streamed
description: levels streamed through DDR, decoupled descriptor, RS-BRIEF; fang2017's clock and widths
frames:
  folder: frames/tum_fr3_office          # fang2017's frames: TUM fr3 office, 640x480
  count: 8
parameters:
  clock.hz: 203e6                        # assumption: fang2017's (paper, section IV.B) on the same Stratix V, to compare structure alone
  pyramid.levels: 2                      # assumption: fang2017's 2 levels (paper, section III.B)
  pyramid.scale: 1.2                     # assumption: fang2017's (paper, section III.B); ORB-SLAM's scale too
  orientation.word_length: 8             # assumption: fang2017's N = 8 (paper, section IV.A)
  pipeline.pixels_per_clock: 1           # Vitis Vision FAST / GaussianBlur / resize at XF_NPPC1: 1 pixel per clock, as fang2017
  ram.port_bytes: 1                      # Vitis Vision XF_NPPC1 XF_8UC1: one 8-bit pixel per memory port per clock, as fang2017
  fast.threshold: 20                     # assumption: OpenCV's and ORB-SLAM2's default, as fang2017
  input.path: ddr_stream                 # assumption: the family's structure, each level's lines from DDR through a line FIFO, no RAM1
  schedule.levels: streamed              # assumption: the family's structure, the resize writing each level back to DDR through the DMA
  stream.buffer_lines: 8                 # assumption: twice the 4 lines the stream's order needs (detection at y, the Gaussian at y + 3)
  stream.writeback_lines: 2              # assumption: ping-pong, as the DDR path's Input Buffer
  descriptor.buffering: decoupled        # assumption: the family's decoupled engine, a feature queue and a patch buffer beside the stream
  descriptor.queue_depth: 8              # assumption: a few rows' worth of a textured scene's features at one engine
  descriptor.rotation: rs_brief          # eSLAM's RS-BRIEF: steering by rotating the unsteered bits by the angle bin
  descriptor.engines: 1                  # assumption: one engine, as fang2017
  descriptor.tests_per_cycle: 1          # assumption: one test a clock, as fang2017, so the descriptor engines compare alike
  output.path: l2                        # assumption: fang2017's (paper, section III.A), the records to the ARM's L2
