#!/usr/bin/env python3
"""Checks that Mitsuba, driven through mitsuba_volume.py, renders vkclouds' conventions, on cases whose answer is
known in closed form:

  1. the transmittance of a homogeneous box: exp(-sigma L);
  2. where a density grid's samples sit and which array axis is which world axis: a grid that is 0, 0, 0, 1 along
     one axis, seen along that axis, has an optical depth of sigma L / 4 with samples at the cell centres (1/6 with
     samples at the cell corners), for x, y and z in turn;
  3. single scattering in a thin homogeneous slab lit by a directional sun, in front of it and behind it, for
     Henyey-Greenstein g = 0 and 0.6: L = E sigma_s p(cos) times the integral of the two attenuations along the view
     ray (the irradiance convention, and the phase function's sign: g > 0 scatters forward);
  4. a cloud that only scatters (albedo 1) under a uniform sky returns the sky's radiance wherever it is seen from:
     a uniform radiance field is unchanged by conservative scattering (the sky emitter's convention, and the full
     mode's paths, render_reference.py --sky).

Each prints the expected value, the measured one (the mean over a block of pixels) and its standard error; it
fails when they differ by more than 4 standard errors plus 0.5%. Prints a line per case; exits 1 on any failure.
usage: /usr/bin/python3 tools/reference/check_conventions.py   (needs PyPI's mitsuba; docs/reference.md)
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitsuba_volume as mv  # noqa: E402

failures = 0


def measured(image):
    """The mean of the image's first channel and its standard error (the pixels as independent estimates)."""
    values = image[..., 0].ravel().astype(np.float64)
    return values.mean(), values.std(ddof=1) / math.sqrt(values.size)


def check(name, expected, image):
    global failures
    mean, error = measured(image)
    ok = abs(mean - expected) <= 4.0 * error + 0.005 * abs(expected)
    failures += not ok
    print(f"{'ok  ' if ok else 'FAIL'} {name}: expected {expected:.5f}, measured {mean:.5f} +- {error:.5f} "
          f"({(mean - expected) / expected * 100.0:+.2f}%)")


def look(axis, sign):
    """A camera 10 m outside a box centred at the origin, looking along -sign * axis through its centre."""
    forward = np.zeros(3)
    forward[axis] = -sign
    return -forward * 60.0, forward


def transmittance_of_a_homogeneous_box():
    for tau in (0.5, 2.0):
        length, sigma = 20.0, tau / 20.0
        box = mv.cloud_shape(np.ones((2, 2, 2)), [-500.0, -500.0, -length / 2], [1000.0, 1000.0, length], sigma, 0.9, 0.3)
        sensor = mv.camera([0.0, 0.0, 60.0], [0.0, 0.0, -1.0], 2.0, 16, 16, 256)
        check(f"homogeneous box, tau {tau}", math.exp(-tau), mv.render(mv.scene("transmittance", [box], sensor)))


def sample_positions_and_axes():
    size, sigma_length = 20.0, 4.0
    for axis, name in enumerate("xyz"):
        shape = [1, 1, 1]
        shape[2 - axis] = 4  # the array is (Z, Y, X)
        density = np.zeros(shape, dtype=np.float32)
        index = [0, 0, 0]
        index[2 - axis] = 3  # the last cell along the axis, at the box's maximum side
        density[tuple(index)] = 1.0
        box = mv.cloud_shape(density, [-size / 2] * 3, [size] * 3, sigma_length / size, 0.9, 0.3)
        for sign in (1, -1):  # from the maximum side and from the minimum side: the same optical depth
            position, forward = look(axis, sign)
            sensor = mv.camera(position.tolist(), forward.tolist(), 2.0, 16, 16, 256)
            check(f"density 0,0,0,1 along {name}, seen from {'+' if sign > 0 else '-'}{name}",
                  math.exp(-sigma_length / 4.0), mv.render(mv.scene("transmittance", [box], sensor)))


def henyey_greenstein(cosine, g):
    return (1.0 - g * g) / (4.0 * math.pi * (1.0 + g * g - 2.0 * g * cosine) ** 1.5)


def single_scattering_in_a_slab():
    length, sigma, irradiance = 10.0, 0.02, 3.0  # optical depth 0.2 across the slab
    for behind in (False, True):
        theta = math.radians(30.0)
        to_sun = np.array([math.sin(theta), 0.0, -math.cos(theta) if behind else math.cos(theta)])
        mu = abs(to_sun[2])
        # The camera at +z looks along -z into the slab z in [-L, 0]: scattered light travels +z to it, the sun's
        # travels along -to_sun, so the scattering cosine is dot(-to_sun, +z).
        cosine = -to_sun[2]
        if behind:  # the light enters at the far face z = -L: at depth s it has come (L - s) / mu
            k = 1.0 - 1.0 / mu
            integral = math.exp(-sigma * length / mu) * (1.0 - math.exp(-sigma * length * k)) / (sigma * k)
        else:  # it enters at the near face z = 0: at depth s it has come s / mu
            k = 1.0 + 1.0 / mu
            integral = (1.0 - math.exp(-sigma * length * k)) / (sigma * k)
        for g in (0.0, 0.6):
            slab = mv.cloud_shape(np.ones((2, 2, 2)), [-2000.0, -2000.0, -length], [4000.0, 4000.0, length], sigma, 1.0, g)
            sensor = mv.camera([0.0, 0.0, 50.0], [0.0, 0.0, -1.0], 2.0, 32, 32, 256)
            image = mv.render(mv.scene("single", [slab], sensor, to_sun=to_sun, irradiance=irradiance))
            expected = irradiance * sigma * henyey_greenstein(cosine, g) * integral
            check(f"single scattering, sun {'behind' if behind else 'in front of'} the slab, g {g}", expected, image)


def a_conservative_cloud_under_a_uniform_sky():
    sky = 0.7
    for tau in (0.5, 3.0):
        length = 20.0
        box = mv.cloud_shape(np.ones((2, 2, 2)), [-10.0, -10.0, -length / 2], [20.0, 20.0, length], tau / length, 1.0, 0.6)
        sensor = mv.camera([0.0, 0.0, 60.0], [0.0, 0.0, -1.0], 2.0, 16, 16, 256)
        check(f"albedo 1 under a uniform sky, tau {tau}", sky, mv.render(mv.scene("full", [box], sensor, sky=sky)))


transmittance_of_a_homogeneous_box()
sample_positions_and_axes()
single_scattering_in_a_slab()
a_conservative_cloud_under_a_uniform_sky()
print(f"check_conventions: {failures} failure(s)")
sys.exit(1 if failures else 0)
