# One bundled TUM frame: the scenario of the calibration tests (fast runs).
name: one_frame
frames:
  folder: ../../../../scenarios/frames/tum_fr3_office
  count: 1
