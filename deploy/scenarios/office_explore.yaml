# The demo (scripts/demo, deploy/profiles/sim-explore.profile): the planner explores the simulated
# office until the map is complete and brings the robot back to the start; the controller drives
# it. No scripted commands. A person walks the corridor and into two rooms (north room 2 past its
# desk, south room 3 past its desks) and back, at 0.8 m/s, for the whole run; they wait for the
# robot when it stands within 0.5 m ahead of them, and turn back when kept waiting 5 s. Also
# scripts/explore-stats --scenario.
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
