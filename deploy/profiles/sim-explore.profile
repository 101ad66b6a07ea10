# The demo's run (scripts/demo starts this profile): the simulated office, an emulated RPLIDAR
# and ODrive at {speed}x, explored by the mapper, planner and controller. The map is drawn in
# world coordinates: the mapper starts at the scenario's start pose. The simulator paces itself
# beside the stack (docs/deploy.md, "A busy machine"): at most 1 s of simulated time ahead of
# the mapper's newest pose, and slower while a wait for a CPU would stamp readings 15 ms late.
lcm_url udpm://239.255.76.67:7667?ttl=0
param scenario {root}/deploy/scenarios/office_explore.yaml
param speed 10
param duration 1650
param start $ slamnav-sim --config {scenario} --print-start --log-level warn
param mapper_config {root}/deploy/config/mapper.yaml
param log_level warn
# The simulation runs once: started again it would begin the world anew.
once sim
sim    slamnav-sim --config {scenario} --devices {run}/devices --speed {speed} --max-lead 1 --max-lag 0.015 --duration {duration} --out {run}/sim --log-level info
lidar  slamnav-lidar --config {root}/deploy/config/lidar.yaml --device {run}/devices/ttyUSB0 --log-level {log_level}
base   slamnav-base --config {root}/deploy/config/base.yaml --device {run}/devices/ttyACM0 --log-level {log_level}
mapper slamnav-mapper --config {mapper_config} --map-dir {run}/map --initial-pose {start} --log-level {log_level}
planner slamnav-planner --config {root}/deploy/config/planner.yaml --explore --log-level {log_level}
controller slamnav-controller --config {root}/deploy/config/controller.yaml --log-level {log_level}
