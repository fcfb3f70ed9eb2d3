#!/usr/bin/env bash
# Installs the dependencies, builds with warnings as errors and runs every
# test on whatever Vulkan driver is present (lavapipe in CI).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh -DVKCLOUDS_WERROR=ON
# A failed test runs once more (both attempts are printed): a GPU test process has crashed in lavapipe's device
# teardown once in several hundred runs on this machine, after its test had passed (docs/testing.md).
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --repeat until-pass:2 "$@"
# The loaders' fuzz targets, 30 seconds each (scripts/fuzz.sh runs 10^6 executions each; docs/testing.md).
scripts/fuzz.sh --smoke
