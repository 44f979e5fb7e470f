#!/usr/bin/env bash
# A reader's first experiment: edit a listing and see the change. In a copy of the
# sources, edits each of Listings 2-2 to 2-5 in turn, rebuilds the program, and checks
# that every path shows each edit: -o on 1, 2 and 3 threads, --view image, and the
# window (in Xvfb). Each edit must change the image, and every path must agree.
#   tests/system/listings_run_test.sh SOURCE_DIR [CXX_COMPILER]
set -euo pipefail
src=$(realpath "$1")
compiler=${2:-c++}
here=$(dirname "$(realpath "$0")")
source "$here/window_lib.sh"
for tool in xvfb-run xdotool import compare convert; do
    command -v "$tool" >/dev/null || fail "this test needs $tool (.ci/install-deps)"
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/src"
tar -C "$src" --exclude=./build --exclude=./.git -cf - . | tar -C "$work/src" -xf -
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCGFS_TESTS=OFF \
    -DCMAKE_CXX_COMPILER="$compiler" >/dev/null
bin=$work/build/chapter02_basic/chapter02_basic
cd "$work"

# Edit FILE: replace the one line that is exactly OLD with NEW.
edit() {
    local file=$work/src/chapter02_basic/$1 old=$2 new=$3
    [ "$(grep -cxF -- "$old" "$file")" = 1 ] || fail "$1 has no single line '$old'"
    OLD=$old NEW=$new perl -0pi -e 's/^\Q$ENV{OLD}\E$/$ENV{NEW}/m' "$file"
}

# Renders every path into step$1_*.png and checks that they agree and differ from step $2's.
check_paths() {
    local step=$1 before=$2 what=$3
    cmake --build "$work/build" --target chapter02_basic -j 2 >build.log 2>&1 ||
        { cat build.log; fail "the program does not build after $what"; }
    for threads in 1 2 3; do
        "$bin" --threads "$threads" -o "step${step}_t$threads.png"
    done
    "$bin" --view image --threads 2 -o "step${step}_view.png"
    for shot in t2 t3 view; do
        [ "$(compare -metric AE "step${step}_t1.png" "step${step}_$shot.png" null: 2>&1)" = 0 ] ||
            fail "after $what, -o ($shot) differs from -o --threads 1"
    done
    if [ -n "$before" ]; then
        [ "$(compare -metric AE "step${before}_t1.png" "step${step}_t1.png" null: 2>&1 || true)" != 0 ] ||
            fail "$what changed nothing in -o"
    fi
    xvfb-run -a -s "-screen 0 800x800x24" bash -c '
        source "$1"
        "$2" >/dev/null 2>&1 &
        pid=$!
        wid=$(find_window "$pid")
        wait_for_canvas "$wid" 600x600 "$3"
        kill "$pid"; wait "$pid" || true' _ "$here/window_lib.sh" "$bin" "step${step}_t1.png"
    echo "$what: -o on 1, 2 and 3 threads, --view image and the window all show it"
}

check_paths 0 "" "the listings as printed"
[ "$(compare -metric AE "$here/../data/golden/fig2_11_600x600.png" step0_t1.png null: 2>&1)" = 0 ] ||
    fail "the unedited copy does not render Figure 2-11"

edit render.h '            canvas.PutPixel(x, y, color);' \
    '            canvas.PutPixel(x, y, Color{color.g, color.b, color.r});'
check_paths 1 0 "an edit of Listing 2-2 (render.h: PutPixel's color)"

edit canvas_to_viewport.h '    return Vec3<T>(x * Vw / Cw, y * Vh / Ch, d);' \
    '    return Vec3<T>(-x * Vw / Cw, y * Vh / Ch, d);'
check_paths 2 1 "an edit of Listing 2-3 (canvas_to_viewport.h: V_x mirrored)"

edit trace_ray.h '        return scene.background_color;' '        return Color{0, 0, 0};'
check_paths 3 2 "an edit of Listing 2-4 (trace_ray.h: a black background)"

edit intersect_ray_sphere.h '    T r = T(sphere.radius);' '    T r = T(sphere.radius) / 2;'
check_paths 4 3 "an edit of Listing 2-5 (intersect_ray_sphere.h: half the radius)"
