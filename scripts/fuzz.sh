#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz/ and runs each for SECONDS
# (default 60) from seed corpora made of the project's own test inputs and, when present, the
# sample data. Crashes are saved under build-fuzz/crashes/TARGET/; turn each into a test.
#   scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_bvh fuzz_asfamc fuzz_catalog fuzz_assimp fuzz_sketch fuzz_project)
"$root/scripts/setup.sh" --fuzz
build="$root/build-fuzz"
if [ ! -f "$build/build.ninja" ]; then
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DMOTIONSKETCH_FUZZ=ON -DMOTIONSKETCH_BUILD_TESTS=OFF -DMOTIONSKETCH_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build" --parallel "$(nproc)" --target "${targets[@]}" motionsketch-cli

data=${MOTIONSKETCH_DATA:-$HOME/.cache/motionsketch-data}
corpus="$build/corpus"
mkdir -p "$corpus"/{fuzz_bvh,fuzz_asfamc,fuzz_catalog,fuzz_assimp,fuzz_sketch,fuzz_project}
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export LSAN_OPTIONS=suppressions=$root/fuzz/lsan.supp
# Seeds: a small BVH of our own, its conversions, and sample files cut to size.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$root/tests/data/small.bvh" "$tmp/seed.bvh"
cp "$tmp/seed.bvh" "$corpus/fuzz_bvh/"
for f in "$data"/assimp-samples/*.bvh; do [ -f "$f" ] && head -c 20000 "$f" > "$corpus/fuzz_bvh/$(basename "$f")"; done
for s in 01 02; do
    asf="$data/cmu-asfamc/subjects/$s/$s.asf"
    amc="$data/cmu-asfamc/subjects/$s/${s}_01.amc"
    [ -f "$asf" ] && { cat "$asf"; printf '\0'; head -n 120 "$amc"; } > "$corpus/fuzz_asfamc/$s.seed"
done
mkdir -p "$tmp/lib"
cp "$tmp/seed.bvh" "$tmp/lib/a.bvh"
"$build/app/motionsketch-cli" index --db "$tmp/lib" --catalog "$tmp/catalog.sqlite" >/dev/null 2>&1 || true
[ -f "$tmp/catalog.sqlite" ] && cp "$tmp/catalog.sqlite" "$corpus/fuzz_catalog/seed.sqlite"
cp "$root"/tests/data/sketches/*.json "$corpus/fuzz_sketch/"
cp "$root"/tests/data/projects/*.msproj "$corpus/fuzz_project/"
for f in "$data"/assimp-samples/*.fbx; do [ -f "$f" ] && { printf '\0'; cat "$f"; } > "$corpus/fuzz_assimp/$(basename "$f")"; done
if "$build/app/motionsketch-cli" convert "$tmp/seed.bvh" "$tmp/seed.glb" >/dev/null 2>&1; then
    { printf '\1'; cat "$tmp/seed.glb"; } > "$corpus/fuzz_assimp/seed.glb"
fi

printf '| target | seconds | executions | crashes | slow inputs |\n|---|---|---|---|---|\n'
for t in "${targets[@]}"; do
    mkdir -p "$build/crashes/$t"
    log="$build/$t.log"
    "$build/fuzz/$t" "$corpus/$t" -max_total_time="$seconds" -max_len=65536 -timeout=20 -rss_limit_mb=4096 \
        -artifact_prefix="$build/crashes/$t/" -print_final_stats=1 >"$log" 2>&1 || true
    runs=$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$' || echo "?")
    crashes=$(find "$build/crashes/$t" -type f ! -name 'slow-unit-*' | wc -l)
    slow=$(find "$build/crashes/$t" -type f -name 'slow-unit-*' | wc -l)
    printf '| %s | %s | %s | %s | %s |\n' "$t" "$seconds" "$runs" "$crashes" "$slow"
done
