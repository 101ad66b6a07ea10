#!/usr/bin/env bash
# Installs slamnav on the robot's Pi from its Debian package and enables the services (as root):
#   deploy/install-pi.sh [--deb FILE] [SERVICE ...]    default: lidar base mapper planner controller
# Without --deb the package is built from this checkout (scripts/package). apt installs the
# package and its runtime dependencies: programs in /usr/bin, configs in /etc/slamnav (an
# upgrade keeps edited ones), the unit slamnav@.service.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
deb=""
if [ "${1:-}" = "--deb" ]; then
  deb=$2
  shift 2
fi
services=("$@")
[ ${#services[@]} -gt 0 ] || services=(lidar base mapper planner controller)
[ -n "$deb" ] || deb=$("$root/scripts/package")
case $deb in /*) ;; *) deb=./$deb ;; esac  # apt takes a local file only as a path
apt-get install -y "$deb"
# Binaries of installs from before the package (they came first on PATH).
rm -f /usr/local/bin/slamnav-*
[ -f /etc/slamnav/environment ] || echo "LCM_DEFAULT_URL=udpm://239.255.76.67:7667?ttl=0" > /etc/slamnav/environment
systemctl daemon-reload
for s in "${services[@]}"; do systemctl enable --now "slamnav@$s"; done
echo "installed $deb: ${services[*]} (logs: journalctl -u 'slamnav@*'; status: slamnav-status --once 2)"
