#!/usr/bin/env bash
# Quick start: install what is missing, build, and launch MotionSketch.
# Arguments are passed to the app (for example a motion file to open).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
build=${MOTIONSKETCH_BUILD_DIR:-$root/build}
if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    # No window here: show what the app does, headless, on the built-in demo library.
    cli="$build/app/motionsketch-cli"
    demo="$build/demo-library"
    sketch="$root/tests/data/sketches/walk_then_punch.json"
    out="${MOTIONSKETCH_DEMO_OUT:-$build/demo-output}"
    echo "run: there is no display here, so the window cannot open; running the headless demo." >&2
    echo "run: the sample sketch (a walk, then a punch) searched over the demo library:" >&2
    "$cli" index --db "$demo" >/dev/null
    "$cli" search --db "$demo" --sketch "$sketch" --top 5
    mkdir -p "$out"
    echo "run: composed into one motion (a clip per segment, blended):" >&2
    "$cli" compose --db "$demo" --sketch "$sketch" --out "$out/walk_then_punch.bvh"
    echo "run: wrote $out/walk_then_punch.bvh; open it in Blender, Maya or MotionBuilder." >&2
    exit 0
fi
exec "$build/app/motionsketch" "$@"
