#!/usr/bin/env bash
# Usage: expect_config_error.sh BINARY EXPECTED_TEXT CONFIG_YAML
# Passes when BINARY --config <file with CONFIG_YAML> exits non-zero and prints exactly one
# line on stderr that contains EXPECTED_TEXT and the config file's name.
set -uo pipefail
binary=$1
expected=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
printf "$3" >"$dir/bad.yaml"
"$binary" --config "$dir/bad.yaml" --lcm-url memq:// >"$dir/out" 2>"$dir/err"
rc=$?
lines=$(grep -c . "$dir/err")
echo "exit code $rc, stderr:"
cat "$dir/err"
[ "$rc" -ne 0 ] || { echo "FAIL: exit code 0"; exit 1; }
[ "$lines" -eq 1 ] || { echo "FAIL: $lines lines on stderr, expected 1"; exit 1; }
grep -qF "$expected" "$dir/err" || { echo "FAIL: '$expected' not in the message"; exit 1; }
grep -qF "bad.yaml" "$dir/err" || { echo "FAIL: the file is not named"; exit 1; }
