#!/usr/bin/env bash
# Builds vkclouds with AddressSanitizer and UndefinedBehaviorSanitizer into ./build-sanitize and runs the CPU tests
# and the CLI tests there (extra arguments go to both ctest runs). docs/testing.md, "Sanitizers".
#
# The CPU tests run with LeakSanitizer too. The CLI tests run the programs on lavapipe: the Vulkan loader unloads
# the driver and the layers before exit, so LeakSanitizer can only report what they keep as "<unknown module>",
# which no suppression can name narrowly; there leak detection is off, every other check (addressing, use after
# free, undefined behaviour) is on. Nothing is suppressed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVKCLOUDS_SANITIZE=ON -DVKCLOUDS_WERROR=ON
cmake --build build-sanitize --parallel "$(nproc)"
checks="abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
ASAN_OPTIONS="$checks:detect_leaks=1" ctest --test-dir build-sanitize --output-on-failure --parallel "$(nproc)" -L cpu "$@" || status=1
ASAN_OPTIONS="$checks:detect_leaks=0" ctest --test-dir build-sanitize --output-on-failure --parallel "$(nproc)" -L cli "$@" || status=1
exit $status
