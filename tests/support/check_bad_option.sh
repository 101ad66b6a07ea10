#!/usr/bin/env bash
# A mistyped option: one line on stderr naming the program and the option, exit code 2.
#   check_bad_option.sh PROGRAM
set -uo pipefail
program=$1
name=$(basename "$program")
err=$("$program" --no-such-option 2>&1 >/dev/null)
code=$?
lines=$(printf '%s\n' "$err" | grep -c .)
if [ $code -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -q "^$name: " <<<"$err" || ! grep -q -- "--no-such-option" <<<"$err"; then
  echo "FAIL: '$name --no-such-option' exited $code with:"; echo "$err"; exit 1
fi
echo "ok: $err"
