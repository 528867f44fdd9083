#!/usr/bin/env bash
# Installs the Debian 12 packages MotionSketch needs to build, test and run, and nothing else.
# Works as root or through sudo; does nothing when everything is already there.
#   scripts/setup.sh            build and run packages
#   scripts/setup.sh --interop  also Blender, the independent reader the interop tests use
#   scripts/setup.sh --fuzz     also clang and its sanitizer runtimes, for scripts/fuzz.sh
set -euo pipefail

packages=(
    cmake ninja-build g++ pkg-config
    qt6-base-dev qt6-base-dev-tools libqt6sql6-sqlite libqt6opengl6-dev
    qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-translations-l10n
    libgl-dev libgl1-mesa-dri libglx-mesa0
    libassimp-dev libeigen3-dev libxxhash-dev
    xvfb xauth xz-utils
    librsvg2-bin dpkg-dev file desktop-file-utils appstream shared-mime-info help2man lintian
    fonts-noto-cjk  # the Japanese interface needs a font with kana and kanji (and its screenshots)
)
if [[ " $* " == *" --interop "* ]]; then
    packages+=(blender python3-numpy)
fi
if [[ " $* " == *" --fuzz "* ]]; then
    packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi

echo "setup: installing ${missing[*]}" >&2
if [ "$(id -u)" -eq 0 ]; then
    as_root=()
elif command -v sudo >/dev/null; then
    as_root=(sudo)
else
    echo "setup: these packages are missing and neither root nor sudo is available: ${missing[*]}" >&2
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
