#!/usr/bin/env python3
"""The speed/accuracy trade of the quality presets and knobs, against Mitsuba (docs/reference.md, "The trade"):
for each sun and each variant (the four presets, and each knob moved alone from medium), sky_scene renders one
simulated 64^3 cloud headless (its GPU time of the clouds' pass, its raw image, its clouds dumped), Mitsuba renders
the dumped clouds with full multiple scattering under the sun and the uniform sky the cloud's ambient term stands
for (render_reference.py --sky), and compare.py measures the relative RMSE of the cloud's radiance. No fog.
--sun-only: the sun alone on both sides (the cloud's ambient term 0, the reference without a sky).
Writes OUT.csv and OUT.png (error against GPU ms, one series a sun).

usage: /usr/bin/python3 tools/reference/pareto.py --sky build/bin/sky_scene --out docs/pareto
       [--sun-only] [--width 320 --height 180 --frames 30 --spp 256 --work DIR]
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))

# The cloud, north of the viewer (who looks north, -z), with the default optics.
CLOUD = {"grid": [64, 64, 64], "position": [-400, 1250, -800], "size": [2400, 1600, 2400], "warm_up_steps": 60}

# The sun beside the cloud, behind it (low, ahead of the viewer) and above.
SCENES = [
    ("sun beside", ["--sun-azimuth", "90", "--sun-elevation", "25"]),
    ("sun behind", ["--sun-azimuth", "0", "--sun-elevation", "12"]),
    ("sun above", ["--sun-azimuth", "135", "--sun-elevation", "70"]),
]

# Each preset, and each knob moved alone from medium (as cloud_bench --knobs moves them).
VARIANTS = [
    ("low", ["--quality", "low"]), ("medium", ["--quality", "medium"]), ("high", ["--quality", "high"]),
    ("ultra", ["--quality", "ultra"]),
    ("samples 0.5", ["--samples-per-voxel", "0.5"]), ("samples 2", ["--samples-per-voxel", "2"]),
    ("samples 4", ["--samples-per-voxel", "4"]),
    ("light scale 1/4", ["--light-scale", "0.25"]), ("light scale 1", ["--light-scale", "1"]),
    ("render scale 1", ["--render-scale", "1"]), ("no jitter", ["--no-jitter"]),
    ("temporal off", ["--temporal", "1"]), ("temporal 1/16", ["--temporal", "16"]),
    ("density radius 2", ["--density-radius", "2"]),
]


def run(command, what):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"pareto: {what} failed ({result.returncode}): {' '.join(command)}\n{result.stdout}{result.stderr}")
    return result.stdout


def compared(raw, background, reference, stem):
    """compare.py's metrics over all the cloud's pixels of `raw` (its JSON written beside `stem`)."""
    metrics_file = stem + "_metrics.json"
    run([sys.executable, os.path.join(HERE, "compare.py"), "--raw", raw, "--background", background, "--reference", reference,
         "--json", metrics_file], "the comparison of " + raw)
    with open(metrics_file) as file:
        return json.load(file)["all"]


def clouds_ms(stdout):
    """The mean GPU ms of the engine's "clouds" pass (the module's work) in sky_scene's table."""
    match = re.search(r"^clouds\s+([0-9.]+)", stdout, re.MULTILINE)
    if not match:
        sys.exit("pareto: sky_scene printed no 'clouds' timing")
    return float(match.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sky", required=True, help="the sky_scene binary")
    parser.add_argument("--out", required=True, help="OUT.csv and OUT.png are written")
    parser.add_argument("--width", type=int, default=320)
    parser.add_argument("--height", type=int, default=180)
    parser.add_argument("--frames", type=int, default=30, help="60 Hz frames before the measured one")
    parser.add_argument("--spp", type=int, default=256)
    parser.add_argument("--work", help="a folder for the renders (default: a fresh temporary one)")
    parser.add_argument("--sun-only", action="store_true", help="no sky light on either side")
    args = parser.parse_args()
    if args.width < 16 or args.height < 16 or args.frames < 2 or args.spp < 1:
        sys.exit("pareto: --width and --height at least 16, --frames at least 2, --spp at least 1")
    work = args.work or tempfile.mkdtemp(prefix="vkclouds_pareto_")
    os.makedirs(work, exist_ok=True)
    scene_file = os.path.join(work, "scene.json")
    with open(scene_file, "w") as file:
        json.dump({"sky": {"fog_density": 0}, "clouds": [dict(CLOUD, ambient=0) if args.sun_only else CLOUD]}, file)
    common = ["--headless", "--scene", scene_file, "--width", str(args.width), "--height", str(args.height), "--frames",
              str(args.frames), "--frame-seconds", str(1.0 / 60.0)]
    rows = []
    for s, (scene, scene_flags) in enumerate(SCENES):
        background = os.path.join(work, f"s{s}_background.npy")
        run([args.sky] + common + scene_flags + ["--no-clouds", "--out", os.path.join(work, "b.png"), "--out-raw", background],
            "the background")
        references = {}  # the reference of each distinct density, by its dump's density file
        for v, (variant, flags) in enumerate(VARIANTS):
            stem = os.path.join(work, f"s{s}_v{v}")
            stdout = run([args.sky] + common + scene_flags + flags + ["--out", stem + ".png", "--out-raw", stem + "_raw.npy",
                                                                      "--dump-clouds", stem + "_dump"], variant)
            with open(os.path.join(stem + "_dump", "cloud_0.npy"), "rb") as density:
                key = hash(density.read())
            if key not in references:
                sky = [] if args.sun_only else ["--sky"]
                run([sys.executable, os.path.join(HERE, "render_reference.py"), stem + "_dump", "--mode", "full", "--spp",
                     str(args.spp)] + sky, "the reference of " + variant)
                references[key] = os.path.join(stem + "_dump", "reference_full" + ("" if args.sun_only else "_sky") + ".npy")
            metrics = compared(stem + "_raw.npy", background, references[key], stem)
            rows.append({"scene": scene, "variant": variant, "clouds_ms": clouds_ms(stdout),
                         "relative_rmse": metrics["relative_rmse"], "bias": metrics["bias"]})
            print(f"pareto: {scene}, {variant}: {rows[-1]['clouds_ms']:.2f} ms, relative RMSE {metrics['relative_rmse']:.3f}, "
                  f"bias {metrics['bias']:.3f}", flush=True)
    with open(args.out + ".csv", "w", newline="") as file:
        writer = csv.DictWriter(file, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    lights = "the sun alone" if args.sun_only else "the sun and the sky"
    plot(rows, args.out + ".png", f"{args.width}x{args.height}, {lights}, Mitsuba {args.spp} spp")
    print(f"pareto: wrote {args.out}.csv and {args.out}.png (renders in {work})")


def plot(rows, path, subtitle):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axes = plt.subplots(figsize=(8, 5), dpi=100)
    presets = {"low", "medium", "high", "ultra"}
    for scene, _ in SCENES:
        mine = [r for r in rows if r["scene"] == scene]
        line = axes.scatter([r["clouds_ms"] for r in mine], [r["relative_rmse"] for r in mine], label=scene, s=18)
        chosen = sorted((r for r in mine if r["variant"] in presets), key=lambda r: r["clouds_ms"])
        axes.plot([r["clouds_ms"] for r in chosen], [r["relative_rmse"] for r in chosen], color=line.get_facecolor()[0],
                  linewidth=1)
        for r in chosen:
            axes.annotate(r["variant"], (r["clouds_ms"], r["relative_rmse"]), fontsize=7, xytext=(3, 3),
                          textcoords="offset points")
    axes.set_xscale("log")
    axes.set_xlabel("GPU ms a frame, the clouds' pass (lavapipe)")
    axes.set_ylabel("relative RMSE of the cloud's radiance against Mitsuba")
    axes.set_title("Quality presets (joined) and single knobs from medium\n" + subtitle, fontsize=10)
    axes.grid(True, which="both", linewidth=0.3)
    axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path)


if __name__ == "__main__":
    main()
