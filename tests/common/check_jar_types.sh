#!/usr/bin/env bash
# Usage: check_jar_types.sh JAR LCMTYPES_DIR — fails naming each .lcm type without a class.
set -euo pipefail
jar=$1
dir=$2
classes=$(unzip -Z1 "$jar")
missing=0
count=0
for f in "$dir"/*.lcm; do
  type=$(basename "$f" .lcm)
  count=$((count + 1))
  if ! grep -qx "slamnav/${type}.class" <<<"$classes"; then
    echo "missing class slamnav/${type}.class in $jar" >&2
    missing=$((missing + 1))
  fi
done
[ "$count" -gt 0 ] || { echo "no .lcm files in $dir" >&2; exit 1; }
echo "$count types, $missing missing"
[ "$missing" -eq 0 ]
