#!/usr/bin/env bash
# Rewrites the generated parts of docs/chapter02.md in place: each ```cpp block
# becomes the source lines its link names (the link just before it, ending in
# #Lfirst-Llast), and each block under "<!-- chapter02_basic ARGS -->" becomes
# what that command prints now ("| lines A-B" keeps lines A to B of it):
#   docs/tools/update_walk.sh build/default/chapter02_basic/chapter02_basic
# tests/docs/test_docs_map.cpp fails whenever either has gone stale.
set -euo pipefail
bin=$(realpath "$1")
cd "$(dirname "$0")/../.."
doc=docs/chapter02.md
awk -v bin="$bin" '
function emit_command(args,    first, last, n, line, cmd) {
    first = 1; last = 1000000
    if (match(args, / \| lines [0-9]+-[0-9]+$/)) {
        split(substr(args, RSTART + 9), r, "-"); first = r[1] + 0; last = r[2] + 0
        args = substr(args, 1, RSTART - 1)
    }
    cmd = bin " " args
    n = 0
    while ((cmd | getline line) > 0) { n++; if (n >= first && n <= last) print line }
    close(cmd)
}
function emit_lines(range,    path, a, b, n, line, parts) {
    path = range; sub(/#.*/, "", path); sub(/^\.\.\//, "", path)
    split(substr(range, index(range, "#L") + 2), parts, "-L"); a = parts[1] + 0; b = (parts[2] == "" ? a : parts[2] + 0)
    n = 0
    while ((getline line < path) > 0) { n++; if (n >= a && n <= b) print line }
    close(path)
}
skip { if ($0 ~ /^```/) { skip = 0; print } ; next }
/^<!-- chapter02_basic .* -->$/ { cmd = $0; sub(/^<!-- chapter02_basic /, "", cmd); sub(/ -->$/, "", cmd); print; pending_cmd = 1; next }
pending_cmd && /^```/ { print; emit_command(cmd); skip = 1; pending_cmd = 0; next }
/^```cpp$/ && range != "" { print; emit_lines(range); skip = 1; range = ""; next }
{
    if ($0 ~ /\]\(\.\.\/[^)]*#L[0-9]+(-L[0-9]+)?\)/ && $0 !~ /TEST_CASE/) {
        match($0, /\]\(\.\.\/[^)]*#L[0-9]+(-L[0-9]+)?\)/); range = substr($0, RSTART + 2, RLENGTH - 3)
    } else if ($0 != "") range = ""
    print
}
' "$doc" >"$doc.new"
mv "$doc.new" "$doc"
echo "updated $doc"
