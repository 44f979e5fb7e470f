#!/usr/bin/env bash
# Runs the real chapter02_basic in an X server (Xvfb) and checks that its
# window's canvas is exactly what -o writes for the current view, that the
# strip below it shows the numbers and follows the mouse and the keys, that a
# click prints --probe, that G shows the clicked pixel's ray in the diagrams, that an
# edited scene reloads, that S saves, that Q, Esc, closing and signals quit, and that
# with no display it exits 1 suggesting -o.
set -euo pipefail
bin=$(realpath "$1")
memory=1 # --no-memory skips the peak-memory check (sanitizers inflate memory)
[ "${2:-}" = --no-memory ] && memory=0
here=$(dirname "$(realpath "$0")")
# An extreme scene whose variants render differently (docs/accuracy.md).
scene=$(realpath "$here/../../chapter02_basic/scenes/extreme/telephoto_1e8.scene")
for tool in xvfb-run xdotool import compare convert openbox; do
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
    grep -q -- ": chapter02_basic -o picture.png$" err.txt ||
        { echo "FAIL: no command to paste: $(cat err.txt)"; exit 1; }
    [ "$(wc -l <err.txt)" = 1 ] || { echo "FAIL: not one line: $(cat err.txt)"; exit 1; }
done

cat >inside.sh <<'INSIDE'
set -Eeuo pipefail
source "$1"
# A command that fails outside a check ends the test: say which.
trap 'echo "FAIL: line $LINENO: $BASH_COMMAND"' ERR
bin=$2 scene=$3 memory=$4 heavy=$5

title_has() {
    local wid=$1 want=$2
    for _ in $(seq 50); do
        case "$(xdotool getwindowname "$wid")" in *"$want"*) return 0 ;; esac
        sleep 0.1
    done
    fail "title '$(xdotool getwindowname "$wid")' lacks '$want'"
}

"$bin" >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
title_has "$wid" "Chapter 2: Basic Raytracing | double/book | image | Figure 2-10 | "
eval "$(xdotool getwindowgeometry --shell "$wid")"
[ "$WIDTH" = 600 ] && [ "$HEIGHT" = 740 ] || fail "window is ${WIDTH}x${HEIGHT}, not 600x740"
wait_for_canvas "$wid" 600x600 expected.png
echo "the window's canvas is the 600x600 render; the window is 600x740 with its strip"

strip_shot "$wid" 600x600 strip0.png
[ "$(convert strip0.png -format %k info:)" -gt 2 ] || fail "the strip shows no text"
xdotool mousemove --window "$wid" 300 449
wait_strip_change "$wid" 600x600 strip0.png
cp strip_now.png strip1.png
echo "the strip is there and changes when the mouse moves"

# A click prints exactly what --probe prints for that pixel: S_y = 449 is C_y = -150.
"$bin" --probe 0,-150 >probe.txt
xdotool click 1
for _ in $(seq 50); do grep -q '^  center ray ' out.txt && break; sleep 0.1; done
sed -n '/^variant /,/^  center ray /p' out.txt >clicked.txt
diff probe.txt clicked.txt >/dev/null || fail "the click printed: $(cat clicked.txt)"
echo "a click at screen (300, 449) prints --probe 0,-150"

# G: the diagram of the clicked pixel's ray, from the side, then from above, then the picture.
"$bin" --diagram side --probe 0,-150 -o diagram_side.png
"$bin" --diagram top --probe 0,-150 -o diagram_top.png
xdotool windowfocus --sync "$wid"
for shown in diagram_side diagram_top expected; do
    xdotool key g
    wait_for_canvas "$wid" 600x600 "$shown.png"
done
echo "G shows pixel (0, -150)'s ray in the side and top diagrams, then the picture again"

# A symlink that loops on itself takes the first name: S neither follows it nor stops.
ln -s chapter02_basic-1.png chapter02_basic-1.png
xdotool windowfocus --sync "$wid"
xdotool key s
for _ in $(seq 50); do grep -q "saved chapter02_basic-2.png" out.txt && break; sleep 0.1; done
grep -q "saved chapter02_basic-2.png" out.txt || fail "S did not save: $(cat out.txt err.txt)"
[ "$(compare -metric AE expected.png chapter02_basic-2.png null: 2>&1)" = 0 ] || fail "saved image differs"
[ -L chapter02_basic-1.png ] || fail "S wrote through the symlink chapter02_basic-1.png"
kill -0 "$pid" || fail "S beside a looping symlink ended the program"
echo "S saved chapter02_basic-2.png, equal to the render, past a looping symlink"

# V cycles the views; each canvas is that view's -o render, and S saves the view.
# The strip follows: the viewport view's legend is not the image's (its render time may
# well be the same, to the tenth of a millisecond the strip shows).
for view in viewport discriminant depth regions error image; do
    "$bin" --view "$view" -o "view_$view.png" 2>/dev/null
    xdotool key v
    wait_for_canvas "$wid" 600x600 "view_$view.png"
    title_has "$wid" "| double/book | $view | Figure 2-10 | "
    echo "V: the canvas shows --view $view, and the title names it"
    if [ "$view" = viewport ]; then wait_strip_change "$wid" 600x600 strip1.png; fi
done

# The time shown is the render's own: the last image render's (its line on stdout and the
# title's), against the median of three -o --time runs of the same render, within 3x + 3 ms
# (the loop's 50 ms wake-up once made a 5 ms render read 55 ms).
window_ms=$(grep '^rendered double/book image in ' out.txt | tail -1 | awk '{print $5}')
title_ms=$(xdotool getwindowname "$wid" | awk -F' [|] ' '{print $NF}' | awk '{print $1}')
file_ms=$(for _ in 1 2 3; do "$bin" -o timed.png --time; done | awk '{print $5}' | sort -g | sed -n 2p)
for shown in "$window_ms" "$title_ms"; do
    awk -v w="$shown" -v f="$file_ms" 'BEGIN { exit !(w <= 3 * f + 3 && w >= f / 3 - 3) }' ||
        fail "the window shows $shown ms for a render that -o --time times at $file_ms ms"
done
echo "the window's render time ($window_ms ms, title $title_ms) is -o --time's ($file_ms ms) within 3x + 3 ms"

xdotool key q || true # the window may be gone before the key is released
wait_exit "$pid" || fail "Q: exit status $?"
echo "Q quits with status 0"

# A narrow canvas: the window widens to 600 for the strip, the canvas stays top-left.
"$bin" --size 101x57 -o small.png
"$bin" --size 101x57 >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
eval "$(xdotool getwindowgeometry --shell "$wid")"
[ "$WIDTH" = 600 ] && [ "$HEIGHT" = 197 ] || fail "window is ${WIDTH}x${HEIGHT}, not 600x197"
wait_for_canvas "$wid" 101x57 small.png
echo "window shows the 101x57 render at its top-left"

# Resized, the canvas is shown at the largest whole factor that fits above the strip
# (here 3: 57 x 3 + 140 <= 320), nearest neighbour; a click maps back to the canvas pixel.
xdotool windowsize "$wid" 600 320
convert small.png -sample 300% small_x3.png
wait_for_canvas "$wid" 303x171 small_x3.png
"$bin" --size 101x57 --probe 0,0 >probe_small.txt
xdotool mousemove --window "$wid" 151 85 click 1
for _ in $(seq 50); do grep -q '^  center ray ' out.txt && break; sleep 0.1; done
sed -n '/^variant /,/^  center ray /p' out.txt >clicked_small.txt
diff probe_small.txt clicked_small.txt >/dev/null || fail "the scaled click printed: $(cat clicked_small.txt)"
echo "resized to 600x320, the canvas shows at factor 3, and a click at (151, 85) probes (0, 0)"
xdotool windowfocus --sync "$wid"
xdotool key Escape || true # the window may be gone before the key is released
wait_exit "$pid" || fail "Esc: exit status $?"
echo "Esc quits with status 0"

# Without a font the window still opens, with the picture alone and a one-line note.
"$bin" --size 64x64 -o small64.png
CGFS_FONT=/no/such/font.ttf "$bin" --size 64x64 >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
wait_for_canvas "$wid" 64x64 small64.png
eval "$(xdotool getwindowgeometry --shell "$wid")"
[ "$WIDTH" = 64 ] && [ "$HEIGHT" = 64 ] || fail "the fontless window is ${WIDTH}x${HEIGHT}, not 64x64"
grep -qx "chapter02_basic: note: no monospace font for the strip (tried /no/such/font.ttf; CGFS_FONT=FILE.ttf names one): the window shows the picture alone" err.txt ||
    fail "no font: $(cat err.txt)"
xdotool windowfocus --sync "$wid"
xdotool key q || true # the window may be gone before the key is released
wait_exit "$pid" || fail "Q: exit status $?"
echo "without a font the window opens 64x64, the picture alone, and says why"

# A cycles the fills of the pixel's square; each canvas is that fill's -o render.
"$bin" --size 200x200 >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
"$bin" --size 200x200 -o fill_corner.png
wait_for_canvas "$wid" 200x200 fill_corner.png
xdotool windowfocus --sync "$wid"
for fill in center 4x4 predominant average corner; do
    "$bin" --size 200x200 --fill "$fill" -o "fill_$fill.png" 2>/dev/null
    xdotool key a
    wait_for_canvas "$wid" 200x200 "fill_$fill.png"
    if [ "$fill" = corner ]; then title_has "$wid" "| double/book | image | "; else
        title_has "$wid" "| double/book | image, fill $fill | "; fi
done
echo "A: the canvas shows --fill center, 4x4, predominant, average, corner, and the title names it"
xdotool key q || true # the window may be gone before the key is released
wait_exit "$pid" || fail "Q: exit status $?"

# A canvas larger than the screen opens reduced to fit it, title and strip on the screen.
"$bin" --size 1920x1080 --view viewport >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
eval "$(xdotool getwindowgeometry --shell "$wid")"
[ "$X" -ge 0 ] && [ "$Y" -ge 0 ] && [ $((X + WIDTH)) -le 1280 ] && [ $((Y + HEIGHT)) -le 1024 ] ||
    fail "the 1920x1080 canvas's window is ${WIDTH}x${HEIGHT} at ($X, $Y), off a 1280x1024 screen"
echo "a 1920x1080 canvas opens as a ${WIDTH}x${HEIGHT} window at ($X, $Y), on the screen"
xdotool windowfocus --sync "$wid"
xdotool key q || true # the window may be gone before the key is released
wait_exit "$pid" || fail "Q: exit status $?"

# Peak memory, scaled: the window may hold at most 2.5 GB at 16384 x 16384, so
# 2.5 GB / 16 = 156 MB at 4096 x 4096 (the canvas is 50 MB of it).
if [ "$memory" = 1 ]; then
    /usr/bin/time -f %M -o rss.txt "$bin" --size 4096x4096 >out.txt 2>err.txt &
    for _ in $(seq 100); do grep -q "^rendered" out.txt && break; sleep 0.1; done
    pid=$(pgrep -P $!) # the program, not /usr/bin/time
    # (The window quits before xdotool's key release reaches it: that one may fail.)
    for _ in $(seq 20); do
        wid=$(find_window "$pid")
        xdotool windowfocus --sync "$wid" 2>/dev/null || true
        xdotool key --window "$wid" q 2>/dev/null && break
        [ -s rss.txt ] && break
        sleep 0.2
    done
    for _ in $(seq 50); do [ -s rss.txt ] && break; sleep 0.1; done
    kb=$(tail -1 rss.txt)
    [ "$kb" -le 156250 ] || fail "the 4096x4096 window peaked at $kb kB"
    echo "the 4096x4096 window peaks at $kb kB (at most 156250)"
fi

# Q during a heavy render (2,000 spheres in long double on one thread, seconds long):
# the window quits at once, and V presses meanwhile do not queue renders.
"$bin" "$heavy" --precision long-double --threads 1 >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
sleep 0.5
xdotool windowfocus --sync "$wid"
xdotool key v v v v
sleep 0.3
start=$(date +%s%3N)
xdotool key q || true # the window may be gone before the key is released
wait_exit "$pid" || fail "Q during a heavy render: exit status $?"
elapsed=$(($(date +%s%3N) - start))
[ "$elapsed" -lt 600 ] || fail "Q during a heavy render took $elapsed ms"
echo "Q during a heavy render quits in $elapsed ms (xdotool's own time included)"

# Signals: SIGTERM while the window is busy rendering, SIGINT while it waits.
"$bin" --size 6000x6000 --precision long-double --quadratic stable >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
sleep 0.5
kill -TERM "$pid"
status=0
for _ in $(seq 5); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$pid" 2>/dev/null && fail "a busy window ignored SIGTERM for half a second"
wait "$pid" || status=$?
[ "$status" = 143 ] || fail "SIGTERM: exit $status, not 143"
"$bin" --size 64x64 >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
sleep 0.3
kill -INT "$pid"
for _ in $(seq 5); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$pid" 2>/dev/null && fail "an idle window ignored SIGINT for half a second"
echo "SIGTERM quits a busy window, SIGINT an idle one, at once"

# The display connection lost mid-render (Xlib then exits): the render stops too.
"$bin" --size 6000x6000 --precision long-double --quadratic stable >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
sleep 0.5
xdotool windowkill "$wid"
for _ in $(seq 10); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$pid" 2>/dev/null && { kill -9 "$pid"; fail "a busy window outlived its display connection by a second"; }
wait "$pid" || true
echo "a busy window whose display connection dies exits within a second"

# Closing the window through a window manager (openbox closes on Alt+F4 by
# sending WM_DELETE_WINDOW) quits too.
openbox >/dev/null 2>&1 &
wm=$!
sleep 1
"$bin" --size 64x64 >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
xdotool windowactivate --sync "$wid" 2>/dev/null || xdotool windowfocus --sync "$wid"
sleep 0.5
xdotool key alt+F4 || true # the window may be gone before the key is released
wait_exit "$pid" || fail "closing the window: exit status $?"
echo "closing the window quits with status 0"
kill "$wm"

# Live controls on an extreme scene: F and P re-render with the next variant and
# the title names it. On this scene the book's formula in double is visibly wrong
# and float is refused.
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

press() {
    xdotool key "$1"
    wait_for_canvas "$wid" $size "$2"
    title_has "$wid" "| $3 |"
    echo "$1 switched to $3 and the window shows its render"
}

"$bin" "$scene" --size $size >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
wait_for_canvas "$wid" $size double_book.png
title_has "$wid" "| double/book |"
xdotool windowfocus --sync "$wid"
press f double_stable.png double/stable
press p long_double_stable.png long-double/stable
press p exact.png exact
press p double_stable.png double/stable # float cannot hold the scene: skipped
press f double_book.png double/book
xdotool key q || true # the window may be gone before the key is released
wait_exit "$pid" || fail "Q: exit status $?"

# The scene reloads as it is edited: in place, by rename, a broken edit and its fix.
version() { # a sphere at x = $1 with color $2
    printf 'viewport_size = 1 x 1\nprojection_plane_d = 1\nsphere {\n  center = (%s, 0, 4)\n  radius = 1\n  color = (%s)\n}\n' "$1" "$2"
}
version 0 "255, 0, 0" >live.scene
"$bin" live.scene --size 120x90 -o v1.png
"$bin" live.scene --size 120x90 >out.txt 2>err.txt &
pid=$!
wid=$(find_window "$pid")
wait_for_canvas "$wid" 120x90 v1.png
version 1 "0, 0, 255" >v2.scene
"$bin" v2.scene --size 120x90 -o v2.png
cat v2.scene >live.scene # rewritten in place
wait_for_canvas "$wid" 120x90 v2.png
echo "an in-place rewrite reloads"
version -1 "0, 200, 0" >v3.scene
"$bin" v3.scene --size 120x90 -o v3.png
cp v3.scene tmp.scene && mv tmp.scene live.scene # replaced by rename, as editors do
wait_for_canvas "$wid" 120x90 v3.png
echo "a rename over the file reloads"
strip_shot "$wid" 120x90 strip_good.png
printf 'viewport_size = 1 x 1\nprojection_plane_d = 1\nsphere {\n  center = (0, 0, 4\n' >live.scene
for _ in $(seq 50); do grep -q "live.scene:5:1: error: " err.txt && break; sleep 0.1; done
grep -q "live.scene:5:1: error: " err.txt || fail "a broken edit printed: $(cat err.txt)"
wait_strip_change "$wid" 120x90 strip_good.png
wait_for_canvas "$wid" 120x90 v3.png
echo "a broken edit keeps the last image and shows $(grep error: err.txt | tail -1)"
xdotool windowfocus --sync "$wid"
xdotool key v # the view survives a reload
version 0.5 "90, 90, 90" >v4.scene
"$bin" v4.scene --size 120x90 --view viewport -o v4.png
cat v4.scene >live.scene
wait_for_canvas "$wid" 120x90 v4.png
echo "fixing the file brings the image back, in the current view"
rm live.scene
sleep 0.5
version 0.5 "90, 90, 90" >live.scene
sleep 0.5
kill -0 "$pid" || fail "the window quit when its scene file was deleted"
xdotool key q || true # the window may be gone before the key is released
wait_exit "$pid" || fail "Q: exit status $?"
INSIDE

xvfb-run -a -s "-screen 0 1280x1024x24" bash inside.sh "$here/window_lib.sh" "$bin" "$scene" "$memory" \
    "$(realpath "$here/../../bench/scenes/random_2000.scene")"
echo "window test passed"
