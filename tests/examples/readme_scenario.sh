#!/bin/sh
# The README's scenario example is examples/readme_scenario.lua verbatim,
# and it runs with all its expectations met.
#   readme_scenario.sh F16DAMAGE_BINARY SOURCE_DIR WORK_DIR
set -eu
bin=$1 src=$2 work=$3
mkdir -p "$work"
sed -n '/^```lua$/,/^```$/p' "$src/README.md" | sed '1d;$d' > "$work/readme_block.lua"
if ! cmp -s "$work/readme_block.lua" "$src/examples/readme_scenario.lua"; then
  echo "README's lua block differs from examples/readme_scenario.lua:" >&2
  diff "$work/readme_block.lua" "$src/examples/readme_scenario.lua" >&2 || true
  exit 1
fi
"$bin" run "$src/examples/readme_scenario.lua" --out "$work/out" --quiet --no-plot
test -s "$work/out/readme_scenario.csv"
test -s "$work/out/readme_scenario.json"
echo "readme scenario: ok"
