# The loop world explored with realistic wheel odometry: a 76 m ring corridor around two rooms,
# the robot's true wheels and wheelbase off their nominal values (drawn from the seed), wheels
# that slip now and then and an encoder feedback that stalls and catches up
# (docs/simulator.md, "Odometry errors"). The map stays one closed ring only if the mapper
# closes its loops.
world: loop
seed: 1
duration: 1500
odometry_errors:
  enabled: true
lidar:
  range_max: 10  # an RPLIDAR A3 on dark walls: the ring is never seen whole from one place
