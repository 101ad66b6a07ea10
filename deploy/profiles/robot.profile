# The robot alone (Raspberry Pi): drivers on the real devices, mapper, planner and controller,
# local-only LCM. Start exploring with: slamnav-nav explore
lcm_url udpm://239.255.76.67:7667?ttl=0
lidar  slamnav-lidar --config {root}/deploy/config/lidar.yaml
base   slamnav-base --config {root}/deploy/config/base.yaml
mapper slamnav-mapper --config {root}/deploy/config/mapper.yaml --map-dir {run}/map
planner slamnav-planner --config {root}/deploy/config/planner.yaml
controller slamnav-controller --config {root}/deploy/config/controller.yaml
