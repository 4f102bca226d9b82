# Fixes from the acceptance review: expectations evaluated in a streaming
# way (flat memory whatever until_s; the healthy reference of
# bit_identical_until run only up to its t).
. "$(dirname "$0")/lib.sh"
cd "$SRC" || exit 1

# 2e5 steps with every expectation kind under a 16 MiB Lua limit: keeping the
# history (~260 bytes a row) needed over 50 MiB.
L=tests/scenarios/long/flat_memory.lua
expect_rc 0 "$F16DAMAGE" run $L --dt 0.05 --memory-mb 16 --no-plot --out "$WORK/long"
has "$WORK/out" "expectations: 7 of 7 passed"
has "$WORK/out" "healthy until the step: bit-identical before t=1 s, differs after"
has "$WORK/out" "late sample: holds at t=9999.0000 s"

# the healthy reference runs to 10 s only: its own divergence near 240 s no
# longer fails a long run of the default scenario
expect_rc 0 "$F16DAMAGE" run scenarios/default.lua --until 3000 --no-plot --quiet --out "$WORK/def"
hasnt "$WORK/err" "healthy"

finish
