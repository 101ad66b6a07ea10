#!/usr/bin/env bash
# A command's --help as a user reads it: exit 0 and every option named after the "--" listed.
#   check_help.sh PROGRAM [SUBCOMMAND...] -- OPTION...
set -uo pipefail
command=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do command+=("$1"); shift; done
shift
out=$("${command[@]}" --help 2>&1)
code=$?
if [ $code -ne 0 ]; then
  echo "FAIL: '${command[*]} --help' exited $code:"; echo "$out"; exit 1
fi
for option in "$@"; do
  if ! grep -q -- "$option" <<<"$out"; then
    echo "FAIL: '${command[*]} --help' does not list $option:"; echo "$out"; exit 1
  fi
done
echo "ok: '${command[*]} --help' lists $*"
