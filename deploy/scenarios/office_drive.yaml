# A scripted drive in the simulated office: 16 m east along the 3 m corridor, a half turn,
# and back, crossing the thesis's cable twice. Open loop (the planner and controller will
# close it), so the route keeps to the corridor rather than threading 0.9 m doors blind.
world: office
start: [2.0, 15.0, 0.0]
seed: 1
duration: 180
cable:
  enabled: true
  from: [10.0, 13.6]
  to: [10.0, 16.4]
  slip: 0.01
# (duration s, v m/s, omega rad/s) steps
commands: [80.0, 0.2, 0.0,     # east along the corridor
           15.7, 0.0, 0.2,     # a half turn in place
           80.0, 0.2, 0.0]     # back west
