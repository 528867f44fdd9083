#!/usr/bin/env bash
# The CTest test translations_complete: fails when a source string has no finished Japanese
# translation, or an English plural form is missing, naming each one.
#   scripts/check-translations.sh LUPDATE PROJECT_CMAKE GENERATE_SCRIPT TS_DIR
# LUPDATE is Qt's lupdate, PROJECT_CMAKE the lupdate project description CMake writes for
# the update_translations target (build/app/.lupdate/motionsketch_project.cmake) and
# GENERATE_SCRIPT Qt's GenerateLUpdateProject.cmake that turns it into lupdate's JSON: so the
# check reads exactly the sources the update target reads. lupdate runs on copies of the .ts
# files in a temporary folder, so the check sees strings added since the last update and
# never changes the tree. Fix a failure with
#   cmake --build build --target update_translations
# and translate the listed entries in translations/motionsketch_ja.ts.
set -euo pipefail
lupdate=$1 project_cmake=$2 generate=$3 ts_dir=$4

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"${CMAKE:-cmake}" -DIN_FILE="$project_cmake" -DOUT_FILE="$tmp/project.json" -P "$generate"
cp "$ts_dir/motionsketch_ja.ts" "$ts_dir/motionsketch_en.ts" "$tmp/"

status=0
run_lupdate() { # ts-file extra-options...
    local ts=$1
    shift
    "$lupdate" -silent -locations none -no-obsolete "$@" -project "$tmp/project.json" \
        -ts "$tmp/$ts" 2>"$tmp/warnings" || { cat "$tmp/warnings" >&2; exit 1; }
    # A tr() that lupdate cannot place (a free tr() helper, a class without Q_OBJECT or
    # Q_DECLARE_TR_FUNCTIONS) is filed under a context the program never looks up: its
    # translation would never show, so it counts as missing.
    if grep -E "lacks Q_OBJECT|Cannot invoke tr|unknown namespace/class" "$tmp/warnings" >&2; then
        echo "check-translations: lupdate cannot tell the context of the strings above" >&2
        status=1
    fi
}

# Prints "file: context: source" for each entry whose translation is unfinished or empty.
unfinished() { # ts-file
    awk -v file="$1" '
        /<name>/ { context = $0; sub(/.*<name>/, "", context); sub(/<\/name>.*/, "", context) }
        /<source>/ { source = ""; insource = 1 }
        insource { line = $0; sub(/.*<source>/, "", line); source = source (source == "" ? "" : "\\n") line
                   if ($0 ~ /<\/source>/) { sub(/<\/source>.*/, "", source); insource = 0 } }
        /<translation[^>]*type="unfinished"/ || /<translation><\/translation>/ ||
        /<numerusform><\/numerusform>/ { if (!reported) print file ": " context ": " source; reported = 1 }
        /<\/message>/ { reported = 0 }
    ' "$tmp/$1"
}

run_lupdate motionsketch_ja.ts
run_lupdate motionsketch_en.ts -pluralonly
missing=$( { unfinished motionsketch_ja.ts; unfinished motionsketch_en.ts; } )
if [ -n "$missing" ]; then
    echo "$missing"
    echo "check-translations: $(printf '%s\n' "$missing" | wc -l) string(s) without a finished" \
        "translation; run the update_translations target and translate them in translations/" >&2
    status=1
fi
# Entries whose source string is gone from the code stay in the committed files as
# "vanished" (or "obsolete"): the update target keeps them so that no one's translations are
# lost, but committed they are dead text a translator keeps reading.
for ts in motionsketch_ja.ts motionsketch_en.ts; do
    gone=$(grep -c 'type="vanished"\|type="obsolete"' "$ts_dir/$ts" || true)
    if [ "$gone" -gt 0 ]; then
        echo "check-translations: $ts keeps $gone entries whose source is gone: carry their" \
            "translations over (scripts/carry-translations.py), then clear them out" \
            "(lupdate -no-obsolete on the .ts file)" >&2
        status=1
    fi
done
total=$(grep -c "<message" "$tmp/motionsketch_ja.ts" || true)
[ $status -eq 0 ] && echo "check-translations: all $total strings translated into Japanese"
exit $status
