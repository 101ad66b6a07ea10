# Sourced by scripts/demo and scripts/explore-stats.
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
