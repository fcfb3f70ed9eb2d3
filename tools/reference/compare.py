#!/usr/bin/env python3
"""Compares sky_scene's clouds with a Mitsuba reference of the same dump (docs/reference.md). Prints the metrics and
writes them as JSON.

  --raw         sky_scene --out-raw of the clouds (float32 (H, W, 4): linear radiance, alpha the clouds' transmittance)
  --background  sky_scene --out-raw of the same view with --no-clouds: the cloud's own radiance is raw - alpha x it
  --reference   render_reference.py's reference_single.npy or reference_full.npy (float32 (H, W, 3))
  --transmittance (optional) render_reference.py's reference_transmittance.npy: the transmittance metric, and the
                split into thin (reference transmittance above 0.5) and thick parts

Metrics over the cloud's pixels (where either transmittance is below 0.99), on luminance (Rec. 709 weights):
relative RMSE (RMSE over the reference's mean), bias (sum over the reference's sum), each for all, thin and thick
pixels; the transmittance RMSE; speckle (the share of pixels more than 25% off the median of their 3x3 neighbours,
for the march and for the reference).
usage: python3 tools/reference/compare.py --raw R.npy --background B.npy --reference F.npy [--transmittance T.npy]
       [--json out.json]
"""
import argparse
import json
import sys

import numpy as np

LUMINANCE = np.array([0.2126, 0.7152, 0.0722])


def load(path, channels):
    image = np.load(path)
    if image.ndim != 3 or image.shape[2] < channels:
        sys.exit(f"compare: {path}: expected (H, W, {channels}+) values, got shape {image.shape}")
    return image.astype(np.float64)


def speckle(luminance, mask):
    """The share of masked pixels more than 25% off the median of their 3x3 neighbourhood (edges clamped)."""
    padded = np.pad(luminance, 1, mode="edge")
    height, width = luminance.shape
    windows = np.stack([padded[y:y + height, x:x + width] for y in range(3) for x in range(3)])
    median = np.median(windows, axis=0)
    off = np.abs(luminance - median) > 0.25 * np.maximum(median, 1e-6)
    return float(off[mask].mean()) if mask.any() else 0.0


def errors(ours, reference, mask):
    if not mask.any():
        return {"pixels": 0}
    o, r = ours[mask], reference[mask]
    return {"pixels": int(mask.sum()), "relative_rmse": float(np.sqrt(np.mean((o - r) ** 2)) / r.mean()),
            "bias": float(o.sum() / r.sum())}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--raw", required=True)
    parser.add_argument("--background", required=True)
    parser.add_argument("--reference", required=True)
    parser.add_argument("--transmittance")
    parser.add_argument("--json")
    args = parser.parse_args()
    raw, background, reference = load(args.raw, 4), load(args.background, 3), load(args.reference, 3)
    if not (raw.shape[:2] == background.shape[:2] == reference.shape[:2]):
        sys.exit(f"compare: the images differ in size: {raw.shape[:2]}, {background.shape[:2]}, {reference.shape[:2]}")
    alpha = raw[..., 3]
    ours = (raw[..., :3] - alpha[..., np.newaxis] * background[..., :3]) @ LUMINANCE
    theirs = reference[..., :3] @ LUMINANCE
    mask = alpha < 0.99
    metrics = {}
    if args.transmittance:
        transmittance = load(args.transmittance, 1)[..., 0]
        if transmittance.shape != alpha.shape:
            sys.exit(f"compare: {args.transmittance} is {transmittance.shape}, the image {alpha.shape}")
        mask |= transmittance < 0.99
        metrics["transmittance_rmse"] = float(np.sqrt(np.mean((alpha[mask] - transmittance[mask]) ** 2)))
        metrics["thin"] = errors(ours, theirs, mask & (transmittance > 0.5))
        metrics["thick"] = errors(ours, theirs, mask & (transmittance <= 0.5))
    metrics["all"] = errors(ours, theirs, mask)
    metrics["speckle"] = {"march": speckle(ours, mask), "reference": speckle(theirs, mask)}
    for part in ("all", "thin", "thick"):
        if part in metrics and metrics[part]["pixels"]:
            m = metrics[part]
            print(f"compare: {part}: {m['pixels']} pixels, relative RMSE {m['relative_rmse']:.4f}, bias {m['bias']:.4f}")
    if "transmittance_rmse" in metrics:
        print(f"compare: transmittance RMSE {metrics['transmittance_rmse']:.4f}")
    print(f"compare: speckle {metrics['speckle']['march']:.4f} (march), {metrics['speckle']['reference']:.4f} (reference)")
    if args.json:
        with open(args.json, "w") as file:
            json.dump(metrics, file, indent=2)


main()
