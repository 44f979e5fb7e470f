#!/usr/bin/env bash
# Runs the real chapter02_basic in an X server (Xvfb) and checks that its
# window shows exactly the canvas that -o writes, that S saves it, that Q and
# Esc quit, and that with no display it exits 1 suggesting -o.
set -euo pipefail
bin=$(realpath "$1")
# An extreme scene whose variants render differently (docs/accuracy.md).
scene=$(realpath "$(dirname "$0")/../chapter02_basic/scenes/extreme/telephoto_1e8.scene")
for tool in xvfb-run xdotool import compare openbox; do
    command -v "$tool" >/dev/null || { echo "window test needs $tool (.ci/install-deps)"; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

"$bin" -o expected.png

# No display at all, and SDL's dummy driver: exit 1, one line that suggests -o.
for env in "env -u DISPLAY -u WAYLAND_DISPLAY" "env SDL_VIDEODRIVER=dummy"; do
    status=0
    $env "$bin" 2>err.txt || status=$?
    [ "$status" = 1 ] || { echo "FAIL: '$env chapter02_basic' exited $status, not 1"; exit 1; }
    grep -q -- "-o FILE.png" err.txt || { echo "FAIL: no -o hint: $(cat err.txt)"; exit 1; }
    [ "$(wc -l <err.txt)" = 1 ] || { echo "FAIL: not one line: $(cat err.txt)"; exit 1; }
done

cat >inside.sh <<'INSIDE'
set -euo pipefail
bin=$1
fail() { echo "FAIL: $*"; exit 1; }

# Waits for the window, then until a screenshot of it equals expected.png.
wait_for_image() {
    local wid=$1 expected=$2
    for _ in $(seq 50); do
        import -window "$wid" shot.png 2>/dev/null || true
        if [ -f shot.png ] && [ "$(compare -metric AE "$expected" shot.png null: 2>&1 || true)" = 0 ]; then
            return 0
        fi
        sleep 0.2
    done
    fail "the window does not show $expected: $(compare -metric AE "$expected" shot.png null: 2>&1)"
}

wait_exit() {
    local pid=$1
    for _ in $(seq 50); do
        kill -0 "$pid" 2>/dev/null || { wait "$pid"; return $?; }
        sleep 0.1
    done
    kill "$pid"; fail "the program did not quit"
}

"$bin" >out.txt 2>err.txt &
pid=$!
wid=$(timeout 20 xdotool search --sync --name "Chapter 2: Basic Raytracing" | head -1)
[ -n "$wid" ] || fail "no window titled 'Chapter 2: Basic Raytracing'"
title=$(xdotool getwindowname "$wid")
case "$title" in
"Computer Graphics from Scratch - Chapter 2: Basic Raytracing | double/book "*" ms"*) ;;
*) fail "title is '$title'" ;;
esac
eval "$(xdotool getwindowgeometry --shell "$wid")"
[ "$WIDTH" = 600 ] && [ "$HEIGHT" = 600 ] || fail "window is ${WIDTH}x${HEIGHT}"
wait_for_image "$wid" expected.png
echo "window shows the 600x600 render"

xdotool windowfocus --sync "$wid"
xdotool key s
for _ in $(seq 50); do grep -q "saved chapter02_basic-1.png" out.txt && break; sleep 0.1; done
grep -q "saved chapter02_basic-1.png" out.txt || fail "S did not save: $(cat out.txt err.txt)"
[ "$(compare -metric AE expected.png chapter02_basic-1.png null: 2>&1)" = 0 ] || fail "saved image differs"
echo "S saved chapter02_basic-1.png, equal to the render"

xdotool key q
wait_exit "$pid" || fail "Q: exit status $?"
echo "Q quits with status 0"

"$bin" --size 101x57 -o small.png
"$bin" --size 101x57 >out.txt 2>err.txt &
pid=$!
wid=$(timeout 20 xdotool search --sync --name "Chapter 2" | head -1)
wait_for_image "$wid" small.png
echo "window shows the 101x57 render"
xdotool windowfocus --sync "$wid"
xdotool key Escape
wait_exit "$pid" || fail "Esc: exit status $?"
echo "Esc quits with status 0"

# Closing the window through a window manager (openbox closes on Alt+F4 by
# sending WM_DELETE_WINDOW) quits too.
openbox >/dev/null 2>&1 &
wm=$!
sleep 1
"$bin" --size 64x64 >out.txt 2>err.txt &
pid=$!
wid=$(timeout 20 xdotool search --sync --name "Chapter 2" | head -1)
xdotool windowactivate --sync "$wid" 2>/dev/null || xdotool windowfocus --sync "$wid"
sleep 0.5
xdotool key alt+F4
wait_exit "$pid" || fail "closing the window: exit status $?"
echo "closing the window quits with status 0"
kill "$wm"
INSIDE

cat >>inside.sh <<'INSIDE'

# Live controls on an extreme scene: F and P re-render with the next variant,
# the title names it, and the pixel under the mouse is probed. On this scene
# the book's formula in double is visibly wrong and float is refused.
scene=$2
size=200x200
render() { "$bin" "$scene" --size $size "$@"; }
render --precision double -o double_book.png
render --precision double --quadratic stable -o double_stable.png
render --precision long-double --quadratic stable -o long_double_stable.png
render --precision exact -o exact.png
[ "$(compare -metric AE double_book.png double_stable.png null: 2>&1 || true)" != 0 ] \
    || fail "book and stable render $scene alike: the test could not see a switch"
status=0; render --precision float -o float.png 2>/dev/null || status=$?
[ "$status" = 2 ] || fail "float was not refused on $scene (status $status)"

title_has() {
    local wid=$1 want=$2
    for _ in $(seq 50); do
        case "$(xdotool getwindowname "$wid")" in *"$want"*) return 0 ;; esac
        sleep 0.1
    done
    fail "title '$(xdotool getwindowname "$wid")' lacks '$want'"
}

# Presses a key, then waits for the window to show the image and the title to name the variant.
press() {
    xdotool key "$1"
    wait_for_image "$wid" "$2"
    title_has "$wid" "| $3 "
    echo "$1 switched to $3 and the window shows its render"
}

render >out.txt 2>err.txt &
pid=$!
wid=$(timeout 20 xdotool search --sync --name "Chapter 2" | head -1)
wait_for_image "$wid" double_book.png
title_has "$wid" "| double/book "
xdotool windowfocus --sync "$wid"
press f double_stable.png double/stable
press p long_double_stable.png long-double/stable
press p exact.png exact
press p double_stable.png double/stable # float cannot hold the scene: skipped
press f double_book.png double/book
xdotool mousemove --window "$wid" 100 40
title_has "$wid" "| C = (0, 59): "
echo "the title probes the pixel under the mouse: $(xdotool getwindowname "$wid")"
xdotool key q
wait_exit "$pid" || fail "Q: exit status $?"
INSIDE

xvfb-run -a -s "-screen 0 1024x768x24" bash inside.sh "$bin" "$scene"
echo "window test passed"
