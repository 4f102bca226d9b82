# The tool's dispatch, help and exit codes; docs/cli.md mirrors every option.
. "$(dirname "$0")/lib.sh"
expect_rc 0 "$F16DAMAGE" --help
has "$WORK/out" "Exit status"
expect_rc 0 "$F16DAMAGE" --version
expect_rc 2 "$F16DAMAGE" no-such-command
has "$WORK/err" "unknown command 'no-such-command'"
for cmd in run test repl describe trim eval report; do
  expect_rc 0 "$F16DAMAGE" $cmd --help
  # Every option of the help is documented in docs/cli.md.
  for opt in $(grep -o -- '--[a-z][a-z-]*' "$WORK/out" | sort -u); do
    grep -qF -- "$opt" "$SRC/docs/cli.md" || fail "docs/cli.md does not mention '$cmd $opt'"
  done
done
expect_rc 2 "$F16DAMAGE" trim --altitude-m abc --airspeed-mps 150
has "$WORK/err" "--altitude-m: expected a finite number, got 'abc'"
expect_rc 2 "$F16DAMAGE" trim --bogus
has "$WORK/err" "unknown option '--bogus'"
expect_rc 2 "$F16DAMAGE" test --shard 3/2 "$SRC/tests/scenarios/suite"
expect_rc 2 "$F16DAMAGE" run
expect_rc 2 "$F16DAMAGE" run "$WORK/missing.lua"
# A full stdout is a fault, not success.
if [ -w /dev/full ]; then
  expect_rc 3 sh -c "'$F16DAMAGE' describe > /dev/full"
fi
finish
