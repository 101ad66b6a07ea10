#!/usr/bin/env bash
# A mistyped option (or, with ARGS, a bad value): one line on stderr naming the program and
# the option, exit code 2.
#   check_bad_option.sh PROGRAM [OPTION ARGS...]   (default: --no-such-option)
set -uo pipefail
program=$1
shift
args=("$@")
[ ${#args[@]} -gt 0 ] || args=(--no-such-option)
option=
for a in "${args[@]}"; do case $a in --*) option=$a ;; esac; done
name=$(basename "$program")
err=$("$program" "${args[@]}" 2>&1 >/dev/null)
code=$?
lines=$(printf '%s\n' "$err" | grep -c .)
if [ $code -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -q "^$name: " <<<"$err" || ! grep -q -- "$option" <<<"$err"; then
  echo "FAIL: '$name ${args[*]}' exited $code with:"; echo "$err"; exit 1
fi
echo "ok: $err"
