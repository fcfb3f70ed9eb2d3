#!/usr/bin/env python3
"""tools/reference/compare.py on images whose metrics are known: a cloud of constant radiance, half of it thin and
half thick, over a grey background, against a reference half as bright with the same transmittance."""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

compare, folder = sys.argv[1], tempfile.mkdtemp(prefix="vkclouds_compare_")
height, width = 20, 30
background = np.full((height, width, 4), 0.5, dtype=np.float32)
transmittance = np.ones((height, width), dtype=np.float32)
transmittance[5:10, 5:25] = 0.8   # thin: 100 pixels
transmittance[10:15, 5:25] = 0.3  # thick: 100 pixels
cloud = np.zeros((height, width, 3), dtype=np.float32)
cloud[transmittance < 1.0] = 0.4
raw = np.concatenate([cloud + transmittance[..., None] * background[..., :3], transmittance[..., None]], axis=2)
reference = 0.5 * cloud
paths = {name: os.path.join(folder, name + ".npy") for name in ("raw", "background", "reference", "transmittance", "previous")}
# The frame before: the thick half's cloud radiance 0.1 lower (a quarter of it), the rest as now.
previous = raw.copy()
previous[10:15, 5:25, :3] -= 0.1
np.save(paths["previous"], previous)
np.save(paths["raw"], raw)
np.save(paths["background"], background)
np.save(paths["reference"], reference)
np.save(paths["transmittance"], np.repeat(transmittance[..., None], 3, axis=2))
out = os.path.join(folder, "metrics.json")
subprocess.run([sys.executable, compare, "--raw", paths["raw"], "--background", paths["background"], "--reference",
                paths["reference"], "--transmittance", paths["transmittance"], "--previous", paths["previous"], "--json", out],
               check=True)
metrics = json.load(open(out))
assert metrics["all"]["pixels"] == 200 and metrics["thin"]["pixels"] == 100 and metrics["thick"]["pixels"] == 100, metrics
for part in ("all", "thin", "thick"):
    assert abs(metrics[part]["bias"] - 2.0) < 1e-5, metrics  # twice as bright as the reference
    assert abs(metrics[part]["relative_rmse"] - 1.0) < 1e-5, metrics  # off by the reference's own value
assert metrics["transmittance_rmse"] < 1e-6, metrics
# Flat regions: only the cloud's four corners lie far from the median of their 3x3 neighbours (5 of 9 outside it).
assert abs(metrics["speckle"]["march"] - 4 / 200) < 1e-9 and metrics["speckle"]["reference"] == metrics["speckle"]["march"], metrics
# Flicker: 100 of 200 pixels changed by 0.1 of luminance (0.1 > 10% of 0.3), a mean change of 0.05 over a mean of 0.4.
assert abs(metrics["flicker"]["changed_share"] - 0.5) < 1e-9, metrics
assert abs(metrics["flicker"]["mean_change"] - 0.05 / 0.4) < 1e-5, metrics
# Two references, each off the true 0.2 by +-0.05 in a checkerboard (opposite signs): their mean is exact, and the
# noise they carry (0.05 / 0.2 = 0.25 relative) is taken out of the error: sqrt(0.2^2 - 0.05^2) / 0.2.
checker = np.where((np.indices((height, width)).sum(axis=0) % 2 == 0)[..., None], 0.05, -0.05).astype(np.float32)
inside = (transmittance < 1.0)[..., None]
np.save(paths["reference"], reference + inside * checker)
second = os.path.join(folder, "reference2.npy")
np.save(second, reference - inside * checker)
subprocess.run([sys.executable, compare, "--raw", paths["raw"], "--background", paths["background"], "--reference",
                paths["reference"], "--reference2", second, "--json", out], check=True)
noisy = json.load(open(out))["all"]
assert abs(noisy["relative_rmse"] - 1.0) < 1e-5 and abs(noisy["bias"] - 2.0) < 1e-5, noisy
assert abs(noisy["reference_noise"] - 0.25) < 1e-5, noisy
assert abs(noisy["noise_free_rmse"] - (0.2 ** 2 - 0.05 ** 2) ** 0.5 / 0.2) < 1e-5, noisy
assert metrics["nonfinite_pixels"] == 0, metrics
# A NaN and an Inf in two pixels are counted (and taken as 0 for the other metrics).
broken = raw.copy()
broken[0, 0, 1] = np.nan
broken[1, 2, 3] = np.inf
np.save(paths["raw"], broken)
subprocess.run([sys.executable, compare, "--raw", paths["raw"], "--background", paths["background"], "--json", out], check=True)
assert json.load(open(out))["nonfinite_pixels"] == 2
print("check_compare: the metrics of the synthetic cloud are as built")
