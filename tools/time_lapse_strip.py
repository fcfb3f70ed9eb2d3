#!/usr/bin/env python3
"""Lays chosen frames of a sky_scene time lapse (--time-lapse DIR) side by side in one PNG, each labelled.

  tools/time_lapse_strip.py DIR OUT.png --frames 0,10,20 --labels "0 km,5 km,10 km"
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image
import matplotlib.pyplot


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory", type=pathlib.Path, help="the time lapse's folder of frame_NNNNN.png")
    parser.add_argument("out", type=pathlib.Path, help="the PNG to write")
    parser.add_argument("--frames", required=True, help="comma-separated frame numbers")
    parser.add_argument("--labels", default="", help="comma-separated captions, one per frame")
    args = parser.parse_args()
    try:
        frames = [int(f) for f in args.frames.split(",")]
    except ValueError:
        sys.exit(f"time_lapse_strip: --frames must be integers, got '{args.frames}'")
    labels = args.labels.split(",") if args.labels else [f"frame {f}" for f in frames]
    if len(labels) != len(frames):
        sys.exit(f"time_lapse_strip: {len(frames)} frames but {len(labels)} labels")
    images = []
    for frame in frames:
        path = args.directory / f"frame_{frame:05d}.png"
        if not path.is_file():
            sys.exit(f"time_lapse_strip: {path} does not exist")
        images.append(matplotlib.image.imread(str(path)))
    height, width = images[0].shape[:2]
    figure, axes = matplotlib.pyplot.subplots(1, len(images), figsize=(len(images) * width / 100, height / 100 + 0.5), dpi=100)
    for axis, image, label in zip(axes if len(images) > 1 else [axes], images, labels):
        axis.imshow(image)
        axis.set_title(label, fontsize=9)
        axis.axis("off")
    figure.tight_layout(pad=0.2)
    try:
        figure.savefig(args.out)
    except OSError as error:
        sys.exit(f"time_lapse_strip: cannot write {args.out}: {error}")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
