# The small room (V-shaped obstacle, office chair) with a person walking across it at 1 m/s
# while the robot turns slowly in place and then drives a short way: dynamic obstacles for
# the mapper's ray-cast clearing.
world: small_room
start: [1.0, 1.0, 0.0]
seed: 2
duration: 40
person:
  enabled: true
  path: [2.4, 0.5, 2.4, 3.5]
  speed: 1.0
  radius: 0.2
commands: [31.4, 0.0, 0.2,     # one turn in place
           5.0, 0.1, 0.0]      # half a metre east
