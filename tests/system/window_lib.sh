# Shared by tests/system/window_test.sh and tests/system/window_screenshot.sh: finding the
# chapter02_basic window in an X server and reading its canvas back.
fail() { echo "FAIL: $*"; exit 1; }

# The window of process pid, once it exists. By the process, not only the title: the
# window of a program that just quit can outlive it for a moment.
find_window() {
    local pid=$1 wid
    wid=$(timeout 20 xdotool search --sync --all --pid "$pid" --name "Chapter 2: Basic Raytracing" |
        head -1)
    [ -n "$wid" ] || fail "no window titled 'Chapter 2: Basic Raytracing' for process $pid"
    echo "$wid"
}

# The window's canvas: its top-left Cw x Ch pixels, where the strip is not.
canvas_shot() {
    local wid=$1 size=$2 out=$3
    import -window "$wid" full_shot.png 2>/dev/null || return 1
    convert full_shot.png -crop "$size+0+0" +repage "$out"
}

# The strip: everything below the canvas.
strip_shot() {
    local wid=$1 size=$2 out=$3
    import -window "$wid" full_shot.png 2>/dev/null || return 1
    convert full_shot.png -crop "x$(identify -format %h full_shot.png)+0+${size#*x}" +repage "$out"
}

# Waits until the canvas shows expected.png exactly.
wait_for_canvas() {
    local wid=$1 size=$2 expected=$3
    for _ in $(seq 100); do
        if canvas_shot "$wid" "$size" canvas.png &&
            [ "$(compare -metric AE "$expected" canvas.png null: 2>&1 || true)" = 0 ]; then
            return 0
        fi
        sleep 0.1
    done
    fail "the canvas does not show $expected: $(compare -metric AE "$expected" canvas.png null: 2>&1)"
}

# Waits until the strip differs from before.png.
wait_strip_change() {
    local wid=$1 size=$2 before=$3
    for _ in $(seq 50); do
        strip_shot "$wid" "$size" strip_now.png &&
            [ "$(compare -metric AE "$before" strip_now.png null: 2>&1 || true)" != 0 ] && return 0
        sleep 0.1
    done
    fail "the strip did not change"
}

wait_exit() {
    local pid=$1
    for _ in $(seq 50); do
        kill -0 "$pid" 2>/dev/null || { wait "$pid"; return $?; }
        sleep 0.1
    done
    kill "$pid"; fail "the program did not quit"
}
