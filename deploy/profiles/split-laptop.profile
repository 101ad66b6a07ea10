# Robot + laptop, the laptop's half: the heavy services (mapper, planner, controller)
# a status monitor and the live view (http://127.0.0.1:8765/ on the laptop, docs/view.md),
# with LCM on the LAN (ttl=1).
lcm_url udpm://239.255.76.67:7667?ttl=1
status slamnav-status --config {root}/deploy/config/status.yaml
mapper slamnav-mapper --config {root}/deploy/config/mapper.yaml --map-dir {run}/map
planner slamnav-planner --config {root}/deploy/config/planner.yaml
controller slamnav-controller --config {root}/deploy/config/controller.yaml
bridge slamnav-bridge --config {root}/deploy/config/bridge.yaml
