#!/usr/bin/env python3
"""Renders the clouds of a `sky_scene --dump-clouds DIR` with Mitsuba's volumetric path tracer: the same densities,
boxes, optics, camera and sun (docs/reference.md). Writes DIR/reference_MODE.npy, float32 (H, W, 3).

usage: /usr/bin/python3 tools/reference/render_reference.py DIR [--mode transmittance|single|full] [--spp N] [--sky]
--sky: the clouds under the dump's uniform sky as well as the sun (what each cloud's ambient term stands for); the
image is then the clouds' own radiance, the sky seen through them (its transmittance times the sky, from a
transmittance render of as many samples) taken out, as compare.py expects.
Only the first Henyey-Greenstein lobe is rendered: a cloud with a second lobe (phase_weight2 > 0) is refused.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitsuba_volume as mv  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dump", help="the folder sky_scene --dump-clouds wrote")
    parser.add_argument("--mode", choices=sorted(mv.MODES), default="transmittance")
    parser.add_argument("--spp", type=int, default=256, help="samples per pixel")
    parser.add_argument("--sky", action="store_true", help="light the clouds with the dump's sky too (single, full)")
    args = parser.parse_args()
    if args.spp < 1:
        parser.error("--spp must be at least 1")
    with open(os.path.join(args.dump, "reference.json")) as file:
        reference = json.load(file)
    shapes = []
    for index, cloud in enumerate(reference["clouds"]):
        if cloud["phase_weight2"] > 0.0:
            sys.exit(f"render_reference: clouds[{index}] has a second phase lobe; only one is rendered")
        density = np.load(os.path.join(args.dump, cloud["density"]))
        shapes.append(mv.cloud_shape(density, cloud["box_min"], cloud["box_size"], cloud["extinction"], cloud["albedo"],
                                     cloud["phase_g"]))
    camera = reference["camera"]
    sensor = mv.camera(camera["position"], camera["forward"], camera["fov_y"], reference["width"], reference["height"],
                       args.spp)
    sun = reference["sun"]
    sky = 0.0
    if args.sky:
        if args.mode == "transmittance":
            parser.error("--sky lights the clouds: it needs --mode single or full")
        if "sky" not in reference:
            sys.exit(f"render_reference: {args.dump}/reference.json has no sky; dump it again with this sky_scene")
        sky = np.asarray(reference["sky"]["radiance"], dtype=float)
    image = mv.render(mv.scene(args.mode, shapes, sensor, to_sun=sun["to_sun"], irradiance=sun["irradiance"], sky=sky))
    if args.sky:
        transmittance = mv.render(mv.scene("transmittance", shapes, sensor))
        image = (image - transmittance * sky[np.newaxis, np.newaxis, :]).astype(np.float32)
    out = os.path.join(args.dump, f"reference_{args.mode}{'_sky' if args.sky else ''}.npy")
    np.save(out, image)
    print(f"render_reference: wrote {out} ({image.shape[1]}x{image.shape[0]}, {args.spp} spp, {args.mode})")


main()
