#!/usr/bin/env bash
# deploy/slamnav start --set: a profile's params reach its command lines, a "$ PROGRAM" default
# is that program's output, an unknown --set name or {param} is refused naming it.
set -uo pipefail
root=$1
bin=$2
dir=$(mktemp -d)
export SLAMNAV_BIN=$bin
fail() { echo "FAIL: $*"; "$root/deploy/slamnav" stop "$dir/run" >/dev/null 2>&1; exit 1; }
port=$((20000 + $$ % 10000))
cat > "$dir/p.profile" <<PROFILE
lcm_url udpm://239.255.76.67:$port?ttl=0
param scenario {root}/deploy/scenarios/small_room_person.yaml
param start \$ slamnav-sim --config {scenario} --print-start --log-level warn
param level warn
status slamnav-status --once 0.1 --log-level {level} --note {start}
PROFILE
expected_start=$("$bin/slamnav-sim" --config "$root/deploy/scenarios/small_room_person.yaml" --print-start --log-level warn)
"$root/deploy/slamnav" start "$dir/p.profile" --run-dir "$dir/run" --set level=error >/dev/null || fail "start"
grep -q -- "--log-level error --note $expected_start --lcm-url" "$dir/run/commands.txt" ||
  fail "params not expanded: $(cat "$dir/run/commands.txt")"
"$root/deploy/slamnav" stop "$dir/run" >/dev/null || fail "stop"

message=$("$root/deploy/slamnav" start "$dir/p.profile" --run-dir "$dir/run2" --set speed=3 2>&1)
[ $? -eq 2 ] || fail "an unknown --set name was accepted"
grep -q "no param 'speed'" <<<"$message" || fail "the error does not name the param: $message"
echo "status slamnav-status --once 0.1 {nowhere}" >> "$dir/p.profile"
message=$("$root/deploy/slamnav" start "$dir/p.profile" --run-dir "$dir/run3" 2>&1)
[ $? -eq 2 ] || fail "an unknown {param} was accepted"
grep -q "unknown {param}" <<<"$message" || fail "the error does not say so: $message"
[ ! -e "$dir/run3/status.pid" ] || fail "a service was started before the bad line was found"
echo "PASS: params expanded ($expected_start), unknown names refused"
rm -rf "$dir"
