#!/usr/bin/env bash
# sky_scene --density renders a static volume: no CA pass runs, and the raw
# HDR image and the light volume come out as NumPy files with sane values.
# usage: check_static_density.sh SKY_SCENE PYTHON DENSITY.npy OUT_DIR
set -eu
sky=$1 python=$2 density=$3 out=$4
mkdir -p "$out"
log=$("$sky" --headless --validation --width 64 --height 40 --frames 3 --density "$density" \
      --out "$out/static.png" --out-raw "$out/static_raw.npy" --dump-light "$out/static_light.npy" 2>&1)
printf '%s\n' "$log"
if printf '%s\n' "$log" | grep -qE "ca step|density smooth"; then
  echo "check_static_density: a static density must add no CA or smoothing pass"
  exit 1
fi
printf '%s\n' "$log" | grep -q "validation: 0 error(s), 0 warning(s)"
"$python" - "$out/static_raw.npy" "$out/static_light.npy" <<'PY'
import sys
import numpy as np
raw = np.load(sys.argv[1]); light = np.load(sys.argv[2])
assert raw.dtype == np.float32 and raw.shape == (40, 64, 4), raw.shape
assert np.isfinite(raw).all() and (raw[..., :3] >= 0).all()
assert light.dtype == np.float32 and light.ndim == 3 and np.isfinite(light).all()
assert (light >= 0).all() and (light <= 1).all(), (light.min(), light.max())
print(f"raw HDR {raw.shape}, max {raw[..., :3].max():.3f}; light {light.shape} in [{light.min():.3f}, {light.max():.3f}]")
PY
