# The exploration statistics' run (scripts/explore-stats starts this profile): sim-explore with
# the simulator publishing scans and wheel odometry itself (direct mode, no emulators or
# drivers), so many seeded runs are cheap. The stack is started first, the simulator last; its
# lockstep (1 s, as in sim-explore) holds it back once the mapper publishes.
lcm_url udpm://239.255.76.67:7667?ttl=0
param scenario {root}/deploy/scenarios/office_explore.yaml
param speed 10
param duration 1650
param start $ slamnav-sim --config {scenario} --print-start --log-level warn
param mapper_config {root}/deploy/config/mapper.yaml
param planner_config {root}/deploy/config/planner.yaml
param controller_config {root}/deploy/config/controller.yaml
param log_level warn
mapper slamnav-mapper --config {mapper_config} --map-dir {run}/map --initial-pose {start} --log-level {log_level}
planner slamnav-planner --config {planner_config} --explore --log-level {log_level}
controller slamnav-controller --config {controller_config} --log-level {log_level}
# The simulation runs once: started again it would begin the world anew.
once sim
sim    slamnav-sim --direct --config {scenario} --speed {speed} --max-lead 1 --max-lag 0.015 --duration {duration} --out {run}/sim --log-level {log_level}
