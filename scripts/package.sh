#!/usr/bin/env bash
# Builds the Debian package and the tarball (cmake --build BUILD --target package) and checks
# them as a user's system would: the control fields and dependencies (each one must be
# installable from the configured apt sources), the file list, desktop-file-validate,
# appstreamcli validate, the MIME database, then the package unpacked into a scratch root and
# the installed motionsketch-cli run from there (--version, index and search of a motion
# library) and the installed GUI started the way its desktop entry starts it (offscreen).
#   scripts/package.sh [--build-dir DIR] [--no-build]
#     --build-dir DIR   the configured build folder (default build/, or $MOTIONSKETCH_BUILD_DIR)
#     --no-build        check the packages already in DIR instead of building them
# Exit status: 0 every check passed, 1 a check failed, 77 a tool is missing (the CTest test
# package_check reports that as skipped; scripts/setup.sh installs the tools).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${MOTIONSKETCH_BUILD_DIR:-$root/build}
do_build=1
while [ $# -gt 0 ]; do
    case $1 in
        --build-dir) build=$2; shift 2 ;;
        --no-build) do_build=0; shift ;;
        -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) echo "package: unknown argument '$1' (see --help)" >&2; exit 1 ;;
    esac
done

app_id=io.github.motionsketch.motionsketch
say() { echo "package: $*" >&2; }
fail() { echo "package: FAILED: $*" >&2; exit 1; }
skip() { echo "package: SKIPPED: $*" >&2; exit 77; }

# Tool -> the Debian package that has it.
declare -A tools=(
    [cmake]=cmake [dpkg-deb]=dpkg [dpkg-shlibdeps]=dpkg-dev [desktop-file-validate]=desktop-file-utils
    [appstreamcli]=appstream [update-mime-database]=shared-mime-info [file]=file
    [apt-cache]=apt [apt-get]=apt [tar]=tar [lintian]=lintian
)
missing=()
for t in "${!tools[@]}"; do
    command -v "$t" >/dev/null || missing+=("$t (Debian package ${tools[$t]})")
done
if [ ${#missing[@]} -gt 0 ]; then
    skip "missing $(IFS=,; echo "${missing[*]}"); scripts/setup.sh installs them"
fi

[ -f "$build/CMakeCache.txt" ] || fail "$build is not a configured build folder (run scripts/build.sh)"
build=$(cd "$build" && pwd)
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
[ -n "$version" ] || fail "no project version in $build/CMakeCache.txt"
arch=$(dpkg --print-architecture)
deb=$build/motionsketch_${version}_${arch}.deb
tgz=$build/motionsketch-${version}-Linux-$(uname -m).tar.gz

if [ "$do_build" = 1 ]; then
    rm -f "$deb" "$tgz"
    say "building the packages in $build"
    cmake --build "$build" --target package
fi
[ -f "$deb" ] || fail "$deb was not made"
[ -f "$tgz" ] || fail "$tgz was not made"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/motionsketch-package.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# --- control fields and dependencies ---------------------------------------------------------
field() { dpkg-deb -f "$deb" "$1"; }
say "$(basename "$deb"): $(field Package) $(field Version) $(field Architecture), section $(field Section), $(field Installed-Size) KiB installed"
[ "$(field Package)" = motionsketch ] || fail "Package is '$(field Package)', not motionsketch"
[ "$(field Version)" = "$version" ] || fail "Version is '$(field Version)', not $version"
[ "$(field Section)" = graphics ] || fail "Section is '$(field Section)', not graphics"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
depends=$(field Depends)
[ -n "$depends" ] || fail "no Depends (dpkg-shlibdeps found nothing?)"
say "Depends: $depends"
say "Recommends: $(field Recommends)"
for lib in libqt6core6 libqt6widgets6 libassimp5 libqt6sql6-sqlite; do
    grep -Eq "(^|, )$lib( |,|$)" <<<"$depends" || fail "Depends lacks $lib"
done

# Would `apt install ./motionsketch_*.deb` find every dependency? Each one (or one of its
# alternatives) needs a candidate version that satisfies the constraint.
shopt -s nullglob
lists=(/var/lib/apt/lists/*_Packages*)
shopt -u nullglob
[ ${#lists[@]} -gt 0 ] || say "note: the apt lists are empty (apt-get update has not run); dependencies are checked against installed packages only"
unresolved=()
IFS=, read -ra groups <<<"$depends"
for group in "${groups[@]}"; do
    ok=""
    IFS='|' read -ra alternatives <<<"$group"
    for alt in "${alternatives[@]}"; do
        read -r name constraint <<<"$(sed -E 's/^ *([^ (]+) *(\((.*)\))? *$/\1 \3/' <<<"$alt")"
        candidate=$(apt-cache policy "$name" 2>/dev/null | sed -n 's/^ *Candidate: //p')
        if [ -z "$candidate" ] || [ "$candidate" = "(none)" ]; then
            continue
        fi
        if [ -n "$constraint" ]; then
            read -r op want <<<"$constraint"
            case $op in '>=') op=ge ;; '<=') op=le ;; '>>') op=gt ;; '<<') op=lt ;; '=') op=eq ;; esac
            dpkg --compare-versions "$candidate" "$op" "$want" || continue
        fi
        say "  $name${constraint:+ ($constraint)}: candidate $candidate"
        ok=1
        break
    done
    [ -n "$ok" ] || unresolved+=("$group")
done
[ ${#unresolved[@]} -eq 0 ] || fail "no installable version of:${unresolved[*]}"
apt-get install --simulate --no-install-recommends "$deb" >"$tmp/apt-simulate.log" 2>&1 ||
    { cat "$tmp/apt-simulate.log" >&2; fail "apt-get install --simulate $deb does not resolve"; }
say "apt-get install --simulate: resolves ($(grep -c '^Inst ' "$tmp/apt-simulate.log" || true) packages to install)"

# --- file list -------------------------------------------------------------------------------
dpkg-deb --contents "$deb" | awk '{print $NF}' | sed 's#^\./#/#' >"$tmp/contents"
required=(
    /usr/bin/motionsketch /usr/bin/motionsketch-cli
    "/usr/share/applications/$app_id.desktop"
    "/usr/share/metainfo/$app_id.metainfo.xml"
    "/usr/share/mime/packages/$app_id.xml"
    "/usr/share/icons/hicolor/scalable/apps/$app_id.svg"
    /usr/share/doc/motionsketch/changelog.gz /usr/share/doc/motionsketch/copyright
    /usr/share/man/man1/motionsketch.1.gz /usr/share/man/man1/motionsketch-cli.1.gz
)
for size in 16 32 48 64 128 256; do
    required+=("/usr/share/icons/hicolor/${size}x${size}/apps/$app_id.png")
done
if [ -d "$build/demo-library" ]; then
    required+=(/usr/share/motionsketch/demo-library/)
fi
for path in "${required[@]}"; do
    grep -qxF "$path" "$tmp/contents" || fail "the .deb lacks $path"
done
# The build folder's own index of the demo (made when the app opens it there) is no part of it.
if grep -q '/\.motionsketch/' "$tmp/contents"; then
    fail "the .deb has a demo-library index folder: $(grep '/\.motionsketch/' "$tmp/contents" | head -3 | tr '\n' ' ')"
fi
if grep -v '^/usr/' "$tmp/contents" | grep -qv '^/$'; then
    fail "the .deb has files outside /usr: $(grep -v '^/usr/' "$tmp/contents" | grep -v '^/$' | head -3 | tr '\n' ' ')"
fi
say "contents: $(grep -vc '/$' "$tmp/contents") files, all ${#required[@]} expected paths present"

tar -tzf "$tgz" | sed 's#^[^/]*/##' >"$tmp/tgz-contents"
for path in bin/motionsketch bin/motionsketch-cli "share/applications/$app_id.desktop" \
            "share/metainfo/$app_id.metainfo.xml" "share/icons/hicolor/48x48/apps/$app_id.png"; do
    grep -qxF "$path" "$tmp/tgz-contents" || fail "$(basename "$tgz") lacks $path"
done
if grep -q '/\.motionsketch/' "$tmp/tgz-contents"; then
    fail "$(basename "$tgz") has a demo-library index folder"
fi
say "$(basename "$tgz"): $(grep -vc '/$' "$tmp/tgz-contents") files, executables and desktop files present"

# --- Debian's own checks --------------------------------------------------------------------
# lintian as Debian's archive would run it: no error and no warning (it dislikes running as
# root, which CI does, so that notice is dropped).
lintian --fail-on error,warning --tag-display-limit 0 "$deb" >"$tmp/lintian.log" 2>&1 ||
    { grep -v 'running with root privileges' "$tmp/lintian.log" >&2; fail "lintian $(basename "$deb")"; }
grep -v 'running with root privileges' "$tmp/lintian.log" >&2 || true
say "lintian: no errors or warnings"

# --- unpacked into a scratch root ------------------------------------------------------------
sysroot=$tmp/root
dpkg -x "$deb" "$sysroot"
for exe in motionsketch motionsketch-cli; do
    info=$(file -b "$sysroot/usr/bin/$exe")
    [[ $info == ELF*executable* ]] || fail "/usr/bin/$exe is not an ELF executable: $info"
    [[ $info == *", stripped"* ]] || fail "/usr/bin/$exe is not stripped: $info"
done

desktop=$sysroot/usr/share/applications/$app_id.desktop
desktop-file-validate "$desktop" || fail "desktop-file-validate $app_id.desktop"
say "desktop-file-validate: ok"
appstreamcli validate --no-net --no-color --pedantic "$sysroot/usr/share/metainfo/$app_id.metainfo.xml" ||
    fail "appstreamcli validate $app_id.metainfo.xml"
say "appstreamcli validate --no-net: ok"

# The MIME types compile into a database, and the desktop entry's types are the ones defined.
mkdir -p "$tmp/mime/packages"
cp "$sysroot/usr/share/mime/packages/$app_id.xml" "$tmp/mime/packages/"
XDG_DATA_HOME=$tmp update-mime-database "$tmp/mime" >"$tmp/mime.log" 2>&1 || { cat "$tmp/mime.log" >&2; fail "update-mime-database"; }
[ ! -s "$tmp/mime.log" ] || { cat "$tmp/mime.log" >&2; fail "update-mime-database warns about $app_id.xml"; }
grep -q ':application/x-motionsketch-project:\*\.msproj' "$tmp/mime/globs2" ||
    fail "the MIME database has no *.msproj glob"
mimetypes=$(sed -n 's/^MimeType=//p' "$desktop")
[ -n "$mimetypes" ] || fail "the desktop entry has no MimeType="
IFS=';' read -ra types <<<"$mimetypes"
for type in "${types[@]}"; do
    [ -z "$type" ] || grep -qxF "$type" "$tmp/mime/types" || fail "MimeType $type is not defined by $app_id.xml"
done
say "MIME: $(wc -l <"$tmp/mime/types") types defined, *.msproj globbed, MimeType= ${mimetypes%;}"

# The installed programs, with a private home so that no user settings or caches are used.
export HOME=$tmp/home XDG_CONFIG_HOME=$tmp/home/.config XDG_CACHE_HOME=$tmp/home/.cache \
    XDG_DATA_HOME=$tmp/home/.local/share
mkdir -p "$HOME"
cli=$sysroot/usr/bin/motionsketch-cli
reported=$("$cli" --version) || fail "motionsketch-cli --version exited with $?"
[ "$reported" = "motionsketch-cli $version" ] || fail "motionsketch-cli --version says '$reported'"
say "installed motionsketch-cli --version: $reported"

# A library to search: the packaged demo library, else the sample takes from ../shared.
library=""
if compgen -G "$sysroot/usr/share/motionsketch/demo-library/*.bvh" >/dev/null; then
    library=$sysroot/usr/share/motionsketch/demo-library
    example=$(compgen -G "$library/punch_*.bvh" | head -1 || true)
    [ -n "$example" ] || example=$(compgen -G "$library/*.bvh" | head -1)
else
    for samples in "${MOTIONSKETCH_DATA:-}/assimp-samples" "$root/../shared/data/assimp-samples"; do
        if [ -f "$samples/01_01.bvh" ]; then
            library=$tmp/library
            mkdir -p "$library"
            cp "$samples"/*.bvh "$library/"
            example=$library/01_01.bvh
            break
        fi
    done
fi
if [ -z "$library" ]; then
    say "note: no motion library to search (no demo library in the package, no ../shared/data); search not tried"
else
    "$cli" index --db "$library" >"$tmp/index.log" 2>&1 || { cat "$tmp/index.log" >&2; fail "installed motionsketch-cli index"; }
    say "installed motionsketch-cli index: $(tail -1 "$tmp/index.log")"
    frames=$("$cli" --json info "$example" | sed -n 's/^ *"frames": *\([0-9]*\),*$/\1/p' | head -1)
    [ -n "$frames" ] || fail "motionsketch-cli --json info $example gave no frame count"
    query=$((frames / 5)),$((frames / 2)),$((frames * 4 / 5))
    "$cli" --json search --db "$library" --example "$example" --frames "$query" --top 3 >"$tmp/search.json" 2>"$tmp/search.log" ||
        { cat "$tmp/search.log" >&2; fail "installed motionsketch-cli search --example"; }
    # The query's frames need not be keyframes, so a close neighbour may rank above the clip.
    ranked=$(sed -n 's/^ *"path": *"\(.*\)",*$/\1/p' "$tmp/search.json" | tr '\n' ' ')
    [[ " $ranked" == *" $(basename "$example") "* ]] ||
        fail "searching $(basename "$example")'s own poses did not rank it in the top 3: $ranked"
    say "installed motionsketch-cli search --example $(basename "$example") --frames $query: top 3 $ranked"
    sketch=$root/tests/data/sketches/kick.json
    if [ -f "$sketch" ]; then
        "$cli" search --db "$library" --sketch "$sketch" --top 3 >"$tmp/sketch.txt" 2>&1 ||
            { cat "$tmp/sketch.txt" >&2; fail "installed motionsketch-cli search --sketch"; }
        grep -q '^ *1\. ' "$tmp/sketch.txt" || { cat "$tmp/sketch.txt" >&2; fail "search --sketch found nothing"; }
        say "installed motionsketch-cli search --sketch kick.json:"
        sed 's/^/package:     /' "$tmp/sketch.txt" >&2
    fi
fi

# The GUI, started by its desktop entry's Exec= line (field codes dropped), on the offscreen
# platform, quitting after a second and a half.
exec_line=$(sed -n 's/^Exec=//p' "$desktop" | head -1)
read -ra argv <<<"$exec_line"
[ "${argv[0]}" = motionsketch ] || fail "Exec= runs '${argv[0]}', not motionsketch"
args=()
for a in "${argv[@]:1}"; do
    [[ $a == %? ]] || args+=("$a")
done
if QT_QPA_PLATFORM=offscreen timeout 120 "$sysroot/usr/bin/motionsketch" "${args[@]}" --quit-after 1500 \
        >"$tmp/gui.log" 2>&1; then
    say "installed motionsketch (Exec=$exec_line) started and quit cleanly"
else
    status=$?
    cat "$tmp/gui.log" >&2
    fail "installed motionsketch exited with status $status"
fi

say "all checks passed: $(basename "$deb"), $(basename "$tgz")"
