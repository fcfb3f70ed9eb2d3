"""Mitsuba 3 scenes of cloud volumes, in vkclouds' conventions (docs/reference.md).

A cloud is a box (its minimum corner and size in metres, y up) holding a density grid read as vkclouds writes it:
a float32 array (Z, Y, X) of values in [0, 1], sample (z, y, x) at the centre of its cell, interpolated
trilinearly between centres and held constant from the outermost centres to the box's faces. The medium's
extinction is `extinction` (1/m) times the density, its single-scattering albedo `albedo`, its phase function
Henyey-Greenstein with `g` (> 0: forward). The sun is a directional emitter of irradiance `irradiance` (W/m^2 on a
plane facing it) arriving from `to_sun` (a unit vector pointing at the sun).

Needs PyPI's `mitsuba` with the `scalar_rgb` variant (its LLVM variants crash with Debian 12's LLVM 15).
"""
import numpy as np
import mitsuba as mi

mi.set_variant("scalar_rgb")
from mitsuba import ScalarTransform4f as Transform  # noqa: E402  (after the variant is chosen)

# What a mode renders: transmittance (no sun, a white sky, nothing scattered: each pixel is the transmittance along
# its ray), single scattering (Mitsuba's max_depth counts the emitter hit: 2 is one scattering event), full.
MODES = {"transmittance": 2, "single": 2, "full": -1}


def cloud_shape(density_zyx, box_min, box_size, extinction, albedo, g):
    """The box as a null-surfaced cube around a heterogeneous medium."""
    density = np.ascontiguousarray(density_zyx, dtype=np.float32)[..., np.newaxis]  # (Z, Y, X, 1)
    box_min = np.asarray(box_min, dtype=float)
    box_size = np.asarray(box_size, dtype=float)
    centre = box_min + 0.5 * box_size
    medium = {
        "type": "heterogeneous",
        "albedo": float(albedo),
        "scale": float(extinction),
        "phase": {"type": "hg", "g": float(g)},
        # gridvolume spans the unit cube, its samples at the cell centres (i + 0.5) / N, clamped at the faces.
        "sigma_t": {
            "type": "gridvolume",
            "grid": mi.VolumeGrid(density),
            "filter_type": "trilinear",
            "wrap_mode": "clamp",
            "to_world": Transform().translate(box_min.tolist()).scale(box_size.tolist()),
        },
    }
    # Mitsuba's cube spans [-1, 1] on each axis.
    return {
        "type": "cube",
        "to_world": Transform().translate(centre.tolist()).scale((0.5 * box_size).tolist()),
        "bsdf": {"type": "null"},
        "interior": medium,
    }


def camera(position, forward, fov_y_degrees, width, height, samples):
    """A pinhole camera; `fov_y_degrees` is the vertical field of view, as vkclouds' camera takes it."""
    position = np.asarray(position, dtype=float)
    forward = np.asarray(forward, dtype=float)
    target = position + forward
    # y is up, unless the camera looks straight up or down (look_at needs an up that is not along the view).
    up = [0.0, 1.0, 0.0] if abs(forward[1]) < 0.999 * np.linalg.norm(forward) else [0.0, 0.0, -1.0]
    return {
        "type": "perspective",
        "fov": float(fov_y_degrees),
        "fov_axis": "y",
        "to_world": Transform().look_at(origin=position.tolist(), target=target.tolist(), up=up),
        "film": {"type": "hdrfilm", "width": int(width), "height": int(height), "rfilter": {"type": "box"},
                 "pixel_format": "rgb"},
        "sampler": {"type": "independent", "sample_count": int(samples)},
    }


def scene(mode, shapes, sensor, to_sun=None, irradiance=0.0, sky=0.0, seed=0):
    """The Mitsuba scene of `shapes` seen by `sensor` in `mode` (a key of MODES); `irradiance` and `sky` (a uniform
    environment's radiance) one value or RGB."""
    if mode not in MODES:
        raise ValueError(f"mode must be one of {sorted(MODES)}, got {mode!r}")
    sensor = dict(sensor)
    sensor["sampler"] = dict(sensor["sampler"], seed=int(seed))
    description = {"type": "scene", "integrator": {"type": "volpath", "max_depth": MODES[mode]}, "sensor": sensor}
    for index, shape in enumerate(shapes):
        if mode == "transmittance":  # absorbing only: what is not absorbed is the white sky behind
            shape = dict(shape, interior=dict(shape["interior"], albedo=0.0))
        description[f"cloud_{index}"] = shape
    if mode == "transmittance":
        description["sky"] = {"type": "constant", "radiance": {"type": "rgb", "value": 1.0}}
        return mi.load_dict(description)
    sky = np.broadcast_to(np.asarray(sky, dtype=float), (3,))
    if sky.max() > 0.0:
        description["sky"] = {"type": "constant", "radiance": {"type": "rgb", "value": sky.tolist()}}
    irradiance = np.broadcast_to(np.asarray(irradiance, dtype=float), (3,))  # grey, or per channel
    if irradiance.max() > 0.0:
        travel = -np.asarray(to_sun, dtype=float)  # the emitter's direction is where its light travels
        description["sun"] = {"type": "directional", "direction": travel.tolist(),
                              "irradiance": {"type": "rgb", "value": irradiance.tolist()}}
    return mi.load_dict(description)


def render(scene_object):
    """The image as a float32 (H, W, 3) array of radiance (or transmittance)."""
    return np.array(mi.render(scene_object), dtype=np.float32)
