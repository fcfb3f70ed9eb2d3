#!/usr/bin/env bash
# Soak: long runs that must stay finite and flat. Prints numbers, asserts no time:
#   - sky_scene, headless, FRAMES frames (default 20,000) of the default cloud at 10 CA steps a second and 0.1 s a
#     frame (a step every frame): no NaN or infinity in the last frame's raw HDR image;
#   - cloudsim, STEPS CA steps (default 100,000) of a 64^3 cloud;
# and for each, the resident memory sampled every second: its value after a second, last, peak and the growth per
# 1,000 frames or steps over each half. Fails on a NaN, a crash or a growth above 64 KB per 1,000 in the second
# half (a leak of about 64 bytes a frame or step would show).
# usage: scripts/soak.sh [FRAMES [STEPS]]   (after scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-20000}
steps=${2:-100000}
out=$(mktemp -d /tmp/vkclouds_soak.XXXXXX)
trap 'rm -rf "$out"' EXIT
python=/usr/bin/python3  # Debian's, with python3-numpy
# lavapipe's worker threads each grow a malloc arena by fragmentation until it levels off (measured 2026-12-24:
# +1.5 MB over the first 30 s, flat over the next 90); with one arena that settles in the first seconds, so the
# growth left to see is the programs' own.
export MALLOC_ARENA_MAX=1

# Runs a command, sampling its VmRSS (kB) once a second into $out/$1.rss; prints its output to $out/$1.log.
sampled() {
  local name=$1
  shift
  "$@" > "$out/$name.log" 2>&1 &
  local pid=$!
  : > "$out/$name.rss"
  while kill -0 "$pid" 2>/dev/null; do
    awk '/^VmRSS/ { print $2 }' "/proc/$pid/status" >> "$out/$name.rss" 2>/dev/null || true
    sleep 1
  done
  if ! wait "$pid"; then
    tail -20 "$out/$name.log"
    echo "soak: $name failed"
    exit 1
  fi
}

# Prints the RSS samples' summary: the growth over each half of the run per 1,000 units. The first half holds the
# driver's and the allocator's settling (lavapipe: a few MB that level off); the second half must be flat: the
# run fails when it grows by more than 64 KB per 1,000 units there.
report() {
  local name=$1 units=$2 unit=$3
  "$python" - "$out/$name.rss" "$units" "$unit" "$name" <<'PY'
import sys
samples = [int(v) for v in open(sys.argv[1]).read().split()]
units, unit, name = int(sys.argv[2]), sys.argv[3], sys.argv[4]
if len(samples) < 8:
    print(f"soak: {name}: {len(samples)} RSS samples (ran under 8 s): too short to judge growth")
    sys.exit(0)
half = len(samples) // 2
per = units / (len(samples) - 1)  # units are spread evenly over the samples
first = (samples[half] - samples[1]) / (per * (half - 1)) * 1000
second = (samples[-1] - samples[half]) / (per * (len(samples) - 1 - half)) * 1000
print(f"soak: {name}: {units} {unit}s, RSS after 1 s {samples[1] / 1024:.1f} MB, last {samples[-1] / 1024:.1f} MB, "
      f"peak {max(samples) / 1024:.1f} MB; growth per 1000 {unit}s: first half {first:+.1f} kB, second half "
      f"{second:+.1f} kB ({len(samples)} samples)")
sys.exit(0 if second <= 64 else 1)
PY
}

echo "soak: sky_scene, $frames headless frames (a CA step each)"
sampled sky_scene build/bin/sky_scene --headless --width 160 --height 90 --frames "$frames" --frame-seconds 0.1 \
  --out "$out/last.png" --out-raw "$out/last.npy"
"$python" - "$out/last.npy" <<'PY'
import sys
import numpy as np
raw = np.load(sys.argv[1])
bad = np.count_nonzero(~np.isfinite(raw))
print(f"soak: the last frame's raw image: {raw.shape}, {bad} non-finite values, min {raw.min():.4f}, max {raw.max():.4f}")
sys.exit(1 if bad else 0)
PY
report sky_scene "$frames" frame

echo "soak: cloudsim, $steps CA steps at 64^3"
sampled cloudsim build/bin/cloudsim --size 64,64,64 --steps "$steps" --report-every "$(( steps / 4 > 0 ? steps / 4 : 1 ))"
grep "^step" "$out/cloudsim.log"
report cloudsim "$steps" step
