#!/usr/bin/env bash
# Replaying a recorded run (wheels, IMU, LIDAR) with lcm-logplayer into slamnav-odometry and a
# slamnav-mapper on its FUSED_ODOMETRY gives the same trajectory at 1x and at 5x: the fusion's
# hop puts the fused odometry of a scan's time after the scan on the wire, and the mapper holds
# the scan until it comes (scan_hold.hpp) instead of going on with what has arrived.
set -uo pipefail
root=$1
bin=$2
work=$(mktemp -d)
port=$((21000 + ($$ + 4500) % 9000))
url="udpm://239.255.76.67:$port?ttl=0"
fail() { echo "FAIL: $*"; pkill -f -- "--lcm-url ${url//\?/\\?}" 2>/dev/null; rm -rf "$work"; exit 1; }

# 12 s along the corridor with a turn, the simulator's IMU on, recorded by the simulator itself.
printf 'world: office\nstart: [2.0, 15.0, 0.0]\nduration: 12\nimu: {enabled: true}\ncommands: [6.0, 0.2, 0.0, 6.0, 0.2, 0.15]\n' > "$work/drive.yaml"
"$bin/slamnav-sim" --direct --speed 0 --config "$work/drive.yaml" --log "$work/run.lcm" --lcm-url "$url" --log-level warn \
  || fail "simulate"

# Runs both services on the replayed log at `speed`; the mapper's POSE_ESTIMATE recorded.
replay() {
  local speed=$1 out=$2
  "$bin/slamnav-odometry" --config "$root/deploy/config/odometry.yaml" --lcm-url "$url" --log-level warn &
  local fusion=$!
  "$bin/slamnav-mapper" --config "$root/deploy/config/mapper-fused.yaml" --lcm-url "$url" --log-level warn &
  local mapper=$!
  lcm-logger -q -f --lcm-url="$url" -c POSE_ESTIMATE "$out.lcm" &
  local logger=$!
  "$bin/slamnav-status" --lcm-url "$url" --once 1.5 >/dev/null
  lcm-logplayer -s "$speed" --lcm-url="$url" -e '^(LIDAR_SCAN|WHEEL_ODOMETRY|IMU)$' "$work/run.lcm"
  "$bin/slamnav-status" --lcm-url "$url" --once 1 >/dev/null  # in-flight messages
  kill -TERM $mapper $fusion; wait $mapper $fusion
  kill -INT $logger; wait $logger
}

for speed in 1 5; do
  out="$work/replay-$speed"
  replay "$speed" "$out"
  "$bin/slamnav-log" poses --input "$out.lcm" --channel POSE_ESTIMATE --out "$out.txt" \
    || fail "reading the poses at ${speed}x"
  n=$(grep -vc '^#' "$out.txt")
  [ "$n" -gt 100 ] || fail "at ${speed}x: only $n poses"
done
"$bin/slamnav-eval" compare --trajectory "$work/replay-5.txt" --reference "$work/replay-1.txt" --tolerance 1e-6 \
  || fail "the mapper on fused odometry replayed at 5x differs from 1x"
echo "PASS: the mapper on slamnav-odometry's fused odometry, replayed at 1x and 5x, gives one trajectory"
rm -rf "$work"
