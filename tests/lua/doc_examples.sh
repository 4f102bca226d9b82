#!/bin/sh
# doc_examples.sh RUNNER DOC — extracts every ```lua block of DOC (the Lua
# API reference) into its own file in the current directory and runs each
# through the embedded, sandboxed engine (RUNNER is run_lua_test), so the
# documented examples cannot rot. Fails when any block fails, or when the
# document has no Lua block at all (a broken extraction must not pass).
set -u
runner=$1
doc=$2
rm -f doc_example_*.lua
awk '
    /^```lua[ \t]*$/ { n++; file = sprintf("doc_example_%02d.lua", n); inblock = 1
                       print "-- " FILENAME ":" NR + 1 > file; next }
    /^```/ && inblock { inblock = 0; close(file); next }
    inblock { print > file }
' "$doc"
count=0
failed=0
for f in doc_example_*.lua; do
    [ -f "$f" ] || continue
    count=$((count + 1))
    where=$(head -n 1 "$f" | sed 's/^-- //')
    if out=$("$runner" "$f" 2>&1); then
        echo "ok $count - $where"
    else
        echo "not ok $count - $where"
        printf '%s\n' "$out" | sed 's/^/#   /'
        failed=$((failed + 1))
    fi
done
if [ "$count" -eq 0 ]; then
    echo "doc_examples: no \`\`\`lua block found in $doc"
    exit 1
fi
echo "doc_examples: $count blocks, $failed failed"
[ "$failed" -eq 0 ]
