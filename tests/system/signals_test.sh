#!/usr/bin/env bash
# The real chapter02_basic against signals, limits and impatience: SIGINT, SIGTERM
# and SIGHUP during the render and during the write remove the temporary and
# exit 130, 143, 129, leaving an existing output untouched; a file-size limit is
# a write error; bad output folders and missing displays fail before the render;
# out of memory is a message, not an abort. Pass --no-memory to skip the
# address-space limits (sanitizers reserve more address space than any limit). A
# process limit on threads is a warning, and the render goes on with fewer.
set -euo pipefail
bin=$(realpath "$1")
memory=1
[ "${2:-}" = --no-memory ] && memory=0
# --emulated (after --no-memory): the program runs in qemu-user, where long double is a
# software quad: a smaller "slow" render lasts as long.
emulated=0
[ "${3:-}" = --emulated ] && emulated=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
temporaries() { find . -maxdepth 1 -name '.cgfs-*' | wc -l; }
now_ms() { date +%s%3N; }

# The largest canvas, for what must fail before any rendering; a render of a
# second or so (long double, stable formula: slow rays); and a quick render
# with a large write (8192 x 8192, 200 MB of PPM).
big=(--size 16384x16384)
slow=(--size 4096x4096 --precision long-double --quadratic stable)
[ "$emulated" = 1 ] && slow=(--size 512x512 --precision long-double --quadratic stable)
large=(--size 8192x8192)

for sig in INT TERM HUP; do
    case $sig in INT) want=130 ;; TERM) want=143 ;; HUP) want=129 ;; esac
    for phase in render write; do
        printf 'old' >out.ppm
        if [ "$phase" = render ]; then
            "$bin" "${slow[@]}" -o out.ppm 2>err.txt &
            pid=$!
            sleep 0.3
        else
            "$bin" "${large[@]}" -o out.ppm 2>err.txt &
            pid=$!
            # The write has begun once the temporary holds bytes.
            for _ in $(seq 2000); do
                t=$(find . -maxdepth 1 -name '.cgfs-*' -size +1k | head -1)
                [ -n "$t" ] && break
                kill -0 "$pid" 2>/dev/null || break
                sleep 0.01
            done
            [ -n "$t" ] || fail "SIG$sig: never saw the write begin"
        fi
        kill -"$sig" "$pid"
        status=0
        wait "$pid" || status=$?
        [ "$status" = "$want" ] || fail "SIG$sig during the $phase: exit $status, not $want"
        [ "$(temporaries)" = 0 ] || fail "SIG$sig during the $phase: a temporary is left"
        [ "$(cat out.ppm)" = old ] || fail "SIG$sig during the $phase: out.ppm was touched"
        echo "SIG$sig during the $phase: exit $status, no temporary, out.ppm untouched"
    done
done

# A render of more than a second shows one progress line on a terminal (here the
# pseudo-terminal of script(1)), redrawn in place and cleared; none in a pipe.
script -qec "'$bin' ${slow[*]} --threads 1 -o progress.ppm" /dev/null >tty.txt
grep -q $'\rrendering  *[0-9]*%  [0-9.]* s elapsed, about [0-9.]* s left' tty.txt ||
    fail "no progress line on a terminal: $(tr '\r' '\n' <tty.txt | head -3)"
grep -q $'\r\033\[K' tty.txt || fail "the progress line was not cleared"
"$bin" "${slow[@]}" --threads 1 -o progress.ppm 2>pipe.txt
[ ! -s pipe.txt ] || fail "progress written to a pipe: $(head -c 200 pipe.txt)"
rm -f progress.ppm
echo "a long render shows progress on a terminal, and nothing in a pipe"

# A file-size limit: SIGXFSZ is ignored, the write fails with EFBIG like any write error.
status=0
prlimit --fsize=10000 "$bin" --size 200x200 -o small.ppm 2>err.txt || status=$?
[ "$status" = 1 ] || fail "file-size limit: exit $status, not 1"
grep -qx "chapter02_basic: error: small.ppm: File too large" err.txt || fail "file-size limit: $(cat err.txt)"
[ "$(temporaries)" = 0 ] && [ ! -e small.ppm ] || fail "file-size limit: a file is left"
echo "a file-size limit is a write error: exit 1, nothing left"

# Fail fast: a missing folder and a missing display, before a long render.
for case in "-o missing/out.png" ""; do
    start=$(now_ms)
    status=0
    # shellcheck disable=SC2086
    env -u DISPLAY -u WAYLAND_DISPLAY "$bin" "${big[@]}" $case 2>err.txt || status=$?
    elapsed=$(($(now_ms) - start))
    [ "$status" = 1 ] || fail "'$case': exit $status, not 1"
    [ "$elapsed" -lt 1500 ] || fail "'$case': reported after $elapsed ms, after the render"
    echo "'${case:-no display}' fails at once ($elapsed ms): $(cat err.txt)"
done

# A thread limit (RLIMIT_NPROC, which binds users other than root): a warning with the
# system's reason, and the same image from the threads that could start.
if [ "$emulated" = 1 ]; then
    echo "SKIP thread limit: qemu-user starts threads of its own, which the limit refuses"
elif [ "$(id -u)" = 0 ] && command -v setpriv >/dev/null; then
    mkdir -m 777 limited
    cp "$bin" limited/chapter02_basic
    "$bin" --size 64x64 -o limited/want.ppm
    for n in 1 3; do
        status=0
        # (LeakSanitizer's exit check needs a thread of its own: off here.)
        (cd limited && ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" setpriv --reuid=65534 \
            --regid=65534 --clear-groups prlimit --nproc=$n \
            ./chapter02_basic --threads 8 --size 64x64 -o got$n.ppm 2>err$n.txt) || status=$?
        [ "$status" = 0 ] || fail "thread limit $n: exit $status: $(cat limited/err$n.txt)"
        case $n in 1) on="this thread alone" started=0 ;; 3) on="2 threads" started=2 ;; esac
        grep -qx "chapter02_basic: warning: $started of the 8 threads asked for could start (Resource temporarily unavailable); rendering on $on" limited/err$n.txt ||
            fail "thread limit $n: $(cat limited/err$n.txt)"
        cmp -s limited/want.ppm limited/got$n.ppm || fail "thread limit $n: another image"
    done
    echo "a thread limit is a warning naming the threads that started; the image is the same"
else
    echo "SKIP thread limit: needs root to run as another user (setpriv), whom RLIMIT_NPROC binds"
fi

if [ "$memory" = 1 ]; then
    # Out of memory: a 16384 x 16384 canvas (805 MB) under a 400 MB address space.
    for out in big.ppm big.png; do
        status=0
        prlimit --as=400000000 "$bin" "${big[@]}" -o "$out" 2>err.txt || status=$?
        [ "$status" = 1 ] || fail "out of memory, $out: exit $status, not 1: $(cat err.txt)"
        grep -qx "chapter02_basic: error: out of memory for a 16384x16384 canvas" err.txt ||
            fail "out of memory: $(cat err.txt)"
        [ "$(temporaries)" = 0 ] && [ ! -e "$out" ] || fail "out of memory: a file is left"
    done
    echo "out of memory: one line, exit 1, nothing left"

    # Peak memory, scaled: at 4096 x 4096 the canvas is 50 MB; -o may hold at most
    # 1.3 GB at 16384 x 16384, so 1.3 GB / 16 = 81 MB here.
    for out in peak.ppm peak.png; do
        /usr/bin/time -f %M -o rss.txt "$bin" --size 4096x4096 -o "$out"
        kb=$(tail -1 rss.txt)
        [ "$kb" -le 81250 ] || fail "$out at 4096x4096 peaked at $kb kB"
        echo "-o $out at 4096x4096 peaks at $kb kB (at most 81250)"
    done
fi
echo "all signal, limit and memory checks passed"
