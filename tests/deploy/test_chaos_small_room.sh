#!/usr/bin/env bash
# Chaos: the small room explored through the emulated RPLIDAR and ODrive (deploy profile
# sim-explore), while the services are killed with SIGKILL in turn (mapper, planner, controller,
# lidar, base, then the mapper again) and started again by deploy/slamnav's supervisor, the emulated LIDAR is unplugged
# for 2 s (at 45 s simulated), and the bus is flooded with malformed messages on every channel.
# The run must still complete with no collision and a map whose wall-to-wall distances are
# within 10 cm. A base started again starts its odometry at zero: its consumers continue it from
# where the killed one stopped (OdometryStitcher; docs/reliability.md), and a mapper started
# again after that resumes its map in the restarted base's odometry frame.
set -uo pipefail
root=$1
bin=$2
work=$(mktemp -d)
run=$work/run
port=$((23000 + $$ % 9000))
url="udpm://239.255.76.67:$port?ttl=0"
export SLAMNAV_BIN=$bin
flood=""
fail() {
  echo "FAIL: $*"
  # What the services said, for a failure seen only in CI (the run directory goes with $work).
  for log in "$run"/mapper.log "$run"/base.log "$run"/lidar.log; do
    [ -f "$log" ] && { echo "--- $log (warnings and errors)"; grep -E "warn|error" "$log" | tail -25; }
  done
  [ -n "$flood" ] && kill -TERM "$flood" 2>/dev/null
  "$root/deploy/slamnav" stop "$run" >/dev/null 2>&1
  [ -n "${SLAMNAV_KEEP_FAILED:-}" ] && echo "kept $work" || rm -rf "$work"
  exit 1
}
# shellcheck source=../../scripts/lib/navigation.sh
source "$root/scripts/lib/navigation.sh"

printf 'world: small_room\nseed: 1\nlidar:\n  unplug: [45, 2]\n' >"$work/room.yaml"
"$root/deploy/slamnav" start sim-explore --run-dir "$run" --lcm-url "$url" --record \
  --set scenario="$work/room.yaml" --set duration=300 --set speed=5 >"$work/deploy.log" || fail "start"
"$bin/slamnav-test-flood" --lcm-url "$url" --rate 2 --seed 7 2>"$work/flood.log" &
flood=$!

# Once a map is saved, each service in turn: SIGKILL, then wait for its supervisor to start it
# again and for it to report ok.
for _ in $(seq 300); do [ -f "$run/map/map.cells" ] && break; sleep 0.1; done
[ -f "$run/map/map.cells" ] || fail "no map saved"
for name in mapper planner controller lidar base mapper; do
  old=$(cat "$run/$name.pid")
  kill -KILL "$old"
  echo "killed $name (pid $old) at $(date +%T)"
  back=""
  for _ in $(seq 100); do
    new=$(cat "$run/$name.pid" 2>/dev/null)
    if [ -n "$new" ] && [ "$new" != "$old" ] && kill -0 "$new" 2>/dev/null; then back=1; break; fi
    sleep 0.1
  done
  [ -n "$back" ] || fail "$name was not started again"
  ok=""
  for _ in 1 2 3 4 5; do  # a driver first finds its device again
    "$bin/slamnav-status" --lcm-url "$url" --once 2 >"$work/status-$name.txt"
    awk -v n="$name" 'NR > 1 && $1 == n && $4 == "ok"' "$work/status-$name.txt" | grep -q . && { ok=1; break; }
  done
  [ -n "$ok" ] || { cat "$work/status-$name.txt"; fail "$name is not ok after its restart"; }
done

until_navigation_ends "$bin" "$(cat "$run/sim.pid")" "$url" 360 "$work/nav-wait.log"
# The exploration may end (46-73 s simulated) before the LIDAR's return at 47 s: the simulation
# runs on after it, so wait for the return before stopping.
for _ in $(seq 300); do grep -q "the emulated LIDAR is plugged back" "$run/sim.log" && break; sleep 0.1; done
kill -TERM "$flood"
wait "$flood"
flood=""
"$root/deploy/slamnav" stop "$run" --timeout 30 >/dev/null || fail "stop"
"$bin/slamnav-run-summary" --log "$run/run.lcm" --sim-dir "$run/sim" --map "$run/map/visual.yaml" \
  --out "$work" >/dev/null || fail "no summary"
cat "$work/summary.md"
grep -q '"completed": true' "$work/summary.json" || fail "exploration did not complete"
grep -q '"collisions": 0,' "$work/summary.json" || fail "collisions"
worst=$(grep -o '"map_distance_error_max_m": [0-9.e-]*' "$work/summary.json" | awk '{print $2}')
awk -v w="$worst" 'BEGIN { exit !(w != "" && w <= 0.10 + 1e-9) }' || fail "map distance error $worst m > 0.10 m"
for name in mapper planner controller lidar base; do
  grep -q "$name exited with 137: restarting" "$run/$name.log" || fail "no restart in $name.log"
done
grep -q "the emulated LIDAR is plugged back" "$run/sim.log" || fail "the LIDAR was not unplugged and plugged back"
grep -q "lidar lost" "$run/lidar.log" || fail "slamnav-lidar did not notice the unplug"
grep -q "odometry started again at zero" "$run/mapper.log" ||
  fail "the mapper did not continue the restarted base's odometry"
echo "PASS: five services killed and restarted, the LIDAR unplugged for 2 s and a flood of malformed messages; the small room explored, no collision, map distances within $worst m"
rm -rf "$work"
