#!/usr/bin/env bash
# Regenerates the regression references tests/reference/<name>.json from fresh runs: each file
# names a command line and the summary.json keys it checks; this script runs the command line
# and stores the new values (tolerances and explanations stay as they are).
#   bash scripts/update_references.sh [BUILD_DIR] [NAME...]   (default: build, every reference
#                                                              except the *.full ones)
#   bash scripts/update_references.sh build chain_oedometric creep_3d_873K_80MPa_fast.full
# Use it only for a deliberate change of the results, and commit the new references with it.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
pscreep="$build/bin/pscreep"
[ -x "$pscreep" ] || { echo "update_references: no $pscreep (build first)" >&2; exit 2; }
if [ $# -eq 0 ]; then
  set -- $(cd tests/reference && ls *.json | grep -v '\.full\.json$' | sed 's/\.json$//')
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for name in "$@"; do
  ref="tests/reference/$name.json"
  [ -f "$ref" ] || { echo "update_references: no $ref" >&2; exit 2; }
  command=$(jq -r .command "$ref")
  arguments=$(jq -r .arguments "$ref")
  echo "update_references: $name: pscreep $command $arguments" >&2
  eval "\"$pscreep\" $command $arguments --output \"$work/$name\"" > "$work/$name.log" 2>&1 ||
    { cat "$work/$name.log" >&2; echo "update_references: $name failed" >&2; exit 1; }
  # Every quantity takes the value at its JSON pointer in the new summary.json.
  jq --slurpfile s "$work/$name/summary.json" '
    .quantities |= with_entries(.key as $k
      | ($k | ltrimstr("/") | split("/") | map(if test("^[0-9]+$") then tonumber else . end)) as $p
      | .value.value = ($s[0] | getpath($p)))' "$ref" > "$work/$name.json"
  if jq -e '.quantities | to_entries | map(.value.value) | any(. == null or (type != "number"))' "$work/$name.json" > /dev/null; then
    echo "update_references: $name: a quantity is missing from summary.json or not a number" >&2
    exit 1
  fi
  mv "$work/$name.json" "$ref"
done
