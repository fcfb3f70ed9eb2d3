#!/usr/bin/env python3
"""The multiple-scattering octaves' parameters (attenuation a, contribution b, eccentricity c; docs/clouds_rendering.md)
against Mitsuba: for each setting, the medium preset's march of two clouds (pareto.py's 64^3 cloud under its three
suns, and a denser 48x40x48 cloud under two others, held out of any fit) against full multiple scattering under the
sun and the sky (256 spp; each reference rendered once). Prints relative RMSE / bias per cloud and sun.

usage: /usr/bin/python3 tools/reference/octave_sweep.py --sky build/bin/sky_scene [--work DIR] [a,b,c ...]
       (default settings: the default 0.5,0.5,0.5 and the best of a first sweep, 0.35,0.7,0.3)
"""
import argparse
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pareto  # noqa: E402

CLOUDS = [
    ("64^3, extinction 0.04", pareto.CLOUD, [flags for _, flags in pareto.SCENES]),
    ("48x40x48, extinction 0.06", {"grid": [48, 40, 48], "position": [300, 1400, -1000], "size": [2000, 1400, 2000],
                                   "warm_up_steps": 80, "seed": 7, "extinction": 0.06},
     [["--sun-azimuth", "60", "--sun-elevation", "35"], ["--sun-azimuth", "-20", "--sun-elevation", "8"]]),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sky", required=True, help="the sky_scene binary")
    parser.add_argument("--work", help="a folder for the renders (default: a fresh temporary one)")
    parser.add_argument("settings", nargs="*", default=["0.5,0.5,0.5", "0.35,0.7,0.3"], help="a,b,c")
    args = parser.parse_args()
    settings = []
    for text in args.settings:
        try:
            a, b, c = (float(v) for v in text.split(","))
        except ValueError:
            sys.exit(f"octave_sweep: '{text}' is not a,b,c")
        settings.append((a, b, c))
    work = args.work or tempfile.mkdtemp(prefix="vkclouds_octaves_")
    os.makedirs(work, exist_ok=True)
    here = os.path.dirname(os.path.abspath(__file__))
    for k, (name, cloud, suns) in enumerate(CLOUDS):
        scene_file = os.path.join(work, f"c{k}.json")

        def write(multiple):
            with open(scene_file, "w") as file:
                json.dump({"sky": {"fog_density": 0}, "clouds": [dict(cloud, multiple_scattering=multiple)]}, file)

        common = ["--headless", "--scene", scene_file, "--width", "320", "--height", "180", "--frames", "30",
                  "--frame-seconds", str(1.0 / 60.0)]
        for s, sun in enumerate(suns):
            stem = os.path.join(work, f"c{k}_s{s}")
            write({"octaves": 3})
            pareto.run([args.sky] + common + sun + ["--no-clouds", "--out", stem + "_b.png", "--out-raw", stem + "_background.npy"],
                       "the background")
            pareto.run([args.sky] + common + sun + ["--out", stem + ".png", "--out-raw", stem + "_raw.npy", "--dump-clouds",
                                                   stem + "_dump"], "the dump")
            pareto.run([sys.executable, os.path.join(here, "render_reference.py"), stem + "_dump", "--mode", "full", "--sky",
                        "--spp", "256"], "the reference")
            for a, b, c in settings:
                write({"octaves": 3, "attenuation": a, "contribution": b, "eccentricity": c})
                pareto.run([args.sky] + common + sun + ["--out", stem + "_m.png", "--out-raw", stem + "_m.npy"], "the march")
                metrics = pareto.compared(stem + "_m.npy", stem + "_background.npy",
                                          os.path.join(stem + "_dump", "reference_full_sky.npy"), stem)
                print(f"octave_sweep: {name}, sun {sun[1]}/{sun[3]}, a {a} b {b} c {c}: relative RMSE "
                      f"{metrics['relative_rmse']:.3f}, bias {metrics['bias']:.3f}", flush=True)


main()
