#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the sky scene: a window when a
# display is available, otherwise it writes sky.png. Arguments go to sky_scene.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
exec build/bin/sky_scene "$@"
