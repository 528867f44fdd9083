#!/usr/bin/env bash
# Install what is missing, build, and run every test. The real motion data in ../shared/data is
# unpacked once into $MOTIONSKETCH_DATA (default ~/.cache/motionsketch-data); tests that need it
# skip with a message when it is absent. Tests that need a display get a private Xvfb.
# With MOTIONSKETCH_SANITIZE=1 (CI sets it) the suite then runs again built with AddressSanitizer,
# LeakSanitizer and UBSan, in build-asan/.
#   scripts/test.sh [ctest arguments...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh" ${MOTIONSKETCH_INTEROP:+--interop}
"$root/scripts/build.sh"
build=${MOTIONSKETCH_BUILD_DIR:-$root/build}

export MOTIONSKETCH_DATA=${MOTIONSKETCH_DATA:-$HOME/.cache/motionsketch-data}
shared="$root/../shared/data"
if [ -x "$shared/unpack.sh" ] || [ -f "$shared/unpack.sh" ]; then
    bash "$shared/unpack.sh" "$MOTIONSKETCH_DATA" >/dev/null
else
    echo "test: ../shared/data not found; tests that need real motion data will skip" >&2
fi

xvfb_pid=""
if [ -z "${DISPLAY:-}" ] && command -v Xvfb >/dev/null; then
    for n in $(seq 91 120); do
        if [ ! -e "/tmp/.X$n-lock" ]; then
            Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
            xvfb_pid=$!
            export DISPLAY=":$n"
            break
        fi
    done
    sleep 1
fi
trap '[ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true' EXIT

(cd "$build" && ctest --output-on-failure --timeout 1500 "$@")

if [ -n "${MOTIONSKETCH_SANITIZE:-}" ]; then
    echo "test: the same tests under AddressSanitizer + UBSan" >&2
    MOTIONSKETCH_BUILD_DIR="$root/build-asan" "$root/scripts/build.sh" \
        -DMOTIONSKETCH_SANITIZE=ON -DMOTIONSKETCH_BUILD_BENCHMARKS=OFF
    export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp"
    export ASAN_OPTIONS=detect_leaks=1
    (cd "$root/build-asan" && ctest --output-on-failure --timeout 1500 "$@")
fi
