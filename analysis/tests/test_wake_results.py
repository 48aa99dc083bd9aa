"""Run.frame() on the frame layout with subgroups (filaments, vortex_particles) and wake-region
attributes, as written by analysis/tests/synthetic_runs.py."""
from __future__ import annotations

import numpy as np

from analysis.tests.synthetic_runs import write_scene_run
from analysis.wake_results import read_run


def test_frame_returns_groups_as_nested_dicts(tmp_path):
    run = read_run(write_scene_run(tmp_path / "f.h5", "filament", frames=2))
    fr = run.frame(-1)
    # Datasets and attributes as before.
    assert fr["positions"].shape == fr["velocities"].shape and fr["time"] == 0.5
    assert np.allclose(fr["wake_region_max"] - fr["wake_region_min"], [2.5, 2.0, 1.5])
    fil = fr["filaments"]
    assert isinstance(fil, dict) and set(fil) == {"nodes", "first", "count", "circulation", "core_radius",
                                                  "segment_enabled"}
    assert fil["nodes"].shape == (48, 3) and list(fil["first"]) == [0, 16, 32]
    assert fil["segment_enabled"].dtype == np.uint8 and fil["segment_enabled"].sum() == 38
    vp = read_run(write_scene_run(tmp_path / "v.h5", "vortex_particle", frames=1)).frame(0)["vortex_particles"]
    assert vp["positions"].shape == vp["vorticity"].shape == (40, 3) and vp["volume"].shape == (40,)
    # A variant without wake primitives has no groups at all.
    plain = read_run(write_scene_run(tmp_path / "w.h5", "wcsph", frames=1)).frame(0)
    assert "filaments" not in plain and "vortex_particles" not in plain
    assert run.steps["filaments_alive"][0] == 3 and "total_circulation" in run.steps


def test_scene_run_paths_orders_known_variants_first_and_keeps_new_ones(tmp_path):
    """A newly registered variant's runs are found beside the known ones; a scene whose name has
    this one as its prefix is not mixed in."""
    from analysis.wake_results import scene_run_paths
    for label in ("wcsph", "filament", "aging", "filament_sections"):
        write_scene_run(tmp_path / f"cylinder_static_quick_{label}.h5", "filament" if "fil" in label
                        else "wcsph", frames=1)
    write_scene_run(tmp_path / "cylinder_static_quick_wide_wcsph.h5", "wcsph",
                    scene="cylinder_static_quick_wide", frames=1)
    found = scene_run_paths(tmp_path, "cylinder_static_quick", ("filament", "wcsph"))
    assert list(found) == ["filament", "wcsph", "aging", "filament_sections"]
    assert found["aging"].name == "cylinder_static_quick_aging.h5"
