#!/usr/bin/env python3
"""Reads what `sky_scene --dump-clouds DIR` wrote and checks what tools/reference/ relies on (docs/reference.md)."""
import json
import math
import os
import sys

import numpy as np

folder, grid = sys.argv[1], [int(v) for v in sys.argv[2].split(",")]
reference = json.load(open(os.path.join(folder, "reference.json")))
assert reference["width"] == 64 and reference["height"] == 40, reference
assert abs(math.hypot(*reference["camera"]["forward"]) - 1.0) < 1e-5
assert abs(math.hypot(*reference["sun"]["to_sun"]) - 1.0) < 1e-5
assert all(e > 0 for e in reference["sun"]["irradiance"])
assert len(reference["sky"]["radiance"]) == 3 and all(0 < r < 10 for r in reference["sky"]["radiance"]), reference["sky"]
(cloud,) = reference["clouds"]
density = np.load(os.path.join(folder, cloud["density"]))
assert density.dtype == np.float32 and density.shape == tuple(reversed(grid)), density.shape
assert 0.0 <= density.min() and density.max() <= 1.0 and density.max() > 0.0
assert all(s > 0 for s in cloud["box_size"]) and cloud["extinction"] > 0
print(f"reference dump: {density.shape} density, max {density.max():.3f}, box {cloud['box_min']} + {cloud['box_size']}")
