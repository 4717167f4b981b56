#!/usr/bin/env bash
# Builds the libFuzzer target tests/fuzz/fuzz_scene_loader.cpp (clang, ASan + UBSan) in
# build-fuzz/ and runs it for a bounded time:
#   bash tests/runners/fuzz.sh [SECONDS (default 60)] [more libFuzzer flags]
# The corpus grows in build-fuzz/corpus, seeded from scenes/ and tests/data/ (bad inputs
# included). A crash, leak, timeout or out-of-memory leaves its input in build-fuzz/crashes/
# and makes this script fail; copy it to tests/data/bad/ with an expected message (see
# tests/robustness/) once it is fixed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
seconds="${1:-60}"
shift || true
build="$root/build-fuzz"
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ is needed (apt-get install clang)" >&2; exit 2; }
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DOBSCURA_FUZZ=ON -DOBSCURA_BUILD_TESTS=OFF -DOBSCURA_BUILD_VIEWER=OFF >/dev/null
cmake --build "$build" --target fuzz_scene_loader -j"${OBSCURA_FUZZ_BUILD_JOBS:-2}"

# Seeds: every scene and test file. URIs resolve inside a copy of their folders, so the
# seeds' textures and .bin files load as they do for a user.
seeds="$build/seeds" files="$build/fuzz-root"
rm -rf "$seeds" "$files"
mkdir -p "$seeds" "$files" "$build/corpus" "$build/crashes"
cp -r "$root/scenes/." "$files/"
[ -d "$root/tests/data" ] && cp -r "$root/tests/data/." "$files/"
find "$root/scenes" "$root/tests/data" -type f \( -name '*.gltf' -o -name '*.glb' \) 2>/dev/null |
  while read -r f; do cp "$f" "$seeds/$(echo "${f#$root/}" | tr '/' '_')"; done

before=$(ls "$build/crashes" | wc -l)
status=0
OBSCURA_FUZZ_FOLDER="$files" ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
  "$build/bin/fuzz_scene_loader" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -max_len="${OBSCURA_FUZZ_MAX_LEN:-65536}" \
  -dict="$root/tests/fuzz/gltf.dict" -artifact_prefix="$build/crashes/" -print_final_stats=1 "$@" \
  "$build/corpus" "$seeds" || status=$?
after=$(ls "$build/crashes" | wc -l)
if [ "$status" -ne 0 ] || [ "$after" -ne "$before" ]; then
  echo "fuzz.sh: the fuzzer found a problem (exit $status); inputs in $build/crashes:" >&2
  ls -l "$build/crashes" >&2
  exit 1
fi
echo "fuzz.sh: ${seconds}s without a crash; corpus $(ls "$build/corpus" | wc -l) inputs"
