#!/usr/bin/env python3
"""Loads cloudsim's dumps with NumPy and checks what docs/clouds_simulation.md promises."""
import sys

import numpy as np

state = np.load(sys.argv[1])
density = np.load(sys.argv[2])
x, y, z = (int(v) for v in sys.argv[3].split(","))
assert state.dtype == np.uint8 and state.shape == (z, y, x, 5), (state.dtype, state.shape)
assert density.dtype == np.float32 and density.shape == (z, y, x), (density.dtype, density.shape)
hum, act, cld, ext, timer = (state[..., c] for c in range(5))
assert set(np.unique(state[..., :4])) <= {0, 1}
assert (density >= 0).all() and (density <= 1 + 1e-6).all()
assert cld.any(), "no cloud formed"
# Density is smoothed cld: it is positive wherever there is cloud.
assert (density[cld == 1] > 0).all()
print(f"state {state.shape} {state.dtype}, cloud fraction {cld.mean():.4f}; density {density.shape}, mean {density.mean():.4f}")
