#!/usr/bin/env bash
# Installs the built .deb with apt into a clean Debian 12 (a minimal debootstrap root, made once
# and kept) and uses it there as a new user would: motionsketch-cli --version, a search of the
# packaged demo library, and the app started the way its desktop entry starts it, on an X
# display (Xvfb inside the root), until it has shown its window. Needs root, debootstrap and
# the Debian mirror the machine's apt uses; the root's packages are fetched from there.
#   scripts/install-test.sh [--build-dir DIR] [--root DIR] [--fresh]
#     --build-dir DIR  where the .deb is (default build/; scripts/package.sh makes it)
#     --root DIR       the clean root (default ~/.cache/motionsketch-bookworm-root)
#     --fresh          make the root again (otherwise an existing one is copied and reused)
# Exit status: 0 every check passed, 1 a check failed, 77 this machine cannot run it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${MOTIONSKETCH_BUILD_DIR:-$root/build}
base=${XDG_CACHE_HOME:-$HOME/.cache}/motionsketch-bookworm-root
fresh=0
while [ $# -gt 0 ]; do
    case $1 in
        --build-dir) build=$2; shift 2 ;;
        --root) base=$2; shift 2 ;;
        --fresh) fresh=1; shift ;;
        -h|--help) sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) echo "install-test: unknown argument '$1' (see --help)" >&2; exit 1 ;;
    esac
done
say() { echo "install-test: $*" >&2; }
fail() { echo "install-test: FAILED: $*" >&2; exit 1; }
skip() { echo "install-test: SKIPPED: $*" >&2; exit 77; }

[ "$(id -u)" = 0 ] || skip "needs root (chroot, mounts)"
command -v debootstrap >/dev/null || skip "needs debootstrap (apt-get install debootstrap)"
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt" 2>/dev/null || true)
deb=$build/motionsketch_${version}_$(dpkg --print-architecture).deb
[ -n "$version" ] && [ -f "$deb" ] || fail "no package in $build (scripts/package.sh makes it)"
mirror=$(sed -n 's/^URIs: *\(http[^ ]*debian\)$/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -1)
mirror=${mirror:-http://deb.debian.org/debian}

# The clean base: debootstrap's minimal Debian 12, nothing of this project in it.
if [ "$fresh" = 1 ] || [ ! -x "$base/usr/bin/apt-get" ]; then
    rm -rf "$base"
    say "making a minimal Debian 12 in $base from $mirror"
    debootstrap --variant=minbase bookworm "$base" "$mirror" >"$base.log" 2>&1 ||
        { tail -20 "$base.log" >&2; fail "debootstrap"; }
fi

# Each run installs into a copy, so that the base stays clean.
sysroot=$(mktemp -d /tmp/motionsketch-install.XXXXXX)
cleanup() {
    for m in dev/pts dev proc sys; do umount -l "$sysroot/$m" 2>/dev/null || true; done
    rm -rf "$sysroot"
}
trap cleanup EXIT
cp -a "$base/." "$sysroot/"
mount -t proc proc "$sysroot/proc"
mount --rbind /sys "$sysroot/sys"
mount --rbind /dev "$sysroot/dev"
cp /etc/resolv.conf "$sysroot/etc/resolv.conf" 2>/dev/null || true
cp "$deb" "$sysroot/tmp/"
in_root() { chroot "$sysroot" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 "$@"; }
# What the artist runs, runs as an ordinary user: /usr is read-only to them.
as_artist() {
    chroot --userspec=artist:artist "$sysroot" /usr/bin/env -i PATH=/usr/bin:/bin \
        HOME=/home/artist LANG=C.UTF-8 "$@"
}

say "apt-get install ./$(basename "$deb") (and Xvfb to show the window on)"
in_root apt-get update -qq >/dev/null 2>&1 || fail "apt-get update in the clean root"
in_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "/tmp/$(basename "$deb")" xvfb xauth >"$sysroot/tmp/apt.log" 2>&1 ||
    { tail -30 "$sysroot/tmp/apt.log" >&2; fail "apt-get install of the package"; }
say "installed: $(in_root dpkg-query -W -f='${Package} ${Version}, ${Installed-Size} kB' motionsketch)"

in_root useradd --create-home artist || fail "useradd in the clean root"
reported=$(as_artist motionsketch-cli --version) || fail "motionsketch-cli --version"
[ "$reported" = "motionsketch-cli $version" ] || fail "motionsketch-cli --version says '$reported'"
say "motionsketch-cli --version: $reported"

# The packaged demo library, indexed by the user (the catalog goes to their cache: /usr is
# read-only to them) and searched where it is installed.
demo=/usr/share/motionsketch/demo-library
example=$demo/punch_normal.bvh
[ -f "$sysroot$example" ] || fail "the package has no demo library ($example)"
indexed=$(as_artist motionsketch-cli index --db $demo 2>&1) ||
    { echo "$indexed" >&2; fail "motionsketch-cli index of the installed demo library"; }
say "motionsketch-cli index --db $demo: $(echo "$indexed" | tail -1)"
top=$(as_artist motionsketch-cli --json search --db $demo --example $example --frames 10,30,50 \
    --top 3 2>"$sysroot/tmp/search.log" | sed -n 's/^ *"path": *"\(.*\)",*$/\1/p' | tr '\n' ' ') ||
    { cat "$sysroot/tmp/search.log" >&2; fail "motionsketch-cli search of the packaged demo library"; }
[[ $top == *punch* ]] || { cat "$sysroot/tmp/search.log" >&2; fail "searching a demo punch found no punch: $top"; }
say "motionsketch-cli search of the installed demo library by a punch: $top"

# The desktop entry's command, as a launcher runs it (its %f field codes dropped), on Xvfb.
entry=$sysroot/usr/share/applications/io.github.motionsketch.motionsketch.desktop
[ -f "$entry" ] || fail "no desktop entry installed"
exec_line=$(sed -n 's/^Exec=//p' "$entry" | head -1 | sed 's/ %[fFuU]//g')
[ -n "$exec_line" ] || fail "the desktop entry has no Exec="
as_artist sh -c "command -v ${exec_line%% *}" >/dev/null || fail "the desktop entry's ${exec_line%% *} is not on PATH"
log=$sysroot/tmp/gui.log
if as_artist xvfb-run -a -s "-screen 0 1366x768x24" env QT_QPA_PLATFORM=xcb \
    $exec_line --quit-after 8000 >"$log" 2>&1; then
    say "the desktop entry's '$exec_line' started on X and quit after 8 s; it said:"
    sed 's/^/install-test:     /' "$log" >&2
else
    cat "$log" >&2
    fail "the desktop entry's '$exec_line' did not start cleanly"
fi
if grep -Ei "could not load|cannot load|error while loading|not found" "$log" >&2; then
    fail "the app complained while starting"
fi
say "ok: $(basename "$deb") installs with apt on a clean Debian 12 and runs from its desktop entry"
