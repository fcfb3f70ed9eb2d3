#!/usr/bin/env python3
"""How close any multiple-scattering term that is a function of what the light volume holds could come to the
references (docs/reference.md, "How far a local model can go"): the sun's multiply scattered light at a march
sample as a free table over its optical depth towards the sun, its visibility V and the cosine to the sun, bilinear
between nodes, fitted by linear least squares (a little smoothing between nodes) to the references lit by the sun
alone. The escape model is one such function; the table is the best of them on the cases it is fitted to, so its
error bounds what refitting or reshaping the escape model could buy. The march is fit_escape.py's.

usage: /usr/bin/python3 tools/reference/model_ceiling.py --work DIR [--hold-out "NAME;NAME"] [--nodes 10,8,3]
       (DIR: scene_set.py's folder, its references rendered; the cases of albedo 0.95: the table has no albedo axis)
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fit_escape  # noqa: E402
import scene_set  # noqa: E402

SHIPPED = [0.55, 2.4, 0.0, 0.15, 0.31, 0.63]  # the escape model's constants (modules/clouds/light/scattering.h)
MAX_DEPTH = 80.0  # optical depths towards the sun beyond this share the last node
MAX_VISIBILITY = 0.6  # the visibility's largest values (a surface sees out on about half its axes)
SMOOTHING = 1e-3


def hat(x, nodes):
    """Weights of x in [0, 1] on `nodes` evenly spaced nodes (linear interpolation): (len(x), nodes)."""
    weights = np.zeros((len(x), nodes))
    if nodes == 1:
        weights[:, 0] = 1.0
        return weights
    position = np.clip(x, 0.0, 1.0) * (nodes - 1)
    below = np.minimum(np.floor(position).astype(int), nodes - 2)
    fraction = position - below
    rows = np.arange(len(x))
    weights[rows, below] = 1.0 - fraction
    weights[rows, below + 1] = fraction
    return weights


def design(case, nodes):
    """Per pixel, the sun's single scattering and each table node's contribution (per unit coefficient)."""
    s = case.samples
    depth = hat(np.log1p(s["sun_depth"]) / np.log1p(MAX_DEPTH), nodes[0])
    visibility = hat(s["visibility"] / MAX_VISIBILITY, nodes[1])
    cosine = hat((s["cos"] + 1.0) / 2.0, nodes[2])
    basis = (depth[:, :, None, None] * visibility[:, None, :, None] * cosine[:, None, None, :]).reshape(len(depth), -1)
    weight = s["weight"] * case.albedo * case.irradiance
    pixels = case.width * case.height
    columns = np.stack([np.bincount(s["pixel"], weights=weight * basis[:, k], minlength=pixels) for k in range(basis.shape[1])], -1)
    single = case.image(SHIPPED, 3, ("sun",), (0.0, 0.0))  # no multiple scattering: the sun's single scattering
    return columns.reshape(case.height, case.width, -1), single


def smoothness(nodes):
    """Second differences between neighbouring nodes along each axis of the table."""
    index = np.arange(np.prod(nodes)).reshape(nodes)
    rows = []
    for axis in range(3):
        along = np.moveaxis(index, axis, 0)
        for i in range(1, along.shape[0] - 1):
            for rest in np.ndindex(along.shape[1:]):
                row = np.zeros(index.size)
                row[[along[(i - 1,) + rest], along[(i,) + rest], along[(i + 1,) + rest]]] = [1.0, -2.0, 1.0]
                rows.append(row)
    return np.array(rows).reshape(-1, index.size)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--work", required=True, help="scene_set.py's folder")
    parser.add_argument("--hold-out", default="", help="cases left out of the fit, separated by ';'")
    parser.add_argument("--nodes", default="10,8,3", help="the table's nodes: optical depth, visibility, cosine")
    args = parser.parse_args()
    try:
        nodes = tuple(int(n) for n in args.nodes.split(","))
    except ValueError:
        nodes = ()
    if len(nodes) != 3 or min(nodes) < 1:
        sys.exit(f"model_ceiling: --nodes '{args.nodes}' is not three whole numbers of at least 1")
    held = [h for h in args.hold_out.split(";") if h]
    cases = {}
    for name, cloud, _ in scene_set.CASES:
        if cloud.get("albedo", 0.95) != 0.95:
            continue
        directory = scene_set.folder(args.work, name)
        if not os.path.exists(os.path.join(directory, f"sun_{scene_set.SEEDS[1]}.npy")):
            sys.exit(f"model_ceiling: {directory} has no references; run scene_set.py --work {args.work} first")
        cases[name] = fit_escape.Case(directory)
    unknown = [h for h in held if h not in cases]
    if unknown:
        sys.exit(f"model_ceiling: --hold-out names no case of albedo 0.95: {'; '.join(unknown)}")

    designs, rows, targets = {}, [], []
    for name, case in cases.items():
        designs[name] = design(case, nodes)
        if name in held:
            continue
        columns, single = designs[name]
        reference = 0.5 * (case.references["sun"][0] + case.references["sun"][1])
        scale = 1.0 / reference[case.mask].mean() / np.sqrt(case.mask.sum())  # each case weighs alike
        rows.append(columns[case.mask] * scale)
        targets.append((reference - single)[case.mask] * scale)
    if not rows:
        sys.exit("model_ceiling: every case is held out")
    penalty = smoothness(nodes)
    table = np.linalg.lstsq(np.vstack(rows + [np.sqrt(SMOOTHING) * penalty]),
                            np.concatenate(targets + [np.zeros(len(penalty))]), rcond=None)[0]
    escape, best = [], []
    for name, case in cases.items():
        columns, single = designs[name]
        sun = single + columns @ table
        sky = case.image(SHIPPED, 3, ("sky",))
        shipped = case.error(case.image(SHIPPED, 3, ("sun",)), "sun")[0]
        alone, (both, bias) = case.error(sun, "sun")[0], case.error(sun + sky)
        escape.append(case.error(case.image(SHIPPED, 3))[0])
        best.append(both)
        print(f"model_ceiling: {name:16s} {'held out' if name in held else 'fitted  '} sun alone: escape {shipped:.3f}, "
              f"table {alone:.3f}; sun and sky: escape {escape[-1]:.3f}, table {both:.3f} (bias {bias:.3f})")
    print(f"model_ceiling: mean under sun and sky, escape {np.mean(escape):.3f}, table {np.mean(best):.3f}")


if __name__ == "__main__":
    main()
