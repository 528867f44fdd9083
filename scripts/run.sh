#!/usr/bin/env bash
# Quick start: install what is missing, build, and launch MotionSketch.
# Arguments are passed to the app (for example a motion file to open).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
build=${MOTIONSKETCH_BUILD_DIR:-$root/build}
if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    echo "run: there is no display here, so the window cannot open. The command-line tool works:" >&2
    "$build/app/motionsketch-cli" --help || true
    sample="$root/../shared/data/assimp-samples/01_01.bvh"
    if [ -f "$sample" ]; then
        echo "run: for example, motionsketch-cli info $sample" >&2
        "$build/app/motionsketch-cli" info "$sample"
    fi
    exit 0
fi
exec "$build/app/motionsketch" "$@"
