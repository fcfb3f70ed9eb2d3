#!/usr/bin/env python3
"""The speed/accuracy trade of the quality presets and knobs, against Mitsuba (docs/reference.md, "The trade"):
each variant (the four presets, and each knob moved alone from medium) marches every case of the scene set
(scene_set.py: clouds of several sizes, densities and albedos, a static one, three suns; sun and sky light), and
is placed by its mean GPU ms of the clouds' pass against its mean error without the reference's noise.
Writes OUT.csv (a row per variant and case) and, beside it in images/, the plot (mean error against mean ms, the
presets joined): --out docs/pareto writes docs/pareto.csv and docs/images/pareto.png, where the docs show it.

usage: /usr/bin/python3 tools/reference/pareto.py --sky build/bin/sky_scene --work DIR --out docs/pareto
       [--model orders|escape|octaves] [--spp SUN,SKY]
"""
import argparse
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene_set  # noqa: E402

PRESETS = ["low", "medium", "high", "ultra"]
# Each preset, and each knob moved alone from medium (as cloud_bench --knobs moves them).
VARIANTS = [(preset, ["--quality", preset]) for preset in PRESETS] + [
    ("samples 0.5", ["--samples-per-voxel", "0.5"]), ("samples 2", ["--samples-per-voxel", "2"]),
    ("samples 4", ["--samples-per-voxel", "4"]),
    ("light scale 1/4", ["--light-scale", "0.25"]), ("light scale 1", ["--light-scale", "1"]),
    ("render scale 1", ["--render-scale", "1"]), ("half resolution always", ["--full-resolution-pixels", "0"]),
    ("no jitter", ["--no-jitter"]),
    ("temporal off", ["--temporal", "1"]), ("temporal 1/16", ["--temporal", "16"]),
    ("LOD off", ["--lod-pixels-per-cell", "0"]),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sky", required=True, help="the sky_scene binary")
    parser.add_argument("--work", required=True, help="scene_set.py's folder (references kept between runs)")
    parser.add_argument("--out", required=True, help="OUT.csv is written, and the plot in images/ beside it")
    parser.add_argument("--model", choices=scene_set.MODELS, default=scene_set.MODELS[0], help="the clouds' scattering model")
    parser.add_argument("--spp", default=f"{scene_set.SUN_SPP},{scene_set.SKY_SPP}",
                        help="the references' samples per pixel, sun and sky, for those still to render (and the plot's title)")
    args = parser.parse_args()
    scene_set.configure(f"{scene_set.WIDTH}x{scene_set.HEIGHT}", args.spp)
    scene_set.prepare(args.sky, args.work)
    overrides = scene_set.model_overrides(args.model)
    rows, means = [], []
    for variant, flags in VARIANTS:
        mine = []
        for case, _, _ in scene_set.CASES:
            m = scene_set.evaluate(args.sky, args.work, case, flags, variant, overrides)
            mine.append({"variant": variant, "case": case, "clouds_ms": m["clouds_ms"], "error": m["noise_free_rmse"],
                         "bias": m["bias"], "reference_noise": m["reference_noise"]})
        rows += mine
        mean = {k: float(np.mean([r[k] for r in mine])) for k in ("clouds_ms", "error", "bias")}
        mean.update(variant=variant, worst=max(r["error"] for r in mine), low_bias=min(r["bias"] for r in mine),
                    high_bias=max(r["bias"] for r in mine))
        means.append(mean)
        print(f"pareto: {variant:16s} {mean['clouds_ms']:6.2f} ms, error {mean['error']:.3f} (worst {mean['worst']:.3f}), "
              f"bias {mean['low_bias']:.3f} to {mean['high_bias']:.3f}", flush=True)
    with open(args.out + ".csv", "w", newline="") as file:
        writer = csv.DictWriter(file, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    image = os.path.join(os.path.dirname(args.out), "images", os.path.basename(args.out) + ".png")
    os.makedirs(os.path.dirname(image) or ".", exist_ok=True)
    plot(means, image, f"{args.model} model, {len(scene_set.CASES)} scenes at {scene_set.WIDTH}x{scene_set.HEIGHT}, "
         f"sun and sky, two Mitsuba renders ({scene_set.SUN_SPP} + {scene_set.SKY_SPP} spp) each, their noise taken out")
    print(f"pareto: wrote {args.out}.csv and {image} (renders in {args.work})")


def plot(means, path, subtitle):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axes = plt.subplots(figsize=(8, 5), dpi=100)
    knobs = [m for m in means if m["variant"] not in PRESETS]
    axes.scatter([m["clouds_ms"] for m in knobs], [m["error"] for m in knobs], s=18, color="tab:gray", label="one knob from medium")
    # Knobs that barely move medium crowd around it: each label that would land on one placed before it goes a
    # line further up, with a leader to its point.
    placed = []
    for m in sorted(knobs, key=lambda m: m["error"]):
        x, y = np.log10(m["clouds_ms"]), m["error"]
        lines = sum(1 for px, py in placed if abs(px - x) < 0.08 and abs(py - y) < 0.02)
        placed.append((x, y))
        axes.annotate(m["variant"], (m["clouds_ms"], m["error"]), fontsize=7, xytext=(3, 3 + 9 * lines), textcoords="offset points",
                      arrowprops=dict(arrowstyle="-", linewidth=0.4, color="tab:gray") if lines else None)
    presets = sorted((m for m in means if m["variant"] in PRESETS), key=lambda m: m["clouds_ms"])
    axes.plot([m["clouds_ms"] for m in presets], [m["error"] for m in presets], "o-", color="tab:blue", label="presets")
    for m in presets:
        axes.annotate(m["variant"], (m["clouds_ms"], m["error"]), fontsize=8, xytext=(4, -10), textcoords="offset points",
                      color="tab:blue")
    axes.set_xscale("log")
    axes.set_xlabel("GPU ms a frame, the clouds' pass (lavapipe), mean over the scenes")
    axes.set_ylabel("relative RMSE of the cloud's radiance against Mitsuba, mean")
    axes.set_ylim(bottom=0)
    axes.set_title("Quality presets and single knobs\n" + subtitle, fontsize=9)
    axes.grid(True, which="both", linewidth=0.3)
    axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path)


if __name__ == "__main__":
    main()
