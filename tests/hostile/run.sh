#!/bin/sh
# tests/hostile/run.sh — runs every case of cases.txt (see its header for
# the format) and prints one TAP-like line per case; exits 1 if any case
# that is not marked "known:" fails. Environment (set by tests.cmake):
#   F16DAMAGE     the CLI            HOSTILE_LOAD  the C-loader harness
#   HOSTILE_DIR   this directory     WORK          a scratch directory
#   CASES         the corpus file in HOSTILE_DIR (default cases.txt)
# The 100 MB input and the tiny full tmpfs are made here, in WORK.
set -u
: "${F16DAMAGE:?}" "${HOSTILE_LOAD:?}" "${HOSTILE_DIR:?}" "${WORK:?}"
rm -rf "$WORK"
mkdir -p "$WORK/gen"
FULL="$WORK/full"
cleanup() {
    if [ -n "${mounted:-}" ]; then umount "$FULL" 2>/dev/null; fi
    rm -rf "$WORK/gen"
}
trap cleanup EXIT INT TERM

# 100 MB: a valid-looking start, then 100 MB of blanks. Never committed.
{ printf '{"events": ['; head -c 100000000 /dev/zero | tr '\0' ' '; printf ']}\n'; } \
    > "$WORK/gen/huge_100MB.json"
: > "$WORK/notdir"

# Disk full: a 64 kB tmpfs, only where we may mount (root in a container
# with CAP_SYS_ADMIN); otherwise those cases are skipped.
mounted=
mkdir -p "$FULL"
if [ "$(id -u)" = 0 ] && mount -t tmpfs -o size=64k f16d-hostile "$FULL" 2>/dev/null; then
    mounted=1
fi

pass=0 fail=0 xfail=0 xpass=0 skip=0 n=0
trim() { sed 's/^[[:space:]]*//; s/[[:space:]]*$//'; }

while IFS= read -r line; do
    case $line in '' | '#'*) continue ;; esac
    n=$((n + 1))
    file=$(printf '%s\n' "$line" | awk -F ' [|] ' '{print $1}' | trim)
    want=$(printf '%s\n' "$line" | awk -F ' [|] ' '{print $2}' | trim)
    frag=$(printf '%s\n' "$line" | awk -F ' [|] ' '{print $3}' | trim)
    cmd=$(printf '%s\n' "$line" | awk -F ' [|] ' '{print $4}' | trim)
    known=$(printf '%s\n' "$line" | awk -F ' [|] ' '{print $5}' | trim)
    case $file in
    gen:*) path="$WORK/gen/${file#gen:}" ;;
    *) path="$HOSTILE_DIR/$file" ;;
    esac
    out="$WORK/out$n"
    case $cmd in *'{full}'*)
        if [ -z "$mounted" ]; then
            skip=$((skip + 1))
            echo "ok $n - $file: $cmd # SKIP cannot mount a tmpfs here"
            continue
        fi
        rm -rf "$FULL"/* ;;
    esac
    redirect=
    case $cmd in *' > /dev/full') redirect=1; cmd=${cmd%' > /dev/full'} ;; esac
    # Expand the placeholders word by word (no word contains blanks).
    set --
    outdir=
    for w in $cmd; do
        case $w in
        f16damage) w=$F16DAMAGE ;;
        load) w=$HOSTILE_LOAD ;;
        '{}') w=$path ;;
        '{out}') w=$out; outdir=$out ;;
        '{full}') w=$FULL/o; outdir=$FULL/o ;;
        '{notdir}') w=$WORK/notdir ;;
        esac
        set -- "$@" "$w"
    done
    log="$WORK/log$n"
    if [ -n "$redirect" ]; then
        (cd "$WORK" && timeout 120 "$@" > /dev/full 2> "$log.err")
    else
        (cd "$WORK" && timeout 120 "$@" > "$log.out" 2> "$log.err")
    fi
    rc=$?
    touch "$log.out"
    why=
    if [ "$rc" -eq 124 ]; then
        why="hung (killed after 120 s)"
    elif [ "$rc" -gt 128 ]; then
        why="died by signal $((rc - 128))"
    elif [ "$rc" -ne "$want" ]; then
        why="exit $rc, expected $want"
    elif [ "$frag" != "-" ] && ! grep -qF -- "$frag" "$log.err" "$log.out"; then
        why="message lacks '$frag'"
    elif [ "$rc" -ge 2 ] && [ ! -s "$log.err" ]; then
        why="exit $rc with nothing on stderr"
    elif grep -q "INVARIANT" "$log.err"; then
        why="loader contract broken"
    elif [ -n "$outdir" ] && [ -z "$redirect" ] && [ "$rc" -ne 0 ] && [ -d "$outdir" ] &&
        [ -n "$(find "$outdir" -type f ! -name '*.incomplete' | head -n 1)" ]; then
        why="output under a final name after a failed run: $(find "$outdir" -type f ! -name '*.incomplete' | tr '\n' ' ')"
    elif [ -n "$outdir" ] && [ "$rc" -eq 0 ] && [ -z "$(find "$outdir" -name '*.csv' 2>/dev/null)" ]; then
        why="no CSV output after a successful run"
    fi
    if [ -z "$why" ]; then
        if [ -n "$known" ]; then
            xpass=$((xpass + 1))
            echo "ok $n - $file: $cmd # XPASS, fixed? drop the note '$known'"
        else
            pass=$((pass + 1))
            echo "ok $n - $file: $cmd"
        fi
    elif [ -n "$known" ]; then
        xfail=$((xfail + 1))
        echo "ok $n - $file: $cmd # XFAIL $known ($why)"
    else
        fail=$((fail + 1))
        echo "not ok $n - $file: $cmd: $why"
        sed 's/^/#   /' "$log.err" | head -n 8
    fi
done < "$HOSTILE_DIR/${CASES:-cases.txt}"

echo "# hostile: $n cases: $pass passed, $fail failed, $xfail known failures, $xpass fixed known, $skip skipped"
[ "$fail" -eq 0 ]
