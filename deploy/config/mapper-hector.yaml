# slamnav-mapper for the Hector robot (a YDLIDAR X4 and no wheel odometry; docs/mapper.md,
# "Hector"): the keys that differ from the defaults. Hector's finest grid at 2.5 cm, as in the
# room experiment of docs/controller.md; the X4's 0.12-10 m.
method: hector
map_dir: ""              # deploy profiles pass --map-dir {run}/map
resume: false            # Hector does not resume a saved map (docs/mapper.md)
mapper:
  map:
    resolution: 0.025
  hector:
    resolution: 0.025
    range_sigma: 0.005           # the X4's range noise (its data sheet's 1 % as 2 sigma)
    range_sigma_fraction: 0.005
  range_min: 0.12
  range_max: 10
