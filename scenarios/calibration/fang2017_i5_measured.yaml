# Table II of Fang et al. 2017, Intel Core i5 2.9 GHz (25 ms per frame, 40 FPS), with the
# per-stage instruction counts measured instead of argued: x86-64 instructions of the reference
# model's kernels (GCC -O3, the AVX2 clones and intrinsics) on the same 8 frames, counted by
# callgrind over `orbvp run scenarios/fang2017_i5.yaml --outputs report` (the task model runs
# the reference model on the host), each stage's inclusive count over its pixels or features
# (docs/iss.md). Fitted as in fang2017_i5.yaml: cpu.ipc, the instructions per cycle the
# paper's 25 ms implies for them.
scenario: ../fang2017_i5.yaml
fit:
  cpu.ipc: {min: 0.02, max: 4, start: 1}
measurements:
  - name: table2-i5-measured-counts
    set:
      sw_orb.pyramid_instructions_per_pixel: 4.65
      sw_orb.fast_instructions_per_pixel: 20.76
      sw_orb.gaussian_instructions_per_pixel: 11.51
      sw_orb.moments_instructions_per_feature: 968
      sw_orb.orientation_instructions_per_feature: 227.8
      sw_orb.descriptor_instructions_per_feature: 2847
    latency_ms: 25
    throughput_fps: 40
    check: {energy_per_frame_mj: 400}
