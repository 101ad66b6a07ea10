# The demo: the planner explores the simulated office until the map is complete and brings the
# robot back to the start; the controller drives it. No scripted commands: the simulator follows
# VELOCITY_COMMAND (direct mode) or the base service drives its emulated ODrive.
world: office
seed: 1
duration: 1500
