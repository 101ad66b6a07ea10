# The demo's run as a profile: the simulated office (emulated RPLIDAR and ODrive at 10x) explored
# by the mapper, planner and controller. The map is drawn in world coordinates (the start pose).
lcm_url udpm://239.255.76.67:7667?ttl=0
sim    slamnav-sim --config {root}/deploy/scenarios/office_explore.yaml --devices {run}/devices --speed 10 --out {run}/sim
lidar  slamnav-lidar --config {root}/deploy/config/lidar.yaml --device {run}/devices/ttyUSB0
base   slamnav-base --config {root}/deploy/config/base.yaml --device {run}/devices/ttyACM0
mapper slamnav-mapper --config {root}/deploy/config/mapper.yaml --map-dir {run}/map --initial-pose 2.0 15.0 0.0
planner slamnav-planner --config {root}/deploy/config/planner.yaml --explore
controller slamnav-controller --config {root}/deploy/config/controller.yaml
