#!/usr/bin/env bash
# deploy/slamnav start sim --record; all services report ok; a service killed with SIGKILL is
# started again by its supervisor and reports ok; stop leaves nothing running; the recording
# holds scans from the real lidar service.
set -uo pipefail
root=$1
bin=$2
run=$(mktemp -d)
port=$((20000 + $$ % 10000))
url="udpm://239.255.76.67:$port?ttl=0"
export SLAMNAV_BIN=$bin
fail() { echo "FAIL: $*"; "$root/deploy/slamnav" stop "$run" >/dev/null 2>&1; exit 1; }

"$root/deploy/slamnav" start sim --run-dir "$run" --lcm-url "$url" --record || fail "start"
# Every service ok, and scans flowing from the real lidar service (each look collects 2 s).
ok=0
for attempt in 1 2 3 4 5 6 7 8 9 10; do
  table=$("$bin/slamnav-status" --lcm-url "$url" --once 2)
  states=$(awk 'NR > 1 && $4 == "ok" { print $1 }' <<<"$table" | sort | tr '\n' ' ')
  if [ "$states" = "base lidar mapper sim " ] && grep -q "scans=[1-9]" <<<"$table"; then ok=1; break; fi
done
echo "$table"
[ "$ok" = 1 ] || fail "not every service ok with scans flowing: '$states'"

# SIGKILL the lidar driver: its supervisor starts it again, and it reads the emulated device.
old=$(cat "$run/lidar.pid")
kill -KILL "$old"
restarted=""
for _ in $(seq 100); do
  new=$(cat "$run/lidar.pid" 2>/dev/null)
  if [ -n "$new" ] && [ "$new" != "$old" ] && kill -0 "$new" 2>/dev/null; then restarted=$new; break; fi
  sleep 0.1
done
[ -n "$restarted" ] || fail "the killed lidar service was not started again"
grep -q "lidar exited with 137: restarting" "$run/lidar.log" || fail "the restart is not in lidar.log"
ok=0
for attempt in 1 2 3 4 5; do
  table=$("$bin/slamnav-status" --lcm-url "$url" --once 2)
  awk 'NR > 1 && $1 == "lidar" && $4 == "ok"' <<<"$table" | grep -q . && grep -q "scans=[1-9]" <<<"$table" && { ok=1; break; }
done
[ "$ok" = 1 ] || fail "the restarted lidar service is not ok with scans flowing"

"$root/deploy/slamnav" stop "$run" || fail "stop"
for name in sim lidar base mapper; do
  [ -s "$run/$name.log" ] || [ -e "$run/$name.log" ] || fail "no log for $name"
done
if ls "$run"/*.pid "$run"/*.supervisor >/dev/null 2>&1; then fail "pid files left"; fi
for pid in $(pgrep -f -- "--lcm-url $url" || true); do fail "process $pid still running"; done
[ -f "$run/sim/world.png" ] || fail "the simulator wrote no world.png on SIGTERM"
[ -f "$run/map/visual.png" ] || fail "the mapper saved no map on SIGTERM"
"$bin/slamnav-offline" --method odometry --input "$run/run.lcm" --out "$run/offline" --log-level warn || fail "offline"
scans=$(grep -o '"scans": [0-9]*' "$run/offline/stats.json" | grep -o '[0-9]*$')
[ "${scans:-0}" -gt 0 ] || fail "the recording holds no scans"
echo "PASS: 4 services ok, the killed lidar service restarted and ok, stopped cleanly, $scans scans recorded"
rm -rf "$run"
