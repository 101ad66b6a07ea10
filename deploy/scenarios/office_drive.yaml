# A scripted drive through the simulated office: 9 m along the corridor, through the 0.9 m
# door at x = 11 into a room, back out and home, crossing the thesis's cable twice.
# Open loop (no planner yet).
world: office
start: [2.0, 15.0, 0.0]
seed: 1
cable:
  enabled: true
  from: [10.0, 13.6]
  to: [10.0, 16.4]
  slip: 0.01
# (duration s, v m/s, omega rad/s) steps
commands: [45.0, 0.2, 0.0,     # east along the corridor to the door
           7.85, 0.0, 0.2,     # a quarter turn left
           20.0, 0.2, 0.0,     # north through the door, 4 m into the room
           15.7, 0.0, 0.2,     # a half turn
           20.0, 0.2, 0.0,     # back south into the corridor
           7.85, 0.0, -0.2,    # a quarter turn right: facing west
           45.0, 0.2, 0.0]     # home
