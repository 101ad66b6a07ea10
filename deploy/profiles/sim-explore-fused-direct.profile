# sim-explore-direct with the wheels and the IMU fused (scripts/explore-stats --fused): the
# simulator also publishes its IMU (the scenario must enable it), slamnav-odometry fuses it with
# the wheel odometry, and the mapper and the controller take FUSED_ODOMETRY (their default
# configs here are mapper-fused.yaml and controller-fused.yaml).
lcm_url udpm://239.255.76.67:7667?ttl=0
param scenario {root}/deploy/scenarios/office_explore.yaml
param speed 10
param duration 1650
param start $ slamnav-sim --config {scenario} --print-start --log-level warn
param mapper_config {root}/deploy/config/mapper-fused.yaml
param planner_config {root}/deploy/config/planner.yaml
param controller_config {root}/deploy/config/controller-fused.yaml
param log_level warn
odometry slamnav-odometry --config {root}/deploy/config/odometry.yaml --log-level {log_level}
mapper slamnav-mapper --config {mapper_config} --map-dir {run}/map --initial-pose {start} --log-level {log_level}
planner slamnav-planner --config {planner_config} --explore --log-level {log_level}
controller slamnav-controller --config {controller_config} --log-level {log_level}
# The simulation runs once: started again it would begin the world anew.
once sim
sim    slamnav-sim --direct --config {scenario} --speed {speed} --max-lead 1 --max-lag 0.015 --duration {duration} --out {run}/sim --log-level {log_level}
