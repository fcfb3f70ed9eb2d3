#!/usr/bin/env bash
# Fuzzes the loaders with libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer (clang-14): the .npy reader,
# the scene-file reader, the cloud-description reader and the glTF loader (tests/fuzz/). Each runs for RUNS
# executions (default 10^6), or with --smoke for 30 seconds. Seeds: tests/fuzz/corpus/<target>; the corpus grows
# in build-fuzz/corpus/<target>, and an input that crashes a target is kept as build-fuzz/findings/<target>-crash-*
# (the script then fails).
#   scripts/fuzz.sh [--smoke] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
limit=(-runs="${2:-${1:-1000000}}")
if [ "${1:-}" = "--smoke" ]; then limit=(-max_total_time=30); fi
cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 > /dev/null
cmake --build build-fuzz
mkdir -p build-fuzz/findings
for target in npy scene cloud gltf; do
  mkdir -p "build-fuzz/corpus/$target"
  cp -n tests/fuzz/corpus/"$target"/* "build-fuzz/corpus/$target/"
  echo "fuzz: ${target}_fuzz ${limit[*]}"
  log="build-fuzz/$target.log"
  if ! build-fuzz/"${target}_fuzz" "${limit[@]}" -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$target-" \
      "build-fuzz/corpus/$target" > "$log" 2>&1; then
    tail -n 40 "$log"
    echo "fuzz: $target failed (inputs that crash it, if any: build-fuzz/findings/$target-*; log: $log)" >&2
    exit 1
  fi
  grep -E "^(Done|stat::number_of_executed_units)" "$log"
done
