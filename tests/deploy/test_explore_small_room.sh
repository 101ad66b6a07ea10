#!/usr/bin/env bash
# End to end: the simulated small room (6 x 4 m, a V obstacle, a chair) explored by
# slamnav-mapper, slamnav-planner --explore and slamnav-controller, each its own process over
# LCM, at 10x. The run must finish exploring and return to the start with no collision, and the
# map's wall-to-wall distances must be within 10 cm. With a third argument "kill-mapper" the mapper is killed
# (SIGKILL) mid-run and started again: it resumes from its saved map and the run still completes.
# With "lossy" the simulator is on a network of its own, joined to the services' by a relay
# that drops 10 % of the messages each way: the run still completes. With "fused" the simulator
# has an IMU, slamnav-odometry fuses it with the wheels, and the mapper and the controller take
# FUSED_ODOMETRY: the run still completes. With "person" a person walks across the room and back
# (waiting for the robot when it stands in their way) for 12 m and leaves: the run still
# completes, and the final map holds nothing of them (stray_obstacle_m2: obstacles where no
# wall is). In every mode the map's stray obstacles stay within 0.01 m² (four cells).
set -uo pipefail
root=$1
bin=$2
mode=${3:-}
kill_mapper=""
[ "$mode" = kill-mapper ] && kill_mapper=1
work=$(mktemp -d)
port=$((22000 + $$ % 9000))
url="udpm://239.255.76.67:$port?ttl=0"
sim_url=$url
if [ "$mode" = lossy ]; then
  sim_url="udpm://239.255.76.67:$((port + 1))?ttl=0"
  "$bin/slamnav-lcm-relay" --a "$sim_url" --b "$url" --drop 0.1 --seed 3 2>"$work/relay.log" &
  relay=$!
fi
fail() { echo "FAIL: $*"; pkill -f -- "--lcm-url ${url//\?/\\?}" 2>/dev/null; pkill -f -- "--b ${url//\?/\\?}" 2>/dev/null; rm -rf "$work"; exit 1; }

printf 'world: small_room\nseed: 1\nduration: 300\n' > "$work/room.yaml"
if [ "$mode" = person ]; then
  printf 'person:\n  enabled: true\n  path: [2.4, 0.4, 2.4, 3.6, 5.4, 3.6]\n  speed: 0.8\n  radius: 0.2\n  yield_distance: 0.5\n  walk_distance: 12\n' >> "$work/room.yaml"
fi
mapper_config=$root/deploy/config/mapper.yaml
controller_config=$root/deploy/config/controller.yaml
if [ "$mode" = fused ]; then
  printf 'imu: {enabled: true}\n' >> "$work/room.yaml"
  for s in mapper controller; do
    sed 's/^odometry_channel: WHEEL_ODOMETRY$/odometry_channel: FUSED_ODOMETRY/' \
      "$root/deploy/config/$s.yaml" > "$work/$s.yaml"
    grep -q '^odometry_channel: FUSED_ODOMETRY$' "$work/$s.yaml" || fail "no odometry_channel in $s.yaml"
  done
  mapper_config=$work/mapper.yaml
  controller_config=$work/controller.yaml
fi
lcm-logger -q -f --lcm-url="$url" "$work/run.lcm" &
logger=$!
pids=()
mapper() {
  "$bin/slamnav-mapper" --config "$mapper_config" --map-dir "$work/map" --initial-pose 1.0 1.0 0.0 \
    --lcm-url "$url" --log-level info 2>>"$work/mapper.log" &
  mapper_pid=$!
}
mapper
"$bin/slamnav-planner" --config "$root/deploy/config/planner.yaml" --explore --lcm-url "$url" --log-level warn & pids+=($!)
"$bin/slamnav-controller" --config "$controller_config" --lcm-url "$url" --log-level warn & pids+=($!)
if [ "$mode" = fused ]; then
  "$bin/slamnav-odometry" --config "$root/deploy/config/odometry.yaml" --lcm-url "$url" --log-level warn & pids+=($!)
fi
"$bin/slamnav-status" --lcm-url "$url" --once 1.5 >/dev/null  # every service is up
"$bin/slamnav-sim" --direct --config "$work/room.yaml" --speed 10 --out "$work/sim" --lcm-url "$sim_url" --log-level warn &
sim=$!
if [ -n "$kill_mapper" ]; then
  # Mid-run, once a map has been saved: kill it hard, start it again.
  for _ in $(seq 300); do [ -f "$work/map/map.cells" ] && break; sleep 0.1; done
  sleep 3
  kill -KILL $mapper_pid; wait $mapper_pid 2>/dev/null
  echo "killed the mapper at $(date +%T); restarting"
  mapper
  grep -q . "$work/map/map.cells" || fail "no saved map to resume from"
fi
wait $sim || fail "the simulator failed"
pids+=($mapper_pid)
"$bin/slamnav-status" --lcm-url "$url" --once 1 | tee "$work/status.txt"
kill -TERM "${pids[@]}"; wait "${pids[@]}"
kill -INT $logger; wait $logger
if [ "$mode" = lossy ]; then kill -TERM $relay; wait $relay; cat "$work/relay.log"; fi
"$bin/slamnav-run-summary" --log "$work/run.lcm" --sim-dir "$work/sim" --map "$work/map/visual.yaml" --out "$work" \
  > /dev/null || fail "no summary"
cat "$work/summary.md"
grep -q '"completed": true' "$work/summary.json" || fail "exploration did not complete"
if [ -n "$kill_mapper" ]; then grep -q "resuming from the map" "$work/mapper.log" || fail "the restarted mapper did not resume"; fi
grep -q '"collisions": 0,' "$work/summary.json" || fail "collisions"
if [ "$mode" = fused ]; then
  grep -E '^ *odometry .*gyro [1-9][0-9]* ' "$work/status.txt" || fail "slamnav-odometry read no gyro"
fi
json_number() { grep -o "\"$1\": [0-9.e-]*" "$work/summary.json" | awk '{print $2}'; }
worst=$(json_number map_distance_error_max_m)
awk -v w="$worst" 'BEGIN { exit !(w != "" && w <= 0.10 + 1e-9) }' || fail "map distance error $worst m > 0.10 m"
stray=$(json_number stray_obstacle_m2)
awk -v s="$stray" 'BEGIN { exit !(s != "" && s <= 0.01 + 1e-9) }' || fail "stray obstacles '$stray' m² > 0.01 m²"
# The summary's exploring time ends before the run does (the drive back comes after it), and
# the map holds most of the room's 24 m² as free.
exploring=$(json_number exploring_s); duration=$(json_number duration_s); area=$(json_number explored_area_m2)
awk -v e="$exploring" -v d="$duration" 'BEGIN { exit !(e != "" && e > 0 && e < d) }' ||
  fail "exploring time '$exploring' s is not within the run's $duration s"
awk -v a="$area" 'BEGIN { exit !(a != "" && a >= 18 && a <= 24) }' || fail "explored area '$area' m² is not 18-24 m²"
echo "PASS: the small room explored ($area m² free, in $exploring s), back at the start, no collision, map distances within $worst m, stray obstacles $stray m²"
rm -rf "$work"
