#!/bin/sh
# builtin_default.sh F16DAMAGE WORKDIR — `f16damage` with no arguments, in
# a directory without scenarios/, runs the default scenario built into the
# binary: exit 0 and the three outputs under out/default/.
set -eu
bin=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
cd "$work"
"$bin" > stdout.txt 2> stderr.txt || { echo "exit $?" >&2; cat stderr.txt >&2; exit 1; }
for f in out/default/default.csv out/default/default.json out/default/default.svg; do
    test -s "$f" || { echo "missing $f" >&2; exit 1; }
done
grep -q "expectations: .* passed" stdout.txt || { echo "no expectations line" >&2; exit 1; }
echo "built-in default scenario: ok"
