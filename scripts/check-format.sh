#!/bin/sh
# check-format.sh — checks the tracked C sources against the committed
# .clang-format (clang-format --dry-run -Werror); lists every file that
# differs and exits 1 if there is one. Fix a file with clang-format -i.
#   scripts/check-format.sh [FILE...]   (default: every tracked .c and .h)
set -eu
cd "$(dirname "$0")/.."
# Without clang-format: exit 77 (CTest's skip), or 2 under CI, where every
# checker must be present (F16D_REQUIRE_CHECKERS=1).
if ! command -v clang-format >/dev/null 2>&1; then
    echo "check-format: clang-format not found (apt-get install clang-format)" >&2
    [ -n "${F16D_REQUIRE_CHECKERS:-}" ] && exit 2
    exit 77
fi
if [ $# -eq 0 ]; then
    # the tracked files; outside a git checkout (a source tarball) the tree's
    if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
        set -- $(git ls-files '*.c' '*.h')
    else
        set -- $(find include src tests bench fuzz -name '*.[ch]' | sort)
    fi
fi
# one process for the whole tree; file by file only to name the ones that differ
if clang-format --dry-run -Werror "$@" >/dev/null 2>&1; then
    echo "check-format: all files formatted" >&2
    exit 0
fi
bad=0
for f in "$@"; do
    if ! clang-format --dry-run -Werror "$f" >/dev/null 2>&1; then
        echo "$f"
        bad=$((bad + 1))
    fi
done
if [ "$bad" -gt 0 ]; then
    echo "check-format: $bad file(s) differ from .clang-format (clang-format -i FILE)" >&2
    exit 1
fi
echo "check-format: all files formatted" >&2
