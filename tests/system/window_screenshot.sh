#!/usr/bin/env bash
# Makes a screenshot of the chapter02_basic window, frame and strip included, in
# a virtual X server with a window manager:
#   tests/system/window_screenshot.sh BIN OUT.png X,Y [ARGS...]
# moves the mouse over canvas pixel (X, Y) so that the strip shows its probe. The window
# runs with --no-times, so that the picture is the same from run to run.
# docs/images/window.png is made by:
#   tests/system/window_screenshot.sh build/default/chapter02_basic/chapter02_basic docs/images/window.png 0,-150
set -euo pipefail
bin=$(realpath "$1")
out=$(realpath -m "$2")
probe=$3
shift 3
here=$(dirname "$(realpath "$0")")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cat >inside.sh <<'INSIDE'
set -euo pipefail
source "$1"
bin=$2 out=$3 x=${4%,*} y=${4#*,}
shift 4
openbox >/dev/null 2>&1 &
sleep 1
"$bin" --no-times "$@" >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
# Canvas pixel (x, y) is screen pixel (floor(Cw/2) + x, ceil(Ch/2) - 1 - y); the canvas is
# the window's top-left, and its size is the --size given (600x600 by default).
Cw=600 Ch=600
for ((i = 1; i <= $#; i++)); do
    if [ "${!i}" = --size ]; then j=$((i + 1)); Cw=${!j%x*}; Ch=${!j#*x}; fi
done
xdotool mousemove --window "$wid" $((Cw / 2 + x)) $(((Ch + 1) / 2 - 1 - y))
sleep 1
import -frame -window "$wid" "$out"
kill "$pid"
INSIDE
xvfb-run -a -s "-screen 0 1024x768x24" bash inside.sh "$here/window_lib.sh" "$bin" "$out" "$probe" "$@"
echo "wrote $out"
