#!/usr/bin/env python3
"""Fits the escape model's parameters (modules/clouds/light/scattering.h; docs/clouds_rendering.md, "Multiple
scattering") to the Mitsuba references of the scene set (scene_set.py): each case's dumped density is marched here
in numpy as the shaders march it (2 samples a cell, full resolution, no jitter), with the sun's transmittance and the
visibility at half the density's resolution as the light volume has them, so a fit costs seconds, not renders.

  sun:  p(cos) T + (1 - V^beta) sum_i (albedo b)^P_i (2 / (n - 1)) p_i T^(s a^P_i),  s = (kappa / kappa0)^k
  sky:  V + (1 - V) V^(beta_sky kappa)

The sun's five parameters are fitted to the references lit by the sun alone, beta_sky to those lit by the sky alone
(scene_set.py renders both parts); then each case's error (reference noise taken out) under both lights, on the
cases fitted and on those held out. --evaluate checks given parameters without fitting.

--orders N marches the orders model (docs/reference.md, "Scattering orders along the axes"): the scattering orders
2 to N, each the mean radiance the order before sends into a light cell along the six axis directions (isotropic, on
the light volume's grid), summed, as a term of its own beside the escape model's multiple scattering; the two
terms' weights are fitted by linear least squares to the sun's references (the cases not held out) and reported
with the errors. The sky's light goes the same way, the visibility its first order: the sky lights by V + X_sky
(no constant), or with --escape-sky by the escape model's term.

usage: /usr/bin/python3 tools/reference/fit_escape.py --work DIR [--hold-out "NAME;NAME"] [--octaves 3]
       [--evaluate a,b,c,beta,k,beta_sky] [--orders N [--escape-sky]] [--light-scale 1|0.5|0.25] [--no-sun-step]
       (DIR: scene_set.py's folder, its references rendered)
"""
import argparse
import json
import os
import sys

import numpy as np
from scipy.ndimage import map_coordinates
from scipy.optimize import least_squares

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare  # noqa: E402
import scene_set  # noqa: E402

LUMINANCE = compare.LUMINANCE
KAPPA0 = 0.3274  # the diffusion decay at albedo 0.95, g 0.3 (kEscapeDecayReference)
LIGHT_SCALE = 0.5  # the light volume's resolution against the density's (--light-scale: 1 as high and ultra have it)


def hg(cosine, g):
    return (1 - g * g) / (4 * np.pi * (1 + g * g - 2 * g * cosine) ** 1.5)


def along_axis(source, transmittance, axis, forward):
    """The radiance at each cell's centre travelling along `axis` (towards + if `forward`) through cells of
    `transmittance` that each emit `source` (radiance per unit optical depth): I_out = I_in t + J (1 - t), and at the
    centre the radiance that came in attenuated by half the cell plus half the cell's own."""
    j, t = np.moveaxis(source, axis, 0), np.moveaxis(transmittance, axis, 0)
    if not forward:
        j, t = j[::-1], t[::-1]
    half = np.sqrt(t)
    centre, carried = np.empty_like(j), np.zeros_like(j[0])
    for k in range(j.shape[0]):
        centre[k] = carried * half[k] + j[k] * (1 - half[k])
        carried = carried * t[k] + j[k] * (1 - t[k])
    return np.moveaxis(centre if forward else centre[::-1], 0, axis)


class Case:
    """A dumped cloud, its references and the features of every march sample that met density."""

    def __init__(self, directory, samples_per_cell=2.0, orders=0, light_scale=LIGHT_SCALE, sun_step=True, sky_orders=False):
        self.light_scale = light_scale
        self.sun_step = sun_step  # the sun's depth a light cell towards the sun plus that step's, as the march has it
        self.samples_per_cell = samples_per_cell
        self.orders = orders  # the scattering orders up to this one, summed (0: not computed)
        self.sky_orders = sky_orders and orders >= 2  # the sky lights by V + its orders, not by the escape term
        with open(os.path.join(directory, "dump", "reference.json")) as file:
            dump = json.load(file)
        cloud = dump["clouds"][0]
        self.density = np.load(os.path.join(directory, "dump", cloud["density"])).astype(np.float64)  # (Z, Y, X)
        self.box_min, self.box_size = np.array(cloud["box_min"]), np.array(cloud["box_size"])
        self.extinction, self.albedo, self.g = cloud["extinction"], cloud["albedo"], cloud["phase_g"]
        self.kappa = np.sqrt(3 * (1 - self.albedo) * (1 - self.albedo * self.g))
        self.cells = np.array(self.density.shape[::-1], dtype=float)
        self.camera, self.width, self.height = dump["camera"], dump["width"], dump["height"]
        self.to_sun = np.array(dump["sun"]["to_sun"])
        self.irradiance = np.array(dump["sun"]["irradiance"]) @ LUMINANCE
        self.sky = np.array(dump["sky"]["radiance"]) @ LUMINANCE
        self.references = {part: [np.load(os.path.join(directory, f"{part}_{seed}.npy")) @ LUMINANCE for seed in scene_set.SEEDS]
                           for part in ("sun", "sky", "reference")}
        self.samples = self.march()

    def sample(self, grid, points, clamped=False):
        """Trilinear between cell centres, clamped at the faces; 0 outside the box (`clamped`: the faces' values, as
        the light volume's sampler gives them)."""
        n = np.array(grid.shape[::-1], dtype=float)
        u = (points - self.box_min) / self.box_size
        inside = np.all((u >= 0) & (u <= 1), axis=-1) | clamped
        index = u * n - 0.5
        values = map_coordinates(grid, [index[..., 2].ravel(), index[..., 1].ravel(), index[..., 0].ravel()], order=1,
                                 mode="nearest")
        return np.where(inside, values.reshape(inside.shape), 0.0)

    def centres(self, n):
        axes = [(np.arange(k) + 0.5) / k for k in n]
        z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
        return self.box_min + np.stack([x, y, z], -1) * self.box_size

    def light_size(self):
        return np.maximum(1, np.ceil(self.cells * self.light_scale)).astype(int)

    def sun_depth_at(self, sun_depth, points):
        """The sun's optical depth at march samples: from the light grid there, or (sun_step) a step towards the
        sun (a light cell, two where a light cell spans about two of the density's) plus the depth of the density between at
        the middles of its halves (cloud_sun_step.glsl)."""
        if not self.sun_step:
            return self.sample(sun_depth, points)
        cell = (self.box_size / self.light_size()).min()
        ratio = cell / (self.box_size / self.cells).min()
        length = 2 * cell if 1.5 < ratio < 3 else cell
        step = length * self.to_sun
        between = 0.5 * (self.sample(self.density, points + 0.25 * step) + self.sample(self.density, points + 0.75 * step))
        return self.sample(sun_depth, points + step, clamped=True) + self.extinction * length * between

    def light_grids(self):
        """The sun's optical depth, the visibility and the summed scattering orders (None without --orders) at the
        light volume's cell centres."""
        n = self.light_size()
        points = self.centres(n)
        step = 0.5 * (self.box_size / self.cells).min()
        depth = np.zeros(points.shape[:-1])
        for k in range(int(np.linalg.norm(self.box_size) / step) + 2):
            depth += self.sample(self.density, points + (k + 0.5) * step * self.to_sun) * step
        rho = self.sample(self.density, points)  # light_visibility.h: per axis, the cells before and half its own
        visibility = np.zeros_like(rho)
        for array_axis, world_axis in ((2, 0), (1, 1), (0, 2)):
            d = self.extinction * rho * self.box_size[world_axis] / n[world_axis]
            low = np.cumsum(d, axis=array_axis) - 0.5 * d
            visibility += np.exp(-low) + np.exp(-(d.sum(axis=array_axis, keepdims=True) - low))
        visibility /= 6.0
        orders = sky_orders = None
        if self.orders >= 2:
            orders = self.scattered_orders(rho, n, np.exp(-self.extinction * depth) / (4 * np.pi))
            sky_orders = self.scattered_orders(rho, n, visibility)
        return self.extinction * depth, visibility, orders, sky_orders

    def scattered_orders(self, rho, n, arriving):
        """Orders 2 to self.orders of scattering, summed: each the mean over the six axis directions of the
        radiance the order before sends into a light cell, that order scattering isotropically; `arriving` the
        first order's light at the cells (per unit irradiance: the sun's light over 4 pi; per unit sky radiance:
        the visibility)."""
        transmittance = {axis: np.exp(-self.extinction * rho * self.box_size[world] / n[world]) for axis, world in ((2, 0), (1, 1), (0, 2))}
        source = self.albedo * arriving
        total = np.zeros_like(rho)
        for _ in range(2, self.orders + 1):
            arriving = sum(along_axis(source, transmittance[axis], axis, forward) for axis in (0, 1, 2) for forward in (True, False)) / 6.0
            total += arriving
            source = self.albedo * arriving
        return total

    def march(self):
        sun_depth, visibility, orders, sky_orders = self.light_grids()
        forward = np.array(self.camera["forward"], dtype=float)
        forward /= np.linalg.norm(forward)
        right = np.cross(forward, [0, 1, 0])
        right /= np.linalg.norm(right)
        up = np.cross(right, forward)
        half = np.tan(np.radians(self.camera["fov_y"]) / 2)
        x, y = np.meshgrid((np.arange(self.width) + 0.5) / self.width * 2 - 1, 1 - (np.arange(self.height) + 0.5) / self.height * 2)
        rays = forward + (x * half * self.width / self.height)[..., None] * right + (y * half)[..., None] * up
        rays = (rays / np.linalg.norm(rays, axis=-1, keepdims=True)).reshape(-1, 3)
        origin = np.array(self.camera["position"], dtype=float)
        inverse = 1.0 / np.where(np.abs(rays) < 1e-12, 1e-12, rays)
        a, b = (self.box_min - origin) * inverse, (self.box_min + self.box_size - origin) * inverse
        t, end = np.maximum(np.minimum(a, b).max(-1), 0), np.maximum(a, b).min(-1)
        step = (self.box_size / self.cells).min() / self.samples_per_cell
        transmittance = np.ones(len(rays))
        alive = np.nonzero(end > t)[0]
        out = {k: [] for k in ("weight", "pixel", "sun_depth", "visibility", "orders", "sky_orders")}
        while len(alive):
            points = origin + (t[alive] + 0.5 * step)[:, None] * rays[alive]
            rho = self.sample(self.density, points)
            step_transmittance = np.exp(-self.extinction * rho * np.minimum(step, end[alive] - t[alive]))
            met = rho > 1e-4
            out["weight"].append((transmittance[alive] * (1 - step_transmittance))[met])
            out["pixel"].append(alive[met])
            out["sun_depth"].append(self.sun_depth_at(sun_depth, points[met]))
            out["visibility"].append(self.sample(visibility, points[met]))
            for key, grid in (("orders", orders), ("sky_orders", sky_orders)):
                out[key].append(self.sample(grid, points[met]) if grid is not None else np.zeros(met.sum()))
            transmittance[alive] *= step_transmittance
            t[alive] += step
            alive = alive[(t[alive] < end[alive]) & (transmittance[alive] > 1e-4)]
        samples = {k: np.concatenate(v) for k, v in out.items()}
        samples["cos"] = (rays @ self.to_sun)[samples["pixel"]]
        self.transmittance = transmittance.reshape(self.height, self.width)
        self.mask = self.transmittance < 0.99  # the cloud's pixels
        return samples

    def image(self, params, octaves, parts=("sun", "sky"), weights=(1.0, 0.0)):
        """`weights`: of the escape model's multiple scattering and of the summed scattering orders."""
        a, b, c, beta, k, beta_sky = params
        s = self.samples
        light, v = np.exp(-s["sun_depth"]), np.maximum(s["visibility"], 1e-30)
        scale = (self.kappa / KAPPA0) ** k
        multiple = 0.0
        for i in range(1, octaves):
            power = 1.5 if octaves <= 2 else 1.0 + (i - 1) / (octaves - 2)
            multiple = multiple + (self.albedo * b) ** power * (2.0 / (octaves - 1)) * hg(s["cos"], self.g * c ** power) * \
                light ** (scale * a ** power)
        sun = self.irradiance * (hg(s["cos"], self.g) * light + weights[0] * (1 - v ** beta) * multiple + weights[1] * s["orders"]) \
            if "sun" in parts else 0.0
        if self.sky_orders:  # the orders model: the sky's light scattered once (V) and its orders past the first
            sky = self.sky * (v + s["sky_orders"]) if "sky" in parts else 0.0
        else:
            sky = self.sky * (v + (1 - v) * v ** (beta_sky * self.kappa)) if "sky" in parts else 0.0
        radiance = np.bincount(s["pixel"], weights=s["weight"] * self.albedo * (sun + sky), minlength=self.width * self.height)
        return radiance.reshape(self.height, self.width)

    def error(self, image, part="reference"):
        """Relative RMSE against the references' mean with their noise taken out, and the bias (compare.py's)."""
        m = compare.errors(image, self.references[part][0], self.mask, self.references[part][1])
        return m["noise_free_rmse"], m["bias"]


def fit_weights(cases, held, params, octaves):
    """The weights of the escape model's multiple scattering and of the summed orders under the sun alone that fit
    the cases not held out best (linear least squares; each case weighs alike)."""
    rows, targets = [], []
    for name, case in cases.items():
        if name in held:
            continue
        single = case.image(params, octaves, ("sun",), (0.0, 0.0))
        columns = [case.image(params, octaves, ("sun",), w) - single for w in ((1.0, 0.0), (0.0, 1.0))]
        reference = 0.5 * (case.references["sun"][0] + case.references["sun"][1])
        scale = 1.0 / reference[case.mask].mean() / np.sqrt(case.mask.sum())
        rows.append(np.stack([column[case.mask] for column in columns], -1) * scale)
        targets.append((reference - single)[case.mask] * scale)
    return tuple(np.linalg.lstsq(np.concatenate(rows), np.concatenate(targets), rcond=None)[0])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--work", required=True, help="scene_set.py's folder")
    parser.add_argument("--hold-out", default="", help="cases left out of the fit, separated by ';'")
    parser.add_argument("--octaves", type=int, default=3, help="octaves including single scattering (at least 2)")
    parser.add_argument("--evaluate", help="a,b,c,beta,k,beta_sky: report these instead of fitting")
    parser.add_argument("--light-scale", type=float, choices=[1.0, 0.5, 0.25], default=LIGHT_SCALE,
                        help="the light volume's resolution against the density's (medium's 0.5, ultra's 1)")
    parser.add_argument("--no-sun-step", action="store_true", help="the sun's depth from the light grid at the sample, "
                        "as the march took it before its step towards the sun")
    parser.add_argument("--escape-sky", action="store_true", help="with --orders: the sky's light by the escape term "
                        "V + (1 - V) V^(beta_sky kappa), as the orders model had it before its sky's own orders")
    parser.add_argument("--orders", type=int, default=0, help="add the scattering orders 2 to N along the axes as a term, "
                        "its weight and the escape term's fitted (0: not)")
    args = parser.parse_args()
    if args.octaves < 2:
        sys.exit("fit_escape: --octaves must be at least 2 (one of them single scattering)")
    if args.orders == 1 or not 0 <= args.orders <= 200:
        sys.exit(f"fit_escape: --orders {args.orders} is not 0 (off) or 2 to 200")
    held = [h for h in args.hold_out.split(";") if h]
    cases = {}
    for name, _, _ in scene_set.CASES:
        directory = scene_set.folder(args.work, name)
        if not os.path.exists(os.path.join(directory, f"sky_{scene_set.SEEDS[1]}.npy")):
            sys.exit(f"fit_escape: {directory} has no references; run scene_set.py --work {args.work} first")
        cases[name] = Case(directory, orders=args.orders, light_scale=args.light_scale, sun_step=not args.no_sun_step,
                           sky_orders=not args.escape_sky)
        print(f"fit_escape: marched '{name}' ({len(cases[name].samples['weight'])} samples)", flush=True)

    def residuals(params, part, weights=(1.0, 0.0)):
        out = []
        for name, case in cases.items():
            if name in held:
                continue
            reference = 0.5 * (case.references[part][0] + case.references[part][1])
            image = case.image(params, args.octaves, (part,), weights)
            out.append((image - reference)[case.mask] / reference[case.mask].mean() / np.sqrt(case.mask.sum()))
        return np.concatenate(out)

    if args.evaluate:
        try:
            params = [float(v) for v in args.evaluate.split(",")]
        except ValueError:
            params = []
        if len(params) != 6:
            sys.exit(f"fit_escape: --evaluate '{args.evaluate}' is not a,b,c,beta,k,beta_sky")
        weights = fit_weights(cases, held, params, args.octaves) if args.orders else (1.0, 0.0)
    else:
        start = [0.55, 2.4, 0.0, 0.15, 0.31]
        if args.orders:
            # The model the module ships as ScatteringModel::Orders: the orders' weight takes the place of k, the
            # escape term's weight is 1 (its constants refitted instead), and the shaders' decay constants k and
            # beta_sky stay the escape model's (one pair for both models).
            sun = least_squares(lambda p: residuals(list(p[:4]) + [0.31, 0.63], "sun", (1.0, p[4])), start[:4] + [0.6],
                                bounds=(0, [1, 4, 1, 20, 3])).x
            params, weights = list(sun[:4]) + [0.31, 0.63], (1.0, sun[4])
        else:
            sun = least_squares(lambda p: residuals(list(p) + [0.63], "sun"), start, bounds=(0, [1, 4, 1, 20, 3])).x
            sky = least_squares(lambda p: residuals(list(sun) + list(p), "sky"), [0.63], bounds=(0, 50)).x
            params, weights = list(sun) + list(sky), (1.0, 0.0)
    a, b, c, beta, k, beta_sky = params
    print(f"fit_escape: attenuation a {a:.3f}, contribution b {b:.3f}, eccentricity c {c:.3f}, escape beta {beta:.3f}, "
          f"kEscapeDecayPower k {k:.3f}, kEscapeSkyDecay {beta_sky:.3f}")
    if args.orders:
        print(f"fit_escape: weights of the escape term {weights[0]:.3f} and of the orders 2 to {args.orders} {weights[1]:.3f}")
    for name, case in cases.items():
        parts = [case.error(case.image(params, args.octaves, (part,), weights), part) for part in ("sun", "sky")]
        error, bias = case.error(case.image(params, args.octaves, weights=weights))
        print(f"fit_escape: {name:22s} {'held out' if name in held else 'fitted  '} error {error:.3f}, bias {bias:.3f} "
              f"(sun alone {parts[0][0]:.3f} / {parts[0][1]:.3f}, sky alone {parts[1][0]:.3f} / {parts[1][1]:.3f})")


if __name__ == "__main__":
    main()
