"""Small HDF5 files in wake-run's layout with known timings, for the analysis and figure tests."""
from __future__ import annotations

import json

import h5py
import numpy as np

COLUMNS = ("sph_solver", "collision_detection", "turbulent_wake_synthesis", "surface_tension")


def write_synthetic(path, variant, columns, values, steps=50, scene="synthetic"):
    """Column c holds values[c] * (1 + step % 3) ms, so its median over any long range is 2x."""
    with h5py.File(path, "w") as f:
        f.attrs["variant"] = variant
        f.attrs["scene_name"] = scene
        f.attrs["threads"] = 2
        f.create_group("parameters").attrs["scene_json"] = json.dumps({"name": scene})
        f.create_group("pipeline").attrs["stage_columns"] = columns
        s = f.create_group("steps")
        k = np.arange(1, steps + 1)
        s["step"] = k.astype(float)
        total = np.zeros(steps)
        for c in COLUMNS:
            y = values.get(c, 0.0) * (1 + k % 3)
            s[c + "_ms"] = y
            total += y
        s["total_ms"] = total
        s["output_ms"] = np.zeros(steps)
        f.create_group("frames")
