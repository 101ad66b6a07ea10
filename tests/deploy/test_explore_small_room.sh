#!/usr/bin/env bash
# End to end: the simulated small room (6 x 4 m, a V obstacle, a chair) explored by
# slamnav-mapper, slamnav-planner --explore and slamnav-controller, each its own process over
# LCM, at 10x. The run must finish exploring and return to the start with no collision, and the
# map's wall-to-wall distances must be within 10 cm.
set -uo pipefail
root=$1
bin=$2
work=$(mktemp -d)
port=$((22000 + $$ % 9000))
url="udpm://239.255.76.67:$port?ttl=0"
fail() { echo "FAIL: $*"; pkill -f -- "--lcm-url $url" 2>/dev/null; rm -rf "$work"; exit 1; }

printf 'world: small_room\nseed: 1\nduration: 300\n' > "$work/room.yaml"
lcm-logger -q -f --lcm-url="$url" "$work/run.lcm" &
logger=$!
pids=()
"$bin/slamnav-mapper" --config "$root/deploy/config/mapper.yaml" --map-dir "$work/map" --initial-pose 1.0 1.0 0.0 \
  --lcm-url "$url" --log-level warn & pids+=($!)
"$bin/slamnav-planner" --config "$root/deploy/config/planner.yaml" --explore --lcm-url "$url" --log-level warn & pids+=($!)
"$bin/slamnav-controller" --config "$root/deploy/config/controller.yaml" --lcm-url "$url" --log-level warn & pids+=($!)
"$bin/slamnav-status" --lcm-url "$url" --once 1.5 >/dev/null  # every service is up
"$bin/slamnav-sim" --direct --config "$work/room.yaml" --speed 10 --out "$work/sim" --lcm-url "$url" --log-level warn \
  || fail "the simulator failed"
"$bin/slamnav-status" --lcm-url "$url" --once 1 | tee "$work/status.txt"
kill -TERM "${pids[@]}"; wait "${pids[@]}"
kill -INT $logger; wait $logger
"$bin/slamnav-run-summary" --log "$work/run.lcm" --sim-dir "$work/sim" --map "$work/map/visual.yaml" --out "$work" \
  > /dev/null || fail "no summary"
cat "$work/summary.md"
grep -q '"completed": true' "$work/summary.json" || fail "exploration did not complete"
grep -q '"collisions": 0,' "$work/summary.json" || fail "collisions"
worst=$(grep -o '"map_distance_error_max_m": [0-9.e-]*' "$work/summary.json" | awk '{print $2}')
awk -v w="$worst" 'BEGIN { exit !(w != "" && w <= 0.10) }' || fail "map distance error $worst m > 0.10 m"
echo "PASS: the small room explored, back at the start, no collision, map distances within $worst m"
rm -rf "$work"
