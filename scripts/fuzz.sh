#!/usr/bin/env bash
# Fuzzes the scene parser for a bounded time: builds fuzz/scene_parser_fuzz.cpp with clang's
# libFuzzer, ASan and UBSan into build-fuzz/ (its own build dir), and runs it on a copy of the
# committed corpus (tests/fuzz_corpus) for SECONDS (default 60). A crash, an exception other
# than SceneError, a slow input (> 10 s) or one using more than 2 GB stops it with the input
# saved in build-fuzz/findings/; copy it into tests/fuzz_corpus so the unit suite replays it.
#   bash scripts/fuzz.sh [SECONDS]
# Needs clang and libclang-rt-14-dev (Debian bookworm).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=build-fuzz
mkdir -p "$build/corpus" "$build/findings"
# The parser and what it calls (the state files are not read by parse_scene).
sources=(fuzz/scene_parser_fuzz.cpp $(ls src/scene/*.cpp | grep -v -e packing_state -e exact_state_json))
if [[ ! -x $build/scene_parser_fuzz ]] || [[ -n $(find "${sources[@]}" src/scene/*.h -newer "$build/scene_parser_fuzz") ]]; then
  echo "fuzz: building $build/scene_parser_fuzz" >&2
  clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -ffp-contract=off -Isrc -I/usr/include/eigen3 -DSHEARBOX_VERSION='"fuzz"' -DSHEARBOX_GIT_COMMIT='"fuzz"' \
    "${sources[@]}" -lfmt -o "$build/scene_parser_fuzz"
fi
cp -n tests/fuzz_corpus/* "$build/corpus/" 2>/dev/null || true
"$build/scene_parser_fuzz" "$build/corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=65536 -artifact_prefix="$build/findings/" -print_final_stats=1
