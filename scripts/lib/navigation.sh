# Sourced by scripts/demo and scripts/explore-stats.

# until_navigation_ends BIN SIM_PID URL TIMEOUT_S LOG: waits until the simulator exits or the
# planner reports the end of navigation (slamnav-nav wait); then stops the simulator with
# SIGTERM, which still writes its files, and waits for it. SIM_PID need not be a child of
# this shell (deploy/slamnav starts it): `tail --pid` watches it.
until_navigation_ends() {
  local bin=$1 sim=$2 url=$3 timeout=$4 log=$5
  "$bin/slamnav-nav" --lcm-url "$url" wait --timeout "$timeout" 2>"$log" &
  local waiter=$!
  tail --pid="$sim" -f /dev/null &
  local sim_watch=$!
  wait -n "$sim_watch" "$waiter" || true
  kill -TERM "$sim" 2>/dev/null || true
  wait "$sim_watch" || true
  kill "$waiter" 2>/dev/null || true
  wait "$waiter" 2>/dev/null || true
}
