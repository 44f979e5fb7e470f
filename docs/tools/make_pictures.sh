#!/usr/bin/env bash
# Renders every picture docs/tools/pictures.txt lists into docs/images/, and the
# window's screenshot docs/images/window.png, with the built program:
#   docs/tools/make_pictures.sh build/default/chapter02_basic/chapter02_basic
set -euo pipefail
bin=$(realpath "$1")
cd "$(dirname "$0")/../.."
while read -r file args; do
    case "$file" in '' | '#'*) continue ;; esac
    mark=""
    if [[ "$args" == *" mark "* ]]; then
        mark=${args##* mark }
        args=${args% mark *}
    fi
    # shellcheck disable=SC2086
    "$bin" $args -o "docs/images/$file" 2>/dev/null
    if [ -n "$mark" ]; then
        # The ring around canvas pixel (x, y): screen (floor(Cw/2) + x, ceil(Ch/2) - 1 - y).
        size=$(identify -format %wx%h "docs/images/$file")
        w=${size%x*} h=${size#*x} x=${mark%,*} y=${mark#*,}
        sx=$((w / 2 + x)) sy=$(((h + 1) / 2 - 1 - y))
        convert "docs/images/$file" -define png:exclude-chunks=date,time -fill none -stroke '#ff00ff' -strokewidth 3 \
            -draw "circle $sx,$sy $((sx + 10)),$sy" "docs/images/$file"
    fi
    echo "docs/images/$file"
done <docs/tools/pictures.txt
tests/system/window_screenshot.sh "$bin" docs/images/window.png 0,-150
