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
  build-fuzz/"${target}_fuzz" "${limit[@]}" -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$target-" \
    "build-fuzz/corpus/$target" 2>&1 | grep -E "^(Done|stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY)" || true
  if ls build-fuzz/findings/"$target"-* > /dev/null 2>&1; then
    echo "fuzz: $target found inputs that crash it: build-fuzz/findings/$target-*" >&2
    exit 1
  fi
done
