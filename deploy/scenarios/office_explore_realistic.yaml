# The demo's office as a real robot meets it: the demo's person (office_explore.yaml) walking
# the corridor and two rooms, and realistic wheel odometry (the true wheels and wheelbase off
# their nominal values, slips, feedback stalls; docs/simulator.md, "Odometry errors").
# Used by scripts/explore-stats --scenario.
world: office
seed: 1
duration: 1650
person:
  enabled: true
  path: [6.0, 15.0, 11.0, 15.0, 11.0, 18.5, 13.0, 23.0, 11.0, 18.5, 11.0, 15.0,
         19.0, 15.0, 18.5, 10.0, 17.5, 6.0, 18.5, 10.0, 19.0, 15.0, 27.0, 15.0]
  speed: 0.8
  radius: 0.25
  yield_distance: 0.5
  give_way_after: 5  # s kept waiting in a doorway before they turn back
odometry_errors:
  enabled: true
