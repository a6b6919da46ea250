# Table II of Fang et al. 2017, ARM Krait 2.26 GHz (30 ms per frame, 33 FPS), with the per-stage
# instruction counts measured instead of argued: the reference model's kernels compiled for an
# ARMv7-A core with NEON ran on the Cortex-A9 ISS over the same 8 frames, and
# `orbvp run scenarios/fang2017_krait.yaml --set cpu.model=iss` reported them in
# summary.software_orb_measured (docs/iss.md). The Krait is ARMv7-A with NEON too, so the
# counts are its instructions for the same code, within the compilers' choices. Fitted as in
# fang2017_krait.yaml: cpu.ipc, the instructions per cycle the paper's 30 ms implies for them.
scenario: ../fang2017_krait.yaml
fit:
  cpu.ipc: {min: 0.02, max: 4, start: 1}
measurements:
  - name: table2-krait-measured-counts
    set:
      sw_orb.pyramid_instructions_per_pixel: 25.60
      sw_orb.fast_instructions_per_pixel: 20.77
      sw_orb.gaussian_instructions_per_pixel: 12.63
      sw_orb.moments_instructions_per_feature: 2787
      sw_orb.orientation_instructions_per_feature: 725.8
      sw_orb.descriptor_instructions_per_feature: 4806
    latency_ms: 30
    throughput_fps: 33
    check: {energy_per_frame_mj: 75}
