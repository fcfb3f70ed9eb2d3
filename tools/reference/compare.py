#!/usr/bin/env python3
"""Compares sky_scene's clouds with a Mitsuba reference of the same dump (docs/reference.md). Prints the metrics and
writes them as JSON.

  --raw         sky_scene --out-raw of the clouds (float32 (H, W, 4): linear radiance, alpha the clouds' transmittance)
  --background  sky_scene --out-raw of the same view with --no-clouds: the cloud's own radiance is raw - alpha x it
  --reference   render_reference.py's reference_single.npy or reference_full.npy (float32 (H, W, 3)); without it
                only the march's own metrics (speckle, flicker)
  --transmittance (optional) render_reference.py's reference_transmittance.npy: the transmittance metric, and the
                split into thin (reference transmittance above 0.5) and thick parts
  --previous    (optional) the --out-raw of the frame before --raw's, the same still view (sky_scene --frames N and
                --frames N+1): the flicker metric
  --reference2  (optional) a second reference of the same dump with another seed: the reference is then the mean of
                both, and the error is also given with the reference's own noise taken out (below)

Metrics over the cloud's pixels (where either transmittance is below 0.99), on luminance (Rec. 709 weights), and
`nonfinite_pixels`, the pixels of --raw holding a NaN or an Inf (taken as 0 for the rest):
relative RMSE (RMSE over the reference's mean), bias (sum over the reference's sum), each for all, thin and thick
pixels; the transmittance RMSE; speckle (the share of pixels more than 25% off the median of their 3x3 neighbours,
for the march and for the reference); flicker (the mean change of the cloud's luminance from the previous frame over
its mean, and the share of pixels that changed by more than 10%).
With two independent references r1, r2 (mean r), the reference's own noise, mean((r1 - r2)^2) / 4 for their mean, is
subtracted from the mean squared error: `noise_free_rmse` estimates the error against the noiseless image, and
`reference_noise` is the noise's own relative RMSE (both over r's mean).
usage: python3 tools/reference/compare.py --raw R.npy --background B.npy [--reference F.npy] [--transmittance T.npy]
       [--previous P.npy] [--reference2 F2.npy] [--json out.json]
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


def flicker(ours, previous, mask):
    """Frame-to-frame change of a still view over the masked pixels: mean |change| over the mean, and the share of
    pixels more than 10% off their value in the previous frame."""
    if not mask.any():
        return {"mean_change": 0.0, "changed_share": 0.0}
    change = np.abs(ours[mask] - previous[mask])
    return {"mean_change": float(change.mean() / max(ours[mask].mean(), 1e-12)),
            "changed_share": float((change > 0.1 * np.maximum(np.abs(previous[mask]), 1e-6)).mean())}


def errors(ours, reference, mask, second=None):
    """Relative RMSE and bias over the masked pixels; with a `second` reference, against the mean of both, with the
    noise they share taken out."""
    if not mask.any():
        return {"pixels": 0}
    o, r = ours[mask], reference[mask]
    if second is None:
        return {"pixels": int(mask.sum()), "relative_rmse": float(np.sqrt(np.mean((o - r) ** 2)) / r.mean()),
                "bias": float(o.sum() / r.sum())}
    r2 = second[mask]
    mean = 0.5 * (r + r2)
    noise = np.mean((r - r2) ** 2) / 4.0
    error = np.mean((o - mean) ** 2)
    return {"pixels": int(mask.sum()), "relative_rmse": float(np.sqrt(error) / mean.mean()), "bias": float(o.sum() / mean.sum()),
            "noise_free_rmse": float(np.sqrt(max(error - noise, 0.0)) / mean.mean()),
            "reference_noise": float(np.sqrt(noise) / mean.mean())}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--raw", required=True)
    parser.add_argument("--background", required=True)
    parser.add_argument("--reference")
    parser.add_argument("--transmittance")
    parser.add_argument("--previous")
    parser.add_argument("--reference2")
    parser.add_argument("--json")
    args = parser.parse_args()
    raw, background = load(args.raw, 4), load(args.background, 3)
    reference = load(args.reference, 3) if args.reference else None
    if args.reference2 and reference is None:
        sys.exit("compare: --reference2 needs --reference")
    second = load(args.reference2, 3) if args.reference2 else None
    shapes = [raw.shape[:2], background.shape[:2]] + [r.shape[:2] for r in (reference, second) if r is not None]
    if any(shape != shapes[0] for shape in shapes):
        sys.exit(f"compare: the images differ in size: {', '.join(str(shape) for shape in shapes)}")
    nonfinite = int((~np.isfinite(raw)).any(axis=2).sum())  # pixels with a NaN or Inf anywhere
    raw = np.nan_to_num(raw, nan=0.0, posinf=0.0, neginf=0.0)
    alpha = raw[..., 3]
    ours = (raw[..., :3] - alpha[..., np.newaxis] * background[..., :3]) @ LUMINANCE
    mask = alpha < 0.99
    metrics = {"nonfinite_pixels": nonfinite}
    if nonfinite:
        print(f"compare: {nonfinite} pixels of {args.raw} hold a NaN or an Inf (counted as 0)")
    if reference is None and args.transmittance:
        sys.exit("compare: --transmittance needs --reference")
    theirs = reference[..., :3] @ LUMINANCE if reference is not None else None
    theirs2 = second[..., :3] @ LUMINANCE if second is not None else None
    if args.transmittance:
        transmittance = load(args.transmittance, 1)[..., 0]
        if transmittance.shape != alpha.shape:
            sys.exit(f"compare: {args.transmittance} is {transmittance.shape}, the image {alpha.shape}")
        mask |= transmittance < 0.99
        metrics["transmittance_rmse"] = float(np.sqrt(np.mean((alpha[mask] - transmittance[mask]) ** 2)))
        metrics["thin"] = errors(ours, theirs, mask & (transmittance > 0.5), theirs2)
        metrics["thick"] = errors(ours, theirs, mask & (transmittance <= 0.5), theirs2)
    if theirs is not None:
        metrics["all"] = errors(ours, theirs, mask, theirs2)
    metrics["speckle"] = {"march": speckle(ours, mask)}
    if theirs is not None:
        metrics["speckle"]["reference"] = speckle(theirs, mask)
    if args.previous:
        before = load(args.previous, 4)
        if before.shape != raw.shape:
            sys.exit(f"compare: {args.previous} is {before.shape}, --raw {raw.shape}")
        metrics["flicker"] = flicker(ours, (before[..., :3] - before[..., 3:4] * background[..., :3]) @ LUMINANCE, mask)
    for part in ("all", "thin", "thick"):
        if part in metrics and metrics[part]["pixels"]:
            m = metrics[part]
            noise = (f" (without the reference's noise {m['noise_free_rmse']:.4f}; its noise {m['reference_noise']:.4f})"
                     if "noise_free_rmse" in m else "")
            print(f"compare: {part}: {m['pixels']} pixels, relative RMSE {m['relative_rmse']:.4f}{noise}, bias {m['bias']:.4f}")
    if "transmittance_rmse" in metrics:
        print(f"compare: transmittance RMSE {metrics['transmittance_rmse']:.4f}")
    print(f"compare: speckle {metrics['speckle']['march']:.4f} (march)" +
          (f", {metrics['speckle']['reference']:.4f} (reference)" if theirs is not None else ""))
    if "flicker" in metrics:
        print(f"compare: flicker {metrics['flicker']['mean_change']:.4f} (mean change over mean), "
              f"{metrics['flicker']['changed_share']:.4f} of the pixels changed by more than 10%")
    if args.json:
        with open(args.json, "w") as file:
            json.dump(metrics, file, indent=2)


if __name__ == "__main__":
    main()
