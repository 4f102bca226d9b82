# f16damage run: CSV/JSON/SVG outputs for every ready scenario and a test
# fixture; SVG well-formed with the expected series and event markers; CSV
# header made of listed properties; --set; failures leave no output.
. "$(dirname "$0")/lib.sh"
"$F16DAMAGE" describe --json | grep '"path":' | sed 's/.*"path":[^"]*"\([^"]*\)".*/\1/' \
  > "$WORK/props"
[ -s "$WORK/props" ] || fail "describe --json lists no properties"

check_outputs() { # DIR STEM
  d=$1; n=$2
  for ext in csv json svg; do
    [ -s "$d/$n.$ext" ] || fail "$n: no $d/$n.$ext"
  done
  [ -z "$(ls "$d" | grep -e '\.tmp' -e '\.incomplete')" ] || fail "$n: temporary files left in $d"
  head -1 "$d/$n.csv" | tr ',' '\n' > "$WORK/header"
  has "$WORK/header" "sim/time-sec" "$n CSV header"
  while read -r col; do
    grep -qxF -- "$col" "$WORK/props" || fail "$n: CSV column '$col' is not a listed property"
  done < "$WORK/header"
  "$XMLCHECK" "$d/$n.svg" > /dev/null || fail "$n: SVG is not well-formed"
  for s in airspeed alpha beta p q r phi theta altitude; do
    has "$d/$n.svg" "data-series=\"$s\"" "$n SVG"
  done
  has "$d/$n.json" '"events"' "$n summary"
}

F=$SRC/tests/scenarios/suite/sub/pass_damage.lua
expect_rc 0 "$F16DAMAGE" run "$F" --out "$WORK/o1"
check_outputs "$WORK/o1" pass_damage
has "$WORK/o1/pass_damage.svg" 'class="event"'
has "$WORK/out" "events fired: 1"
has "$WORK/out" "real-time factor"
has "$WORK/out" "left_tip"
expect_rc 0 "$F16DAMAGE" run "$F" --out "$WORK/o2" --set fraction=0.5 --until 1 --dt 0.01 --quiet
[ ! -s "$WORK/out" ] || fail "--quiet printed something"
has "$WORK/o2/pass_damage.json" "0.5"
expect_rc 0 "$F16DAMAGE" run "$F" --out "$WORK/o3" --no-plot --quiet
[ ! -e "$WORK/o3/pass_damage.svg" ] || fail "--no-plot wrote an SVG"
expect_rc 2 "$F16DAMAGE" run "$F" --out "$WORK/o4" --set novalue
has "$WORK/err" "--set 'novalue'"
expect_rc 1 "$F16DAMAGE" run "$SRC/tests/scenarios/suite/fail_deliberate.lua" --out "$WORK/o5"
has "$WORK/out" "FAILED"
expect_rc 2 "$F16DAMAGE" run "$SRC/tests/scenarios/bad/syntax_error.lua" --out "$WORK/o6"
expect_rc 3 "$F16DAMAGE" run "$SRC/tests/scenarios/bad/runtime_error.lua" --out "$WORK/o7"
# An output folder that cannot be created: clear error, exit 3, nothing written.
: > "$WORK/afile"
expect_rc 3 "$F16DAMAGE" run "$F" --out "$WORK/afile/sub"
has "$WORK/err" "afile"

# Every ready scenario of the repository.
for f in "$SRC"/scenarios/*.lua; do
  [ -e "$f" ] || continue
  n=$(basename "$f" .lua)
  "$F16DAMAGE" run "$f" --out "$WORK/ready/$n" --quiet > "$WORK/out" 2> "$WORK/err"
  rc=$?
  [ "$rc" -le 1 ] || { fail "run $n: exit $rc"; sed 's/^/  /' "$WORK/err" | head >&2; continue; }
  check_outputs "$WORK/ready/$n" "$n"
done
finish
