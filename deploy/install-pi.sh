#!/usr/bin/env bash
# Installs slamnav on the robot's Pi as systemd services (run from a built checkout, as root):
#   deploy/install-pi.sh [SERVICE ...]    default: lidar base mapper planner controller
# Binaries -> /usr/local/bin, configs -> /etc/slamnav (kept if present), units -> systemd.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/${SLAMNAV_BUILD_DIR:-build}/bin
services=("$@")
[ ${#services[@]} -gt 0 ] || services=(lidar base mapper planner controller)
install -d /etc/slamnav
[ -f /etc/slamnav/environment ] || echo "LCM_DEFAULT_URL=udpm://239.255.76.67:7667?ttl=0" > /etc/slamnav/environment
for s in "${services[@]}"; do
  install -m 755 "$bin/slamnav-$s" /usr/local/bin/
  [ -f "/etc/slamnav/$s.yaml" ] || install -m 644 "$root/deploy/config/$s.yaml" /etc/slamnav/
done
install -m 755 "$bin/slamnav-status" /usr/local/bin/
install -m 644 "$root/deploy/systemd/slamnav@.service" /etc/systemd/system/
systemctl daemon-reload
for s in "${services[@]}"; do systemctl enable --now "slamnav@$s"; done
echo "installed: ${services[*]} (logs: journalctl -u 'slamnav@*'; status: slamnav-status --once 2)"
