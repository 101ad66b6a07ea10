# slamnav-offline --config for the UTIAS MRCLAM logs: the landmark filters with that data's own
# sensor (a camera reading barcodes: range sigma ~0.15 m, bearing ~0.05 rad, Leung et al. 2011)
# and its odometry (velocity commands integrated: ~5 % per metre). Not tuned to one robot's run.
landmarks:
  extraction:
    range_sigma: 0.15
    bearing_sigma: 0.05
  filter:
    motion:
      sigma_base: 0.002
      sigma_per_m: 0.05
