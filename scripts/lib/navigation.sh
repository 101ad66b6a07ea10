# Sourced by scripts/demo and scripts/explore-stats.

# How slamnav-sim paces itself beside the stack (docs/deploy.md, "A busy machine"): at most 1 s
# of simulated time ahead of the mapper's newest pose, and slower than --speed while this machine
# makes a process wait so long for a CPU that its readings would be stamped 15 ms late.
# shellcheck disable=SC2034
sim_pace=(--max-lead 1 --max-lag 0.015)
# until_navigation_ends BIN SIM_PID URL TIMEOUT_S LOG: waits until the simulator exits or the
# planner reports the end of navigation (slamnav-nav wait); then stops the simulator with
# SIGTERM, which still writes its files.
until_navigation_ends() {
  local bin=$1 sim=$2 url=$3 timeout=$4 log=$5
  "$bin/slamnav-nav" --lcm-url "$url" wait --timeout "$timeout" 2>"$log" &
  local waiter=$!
  wait -n "$sim" "$waiter" || true
  if kill -0 "$sim" 2>/dev/null; then kill -TERM "$sim"; fi
  wait "$sim" || true
  kill "$waiter" 2>/dev/null || true
  wait "$waiter" 2>/dev/null || true
}
