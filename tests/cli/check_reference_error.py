#!/usr/bin/env python3
"""The clouds against committed Mitsuba references (tests/data/reference, made by tools/reference/scene_set.py;
docs/testing.md has the command): for each case sky_scene simulates the same cloud, marches it with the flags the
references name, and compare.py measures the error with the references' own noise taken out. Fails when a case's
error rises above its bound or its bias leaves its range (the bounds sit 0.01 above what the orders model measured,
its bias within 0.03, 2026-12-24; the march without the sky's orders fails the dense case, the escape model, 0.03
further off in two of the cases, fails them, and the octaves model errs by twice as much). A case may name flags
of its own (the medium preset's entries: `"flags": []`); the others march with the manifest's.

usage: check_reference_error.py SKY_SCENE SCENE_SET_PY DATA_DIR
"""
import json
import os
import shutil
import sys
import tempfile

sky, scene_set_path, data = sys.argv[1:4]
sys.path.insert(0, os.path.dirname(os.path.abspath(scene_set_path)))
import scene_set  # noqa: E402

with open(os.path.join(data, "cases.json")) as file:
    manifest = json.load(file)
scene_set.configure(manifest["size"], manifest["spp"])
work = tempfile.mkdtemp(prefix="vkclouds_reference_")
failures = []
for expected in manifest["cases"]:
    name = expected["case"]
    _, cloud, sun = scene_set.case_named(name)
    flags = expected.get("flags", manifest["flags"])
    directory = scene_set.folder(work, name)
    if not os.path.exists(directory):
        shutil.copytree(scene_set.folder(data, name), directory)
        scene_set.background(sky, directory, cloud, sun)
    m = scene_set.evaluate(sky, work, name, flags, "checked")
    low, high = expected["bias"]
    ok = m["noise_free_rmse"] <= expected["max_error"] and low <= m["bias"] <= high
    name = f"{name} at '{' '.join(flags) or 'medium'}'"
    print(f"check_reference_error: {name}: error {m['noise_free_rmse']:.3f} (at most {expected['max_error']}), bias "
          f"{m['bias']:.3f} (in [{low}, {high}]){'' if ok else '  FAILED'}")
    if not ok:
        failures.append(name)
shutil.rmtree(work)
if failures:
    sys.exit(f"check_reference_error: {len(failures)} case(s) off their references: {', '.join(failures)}")
print("check_reference_error: every case within its bounds")
