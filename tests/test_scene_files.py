"""The scene files under config/scenes run the paper's physics as they stand: they carry the
calibrated values the workflow's `calibrate` rule derives from the anchors in config/config.yaml,
so `dlsm run SCENE` and the workflow run the same physics."""
import subprocess
import sys
from pathlib import Path

import pytest
import xarray as xr
import yaml

from dlsm.scene import load_scene
from dlsm.soil_calibration import calibrate_soil
from dlsm.workflow.steps import scene_for_case, write_calibration

ROOT = Path(__file__).resolve().parents[1]
SCENES = sorted((ROOT / "config" / "scenes").glob("*.yaml"))
ANCHORS = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["calibration"]


def test_there_are_scene_files():
    assert {p.stem for p in SCENES} >= {"demo", "free_bar", "restrained_bar", "plate_2d", "plate_3d"}


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_scene_file_carries_the_calibrated_values(path):
    scene = load_scene(path)
    cal = calibrate_soil(ANCHORS)
    for key, value in cal.items():
        if key.startswith("_"):
            continue
        section, name = key.split(".")
        assert scene[section][name] == value, f"{path.name}: {key} = {scene[section][name]}, calibrated {value}"


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_the_workflow_overlay_changes_nothing(path, tmp_path):
    """What the simulate rule runs (scene + calibration.yaml) equals the file as it stands."""
    cal = tmp_path / "calibration.yaml"
    write_calibration(ANCHORS, cal)
    assert scene_for_case(path, cal, {}) == load_scene(path)


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_every_scene_file_runs_with_dlsm_run(path, tmp_path):
    out = tmp_path / "run.nc"
    res = subprocess.run([sys.executable, "-m", "dlsm.cli", "run", str(path), "-o", str(out), "--quiet",
                          "--set", "solver.steps=20", "--set", "solver.relax_steps=0",
                          "--set", "solver.tau_periods=null", "--set", "solver.relax_periods=null"],
                         capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-2000:]
    with xr.open_dataset(out) as ds:
        assert float(ds.attrs["scene.material.E"]) == calibrate_soil(ANCHORS)["material.E"]
        assert int(ds.step.values[-1]) == 20


def test_a_run_stores_the_frames_it_asks_for(tmp_path):
    """Samples and frames have their own schedules (the free bar asks for 30 of each, which
    share only their ends): every frame asked for is stored, at its own step."""
    import dlsm

    ds = dlsm.run_scene(ROOT / "config" / "scenes" / "free_bar.yaml",
                        overrides={"solver.steps": 290, "geometry.length": 0.03, "geometry.width": 0.012,
                                   "output.samples": 30, "output.frames": 30})
    assert ds.sizes["frame"] == 30
    assert ds.sizes["sample"] == 30 + 1
    steps = ds.frame_step.values
    assert len(set(steps.tolist())) == 30 and steps[0] == 0 and steps[-1] == 290
