# lib.sh — helpers shared by the CLI test scripts (sourced). The tests get
# F16DAMAGE (the tool), XMLCHECK, SRC (source tree) and WORK (a scratch
# directory) from CTest.
set -u
: "${F16DAMAGE:?}" "${SRC:?}" "${WORK:?}"
rm -rf "$WORK"
mkdir -p "$WORK"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }
# expect_rc WANT CMD...: runs CMD, stdout -> $WORK/out, stderr -> $WORK/err.
expect_rc() {
  want=$1; shift
  "$@" >"$WORK/out" 2>"$WORK/err"
  got=$?
  if [ "$got" -ne "$want" ]; then
    fail "exit $got (want $want): $*"; sed 's/^/  stderr: /' "$WORK/err" | head -20 >&2
  else
    ok "exit $want: $*"
  fi
}
# has FILE TEXT [what]: FILE contains the fixed string TEXT.
has() { grep -qF -- "$2" "$1" || fail "${3:-$1} lacks '$2'"; }
hasnt() { ! grep -qF -- "$2" "$1" || fail "${3:-$1} unexpectedly has '$2'"; }
finish() {
  if [ "$failures" -ne 0 ]; then echo "$failures failure(s)" >&2; exit 1; fi
  echo "all passed"; exit 0
}
