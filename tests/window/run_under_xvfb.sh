#!/usr/bin/env bash
# Runs a command on a virtual X display. Exits 77 (ctest: skipped) with a
# message when xvfb-run is not installed.
set -u
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "xvfb-run not found (Debian: apt install xvfb xauth): skipping the window test"
  exit 77
fi
exec xvfb-run -a -s "-screen 0 1280x800x24" "$@"
