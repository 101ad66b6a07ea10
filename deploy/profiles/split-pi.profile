# Robot + laptop, the Pi's half: the drivers, with LCM on the LAN (ttl=1).
lcm_url udpm://239.255.76.67:7667?ttl=1
lidar  slamnav-lidar --config {root}/deploy/config/lidar.yaml
base   slamnav-base --config {root}/deploy/config/base.yaml
