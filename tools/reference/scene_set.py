#!/usr/bin/env python3
"""The scene set the clouds' accuracy is measured on (docs/reference.md, "The scene set"): simulated clouds of
several sizes and densities, a static one, albedo 0.9 to 0.99, the sun beside, behind and above them, each seen by
sky_scene headless and rendered by Mitsuba twice with different seeds under the sun and the uniform sky (so the
reference's own noise can be taken out: compare.py --reference2). No fog.

  prepare(sky, work)                      renders what is missing in WORK: per case the dump, the view without
                                          clouds, and the two references (sun only, sky only, and their sum)
  evaluate(sky, work, case, flags, name)  sky_scene's march of a case with extra flags, against its references

usage: /usr/bin/python3 tools/reference/scene_set.py --sky build/bin/sky_scene --work DIR [--flags "..."]
       [--cases "NAME;NAME"] [--size 160x90] [--spp 1024,512]
       prints each case's error without the reference's noise, its bias and the clouds' GPU ms (about 10 minutes
       the first time on 2 cores, for the references; seconds a case after)
"""
import argparse
import json
import os
import re
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
WIDTH, HEIGHT, FRAMES = 160, 90, 30
SUN_SPP, SKY_SPP, SEEDS = 1024, 512, (10, 11)

_BASE = {"grid": [64, 64, 64], "position": [-400, 1250, -800], "size": [2400, 1600, 2400], "warm_up_steps": 60}
_DENSE = {"grid": [48, 40, 48], "position": [300, 1400, -1000], "size": [2000, 1400, 2000], "warm_up_steps": 80, "seed": 7,
          "extinction": 0.06}
# (name, cloud, (sun azimuth, elevation) in degrees); the viewer looks north (-z) from sky_scene's default camera.
CASES = [
    ("64 beside", _BASE, (90, 25)),
    ("64 behind", _BASE, (0, 12)),
    ("64 above", _BASE, (135, 70)),
    ("dense 48x40x48", _DENSE, (60, 35)),
    ("dense behind", _DENSE, (-20, 8)),
    ("thin 32, albedo 0.9", {"grid": [32, 32, 32], "position": [-200, 1100, -300], "size": [1200, 800, 1200], "warm_up_steps": 40,
                             "seed": 3, "extinction": 0.02, "albedo": 0.9}, (90, 25)),
    ("64, albedo 0.99", dict(_BASE, albedo=0.99, seed=11), (90, 25)),
    ("static 48", {"grid": [48, 48, 48], "position": [0, 1300, -600], "size": [2000, 1400, 2000], "warm_up_steps": 60, "seed": 5,
                   "dynamics": False}, (-60, 40)),
]
# Finer grids in the default cloud's box, for the light's resolution by optical depth (CloudQuality::lightCellDepth;
# docs/clouds_rendering.md): kept apart from the set, whose clouds it leaves as they are.
LARGE_CASES = [
    ("128 beside", dict(_BASE, grid=[128, 128, 128]), (90, 25)),
    ("128 behind", dict(_BASE, grid=[128, 128, 128]), (0, 12)),
    ("256 beside", dict(_BASE, grid=[256, 256, 256]), (90, 25)),
    ("256 behind", dict(_BASE, grid=[256, 256, 256]), (0, 12)),
]


def slug(name):
    """`name` as a file name: lower case, runs of anything else than letters and digits as one underscore."""
    return re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")


def case_named(name):
    """The case (name, cloud, sun) of CASES called `name`."""
    return next(c for c in CASES if c[0] == name)


def folder(work, case):
    return os.path.join(work, slug(case))


def run(command, what):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"scene_set: {what} failed ({result.returncode}): {' '.join(command)}\n{result.stdout}{result.stderr}")
    return result.stdout


def sky_command(sky, sun, scene_file, extra):
    return [sky, "--headless", "--scene", scene_file, "--width", str(WIDTH), "--height", str(HEIGHT), "--frames", str(FRAMES),
            "--frame-seconds", str(1.0 / 60.0), "--sun-azimuth", str(sun[0]), "--sun-elevation", str(sun[1])] + extra


def scene_file(directory, cloud, overrides=None):
    path = os.path.join(directory, "scene.json" if not overrides else "variant.json")
    with open(path, "w") as file:
        json.dump({"sky": {"fog_density": 0}, "clouds": [dict(cloud, **(overrides or {}))]}, file)
    return path


def dumped_cloud(directory):
    """Mitsuba (imported here: only the references need it), the dump's cloud as a Mitsuba shape, and its
    reference.json."""
    sys.path.insert(0, HERE)
    import mitsuba_volume as mv
    dump = os.path.join(directory, "dump")
    with open(os.path.join(dump, "reference.json")) as file:
        reference = json.load(file)
    cloud = reference["clouds"][0]
    shape = mv.cloud_shape(np.load(os.path.join(dump, cloud["density"])), cloud["box_min"], cloud["box_size"],
                           cloud["extinction"], cloud["albedo"], cloud["phase_g"])
    return mv, shape, reference


def render_references(directory):
    """The two seeds' references of a dump: sun only, sky only (the sky seen through the cloud taken out), summed."""
    mv, shape, reference = dumped_cloud(directory)
    camera, sun = reference["camera"], reference["sun"]
    sky = np.asarray(reference["sky"]["radiance"], dtype=float)
    for seed in SEEDS:
        sensor = mv.camera(camera["position"], camera["forward"], camera["fov_y"], WIDTH, HEIGHT, SUN_SPP)
        sunlit = mv.render(mv.scene("full", [shape], sensor, to_sun=sun["to_sun"], irradiance=sun["irradiance"], seed=seed))
        sensor = mv.camera(camera["position"], camera["forward"], camera["fov_y"], WIDTH, HEIGHT, SKY_SPP)
        skylit = mv.render(mv.scene("full", [shape], sensor, sky=sky, seed=seed))
        seen_through = mv.render(mv.scene("transmittance", [shape], sensor, seed=seed)) * sky[np.newaxis, np.newaxis, :]
        np.save(os.path.join(directory, f"sun_{seed}.npy"), sunlit.astype(np.float32))  # the parts, for fit_escape.py
        np.save(os.path.join(directory, f"sky_{seed}.npy"), (skylit - seen_through).astype(np.float32))
        np.save(os.path.join(directory, f"reference_{seed}.npy"), (sunlit + skylit - seen_through).astype(np.float32))
    render_single(directory)


def render_single(directory):
    """The two seeds' single-scattering references (the sun alone, one scattering event): single_SEED.npy."""
    mv, shape, reference = dumped_cloud(directory)
    camera, sun = reference["camera"], reference["sun"]
    for seed in SEEDS:
        sensor = mv.camera(camera["position"], camera["forward"], camera["fov_y"], WIDTH, HEIGHT, SKY_SPP)
        image = mv.render(mv.scene("single", [shape], sensor, to_sun=sun["to_sun"], irradiance=sun["irradiance"], seed=seed))
        np.save(os.path.join(directory, f"single_{seed}.npy"), image.astype(np.float32))


def background(sky, directory, cloud, sun):
    """The case's scene file and its view without clouds (what compare.py takes out); returns the scene file."""
    scene = scene_file(directory, cloud)
    run(sky_command(sky, sun, scene, ["--no-clouds", "--out", os.path.join(directory, "background.png"),
                                                 "--out-raw", os.path.join(directory, "background.npy")]), "the background")
    return scene


def prepare(sky, work):
    for name, cloud, sun in CASES:
        directory = folder(work, name)
        if all(os.path.exists(os.path.join(directory, f"reference_{seed}.npy")) for seed in SEEDS):
            if not all(os.path.exists(os.path.join(directory, f"single_{seed}.npy")) for seed in SEEDS):
                print(f"scene_set: rendering the single-scattering references of '{name}'", flush=True)
                render_single(directory)
            continue
        os.makedirs(directory, exist_ok=True)
        scene = background(sky, directory, cloud, sun)
        run(sky_command(sky, sun, scene, ["--out", os.path.join(directory, "dumped.png"), "--dump-clouds",
                                                     os.path.join(directory, "dump")]), "the dump")
        print(f"scene_set: rendering the references of '{name}'", flush=True)
        render_references(directory)


def clouds_ms(stdout):
    """The mean GPU ms of the engine's "clouds" pass (the module's work) in sky_scene's table."""
    match = re.search(r"^clouds\s+([0-9.]+)", stdout, re.MULTILINE)
    if not match:
        sys.exit("scene_set: sky_scene printed no 'clouds' timing")
    return float(match.group(1))


def evaluate(sky, work, case, flags=(), name="variant", overrides=None, reference="reference"):
    """compare.py's metrics (all the cloud's pixels) of `case` marched with `flags` (and the cloud's keys
    `overrides`) against its references (`reference`: "reference", sun and sky, or "single"), with the clouds' GPU
    ms and the raw image's file ("raw": its alpha is the march's transmittance)."""
    _, cloud, sun = case_named(case)
    directory = folder(work, case)
    stem = os.path.join(directory, slug(name))
    # The density the references were made of (sky_scene's default smoothing): a preset's density radius would
    # change the cloud itself, not how well it is lit.
    same_density = [] if "--density-radius" in flags else ["--density-radius", "1"]
    stdout = run(sky_command(sky, sun, scene_file(directory, cloud, overrides),
                             list(flags) + same_density + ["--out", stem + ".png", "--out-raw", stem + "_raw.npy"]), name)
    run([sys.executable, os.path.join(HERE, "compare.py"), "--raw", stem + "_raw.npy", "--background",
         os.path.join(directory, "background.npy"), "--reference", os.path.join(directory, f"{reference}_{SEEDS[0]}.npy"),
         "--reference2", os.path.join(directory, f"{reference}_{SEEDS[1]}.npy"), "--json", stem + "_metrics.json"],
        "the comparison of " + name)
    with open(stem + "_metrics.json") as file:
        everything = json.load(file)
    metrics = everything["all"]
    metrics["nonfinite_pixels"] = everything["nonfinite_pixels"]
    metrics["clouds_ms"] = clouds_ms(stdout)
    metrics["raw"] = stem + "_raw.npy"  # a path, not the image: the metrics stay JSON (--json writes them)
    return metrics


def targets(sky, work, flags):
    """The accuracy targets' rows at `flags`: full multiple scattering, the transmittance against an exact march
    (fit_escape.py's numpy march at 8 samples a cell), single scattering, non-finite pixels."""
    import fit_escape
    full, transmittance, single, nonfinite = [], [], [], 0
    for name, _, _ in CASES:
        m = evaluate(sky, work, name, flags, "targets")
        full.append(m)
        exact = fit_escape.Case(folder(work, name), samples_per_cell=8.0)
        alpha = np.load(m["raw"])[..., 3]
        cloud = (exact.transmittance < 0.999) | (alpha < 0.999)
        transmittance.append(float(np.sqrt(np.mean((alpha[cloud] - exact.transmittance[cloud]) ** 2))))
        # The escape model with one octave is single scattering alone (the orders model would add its orders).
        s = evaluate(sky, work, name, flags, "targets single", {"ambient": 0, "multiple_scattering": {"model": "escape", "octaves": 1}},
                     "single")
        single.append(s)
        nonfinite += m["nonfinite_pixels"] + s["nonfinite_pixels"]
    errors, biases = [m["noise_free_rmse"] for m in full], [m["bias"] for m in full]
    single_biases = [m["bias"] for m in single]
    print(f"scene_set: targets at '{' '.join(flags) or 'medium'}' over {len(CASES)} scenes:")
    print(f"  full multiple scattering: mean error {np.mean(errors):.3f}, worst {max(errors):.3f} (target at most 0.10); "
          f"bias {min(biases):.3f} to {max(biases):.3f} (target 0.95 to 1.05)")
    print(f"  transmittance RMSE against an exact march: mean {np.mean(transmittance):.4f}, worst {max(transmittance):.4f} "
          f"(target at most 0.005)")
    print(f"  single scattering: bias {min(single_biases):.3f} to {max(single_biases):.3f} (target 0.98 to 1.02), error "
          f"{np.mean([m['noise_free_rmse'] for m in single]):.3f}")
    print(f"  pixels holding a NaN or an Inf: {nonfinite} (target 0)")


MODELS = ["orders", "escape", "octaves"]  # the module's scattering models, its default first


def model_overrides(model):
    """What a case's cloud file gets to use `model` (None: the default)."""
    return None if model == MODELS[0] else {"multiple_scattering": {"model": model}}


def configure(size, spp):
    """The image size ("WxH") and the references' samples per pixel ("SUN,SKY") of what follows."""
    global WIDTH, HEIGHT, SUN_SPP, SKY_SPP
    try:
        WIDTH, HEIGHT = (int(v) for v in size.split("x"))
        SUN_SPP, SKY_SPP = (int(v) for v in spp.split(","))
    except ValueError:
        sys.exit(f"scene_set: --size '{size}' is not WxH or --spp '{spp}' not SUN,SKY")
    if min(WIDTH, HEIGHT) < 16 or min(SUN_SPP, SKY_SPP) < 1:
        sys.exit("scene_set: the image at least 16x16, at least one sample per pixel")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sky", required=True, help="the sky_scene binary")
    parser.add_argument("--work", required=True, help="where the renders and references are kept between runs")
    parser.add_argument("--flags", default="", help="sky_scene flags of the march measured (default: the medium preset)")
    parser.add_argument("--model", choices=MODELS, default="orders", help="the clouds' scattering model")
    parser.add_argument("--json", help="write the metrics of every case here")
    parser.add_argument("--cases", help="only these cases, separated by ';' (default: all)")
    parser.add_argument("--large", action="store_true", help="the large grids' cases (LARGE_CASES) instead of the set")
    parser.add_argument("--targets", action="store_true", help="print the accuracy targets' rows at --flags")
    parser.add_argument("--size", default=f"{WIDTH}x{HEIGHT}", help="image size WxH")
    parser.add_argument("--spp", default=f"{SUN_SPP},{SKY_SPP}", help="the references' samples per pixel, sun and sky")
    args = parser.parse_args()
    configure(args.size, args.spp)
    global CASES
    if args.large:
        CASES = LARGE_CASES
    if args.cases:
        wanted = args.cases.split(";")
        unknown = [w for w in wanted if w not in [c[0] for c in CASES]]
        if unknown:
            sys.exit(f"scene_set: no case {unknown}; the cases are {[c[0] for c in CASES]}")
        CASES = [c for c in CASES if c[0] in wanted]
    prepare(args.sky, args.work)
    if args.targets:
        targets(args.sky, args.work, args.flags.split())
        return
    overrides = model_overrides(args.model)
    results = {}
    for name, _, _ in CASES:
        m = evaluate(args.sky, args.work, name, args.flags.split(), "measured", overrides)
        results[name] = m
        print(f"scene_set: {name:22s} error {m['noise_free_rmse']:.3f} (reference noise {m['reference_noise']:.3f}), "
              f"bias {m['bias']:.3f}, clouds {m['clouds_ms']:.2f} ms", flush=True)
    errors = [m["noise_free_rmse"] for m in results.values()]
    biases = [m["bias"] for m in results.values()]
    print(f"scene_set: mean error {np.mean(errors):.3f}, worst {max(errors):.3f}; bias {min(biases):.3f} to {max(biases):.3f}")
    if args.json:
        with open(args.json, "w") as file:
            json.dump(results, file, indent=2)


if __name__ == "__main__":
    main()
