"""The Python API: run a scene and get the same data as `dlsm run` writes."""
from __future__ import annotations

import copy
import os

import xarray as xr

from .dataset import to_dataset, write_atomic
from .scene import Scene, load_scene, parse_assignment, read_scene_file, set_path
from .simulation import build, run


def run_scene(scene, overrides: dict | None = None, threads: int | None = None,
              progress: bool = False, output: str | os.PathLike | None = None) -> xr.Dataset:
    """Validate and run a scene (YAML path or dict); return the run as an xarray.Dataset.

    overrides: {dotted.key: value}, applied before validation (like `dlsm run --set`).
    output: also write the NetCDF file there, atomically.
    The scene is validated once: a Scene without overrides is run as it is.
    """
    if overrides or not isinstance(scene, Scene):
        if isinstance(scene, dict):
            raw = scene.to_dict() if isinstance(scene, Scene) else copy.deepcopy(scene)
        else:
            raw = read_scene_file(scene)
        for key, value in (overrides or {}).items():
            set_path(raw, key, value)
        scene = load_scene(raw)
    sim = build(scene, threads=threads)
    ds = to_dataset(sim, run(sim, progress=progress))
    if output is not None:
        write_atomic(ds, output)
    return ds


__all__ = ["run_scene", "load_scene", "Scene", "parse_assignment", "set_path", "build", "run"]
