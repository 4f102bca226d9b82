# f16damage repl through piped stdin: expression echo, a multi-line
# function definition, an error that does not end the session, sim:run
# from the prompt, readable tables, .help.
. "$(dirname "$0")/lib.sh"
cat > "$WORK/in.lua" <<'LUA'
1 + 2
function twice(x)
  return 2 * x
end
twice(21)
error("boom on purpose")
"still alive"
{a = 1, b = {2, 3}}
r = sim:run{until_s = 0.5}
sim:get("sim/time-sec") >= 0.5
.help
LUA
"$F16DAMAGE" repl < "$WORK/in.lua" > "$WORK/out" 2> "$WORK/err"
rc=$?
[ "$rc" -eq 3 ] || fail "piped repl with an error: exit $rc, want 3"
has "$WORK/out" "3"
has "$WORK/out" "42"
has "$WORK/err" "boom on purpose"
has "$WORK/out" "still alive"
has "$WORK/out" '{a = 1, b = {2, 3}}'
has "$WORK/out" "true"
has "$WORK/out" ".quit"
printf 'x = 1\nx + 1\n' | "$F16DAMAGE" repl > "$WORK/out2" 2>&1 || fail "clean piped session failed"
has "$WORK/out2" "2"
printf 'function f()\n' | "$F16DAMAGE" repl > /dev/null 2> "$WORK/err3"
[ $? -eq 2 ] || fail "input ending inside a statement: want exit 2"
# an error names its line of the input (each input is compiled as if it
# stood at its line: the second error is on line 4 of the session, the
# third inside a function defined on lines 6-8 and called on line 9); a
# blank line counts; a trailing comment still works
printf 'nil + 1\n\nmath.abs(\n nil + 1)\n1 + 1 -- a comment\nfunction f()\n  error("in f")\nend\nf()\n' |
  "$F16DAMAGE" repl > "$WORK/out4" 2> "$WORK/err4"
has "$WORK/err4" "stdin:1: attempt to perform arithmetic on a nil value"
has "$WORK/err4" "stdin:4: attempt to perform arithmetic on a nil value"
has "$WORK/err4" "stdin:7: in f"
has "$WORK/err4" "stdin:9: in main chunk"
hasnt "$WORK/err4" "stdin:2:"
has "$WORK/out4" "2"
# the REPL's one path base for profiles: the working directory, both ways
mkdir -p "$WORK/cwd"
(cd "$WORK/cwd" && printf 'sim:preset "WING_STRIKE_LEFT_HALF"\nsim:save_profile "p.json"\nsim:clear_profile()\nsim:load_profile "p.json"\n#sim:profile()\n' |
  "$F16DAMAGE" repl > "$WORK/out5" 2> "$WORK/err5") || fail "save then load in the REPL: $(cat "$WORK/err5")"
[ -e "$WORK/cwd/p.json" ] || fail "the REPL's save_profile did not write into the working directory"
grep -qx 2 "$WORK/out5" || fail "the REPL did not read its 2 events back"
finish
