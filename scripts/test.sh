#!/usr/bin/env bash
# Installs the dependencies, builds with warnings as errors and runs every
# test on whatever Vulkan driver is present (lavapipe in CI).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh -DVKCLOUDS_WERROR=ON
ctest --test-dir build --output-on-failure --parallel "$(nproc)" "$@"
