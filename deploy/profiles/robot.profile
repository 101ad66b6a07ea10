# The robot alone (Raspberry Pi): drivers on the real devices, local-only LCM. The mapper,
# planner and controller join this profile with their issues.
lcm_url udpm://239.255.76.67:7667?ttl=0
lidar  slamnav-lidar --config {root}/deploy/config/lidar.yaml
base   slamnav-base --config {root}/deploy/config/base.yaml
mapper slamnav-mapper --config {root}/deploy/config/mapper.yaml --map-dir {run}/map
