# Sourced by scripts/demo, scripts/demo-stats and scripts/explore-stats.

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

# start_cpu_load: one CPU-bound process beside the stack until this shell exits (the machine the
# demo runs on is often busy).
start_cpu_load() {
  ( while :; do :; done ) &
  local hog=$!
  trap "kill $hog 2>/dev/null || true" EXIT
}

# summary_line FILE: a run's figures from slamnav-run-summary's summary.json on one line:
# completed (1 or 0) collisions duration distance paths planning_delay area exploring ate
# map_error stray_obstacles ("null" where the run has none).
summary_line() {
  tr -d '\n ' < "$1" | awk -F'[,:{}]' '{
    for (i = 1; i < NF; i++) v[$i] = $(i + 1)
    print (v["\"completed\""] == "true"), v["\"collisions\""], v["\"duration_s\""], v["\"distance_m\""], v["\"paths\""], v["\"planning_delay_s\""], v["\"explored_area_m2\""], v["\"exploring_s\""], v["\"ate_m\""], v["\"map_distance_error_max_m\""], v["\"stray_obstacle_m2\""]
  }'
}

# summarise_runs OUT CAP: the statistics over OUT/run-*/summary.json (slamnav-run-summary's)
# into OUT/runs.txt (a line per run) and OUT/stats.txt (mean / max / min of each figure, the
# collisions and how many runs completed within CAP simulated seconds), printed too.
summarise_runs() {
  local out=$1 cap=$2
  for f in "$out"/run-*/summary.json; do summary_line "$f"; done > "$out/runs.txt"
  awk '
    # Over the runs that have the figure ("null": a run that never finished exploring).
    function stat(name, col, unit) {
      s = 0; k = 0; mx = -1e300; mn = 1e300
      for (r = 1; r <= NR; r++) {
        x = val[r, col]; if (x == "null" || x == "") continue
        x += 0; s += x; k++; if (x > mx) mx = x; if (x < mn) mn = x
      }
      if (k == 0) { printf "%-22s %10s %10s %10s %s\n", name, "-", "-", "-", unit; return }
      printf "%-22s %10.3f %10.3f %10.3f %s (%d runs)\n", name, s / k, mx, mn, unit, k
    }
    {
      for (c = 1; c <= 11; c++) val[NR, c] = $c
      val[NR, 12] = $3 > 0 ? $4 / $3 : 0; val[NR, 13] = $7 > 0 ? 100 * $3 / $7 : 0; done += $1; hits += $2
    }
    END {
      printf "%-22s %10s %10s %10s\n", "", "mean", "max", "min"
      stat("paths", 5, ""); stat("planning delay", 6, "s"); stat("total time", 3, "s (simulated)")
      stat("time exploring", 8, "s (until the map was complete, before the return)")
      stat("distance", 4, "m"); stat("average speed", 12, "m/s")
      stat("explored area", 7, "m² (free in the final map)"); stat("time per 100 m²", 13, "s")
      stat("ATE", 9, "m"); stat("map distance error", 10, "m (largest over the world spans)")
      stat("stray obstacles", 11, "m² (map obstacles over 0.2 m from every wall: a person left behind)")
      printf "collisions: %d in all; completed: %d of %d within %d s\n", hits, done, NR, cap
    }' cap="$cap" "$out/runs.txt" | tee "$out/stats.txt"
  # How fast the simulation could run beside the stack (lower on a busy machine).
  cat "$out"/run-*/sim/sim.json | tr -d '\n ' | tr '}' '\n' | awk -F'"real_time_factor":' 'NF > 1 {
      split($2, v, ","); s += v[1]; n++ } END { if (n) printf "real-time factor: %.1f mean\n", s / n }' |
    tee -a "$out/stats.txt"
}
