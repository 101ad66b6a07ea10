# The thesis's circle test (4.2): 10 laps of a 2 m circle (63 m) in the office's south-west
# room, stopping 5 s at the start line after each lap, over a cable on the far side that
# makes the wheels slip. Position errors are read at each stop (tests/services/mapper).
world: office
start: [2.0, 5.0, 0.0]
seed: 1
duration: 364.2
cable:
  enabled: true
  from: [2.0, 6.6]
  to: [2.0, 7.4]
  slip: 0.01
# (duration s, v m/s, omega rad/s): a 1 m radius circle counter-clockwise, centre (2, 6)
commands: [
           31.416, 0.2, 0.2,  5.0, 0.0, 0.0,   # lap 1, then 5 s at the start line
           31.416, 0.2, 0.2,  5.0, 0.0, 0.0,   # lap 2, then 5 s at the start line
           31.416, 0.2, 0.2,  5.0, 0.0, 0.0,   # lap 3, then 5 s at the start line
           31.416, 0.2, 0.2,  5.0, 0.0, 0.0,   # lap 4, then 5 s at the start line
           31.416, 0.2, 0.2,  5.0, 0.0, 0.0,   # lap 5, then 5 s at the start line
           31.416, 0.2, 0.2,  5.0, 0.0, 0.0,   # lap 6, then 5 s at the start line
           31.416, 0.2, 0.2,  5.0, 0.0, 0.0,   # lap 7, then 5 s at the start line
           31.416, 0.2, 0.2,  5.0, 0.0, 0.0,   # lap 8, then 5 s at the start line
           31.416, 0.2, 0.2,  5.0, 0.0, 0.0,   # lap 9, then 5 s at the start line
           31.416, 0.2, 0.2,  5.0, 0.0, 0.0    # lap 10, then 5 s at the start line
]
