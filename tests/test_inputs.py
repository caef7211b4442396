"""Invalid input gives one clear error naming the parameter, its value and the allowed range."""
import copy
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

import dlsm
from scenes import drying, elastic_2d, elastic_3d

BASE2D = drying(elastic_2d(), random_ratio=0.1)
BASE3D = elastic_3d()


def edit(base, path, value, delete=False):
    s = copy.deepcopy(base)
    node = s
    keys = path.split(".")
    for k in keys[:-1]:
        node = node.setdefault(k, {})
    if delete:
        del node[keys[-1]]
    else:
        node[keys[-1]] = value
    return s


CASES = [
    ("missing E", edit(BASE2D, "material.E", None, delete=True), "material.E"),
    ("negative E", edit(BASE2D, "material.E", -1.0), "material.E"),
    ("E not a number", edit(BASE2D, "material.E", "soft"), "material.E"),
    ("nu above 1/4 in 3D", edit(BASE3D, "material.nu", 0.3), "material.nu"),
    ("nu above 1/3 in plane stress", edit(BASE2D, "material.nu", 0.4), "material.nu"),
    ("spacing above length", edit(BASE2D, "geometry.spacing", 1.0), "geometry.spacing"),
    ("random ratio above 1", edit(BASE2D, "heterogeneity.random_ratio", 1.5), "heterogeneity.random_ratio"),
    ("kappa zero", edit(BASE2D, "heterogeneity.kappa", 0.0), "heterogeneity.kappa"),
    ("unknown section", edit(BASE2D, "materials", {}), "materials"),
    ("unknown drying law", edit(BASE2D, "drying.law", "cubic"), "drying.law"),
    ("unknown model", edit(BASE2D, "geometry.model", "1d"), "geometry.model"),
    ("final above initial water content", edit(BASE2D, "drying.w_final", 0.5), "drying.w_final"),
    ("dt safety zero", edit(BASE2D, "solver.dt_safety", 0.0), "solver.dt_safety"),
    ("dt above the stability limit", edit(BASE2D, "solver.dt", 1.0), "solver.dt"),
    ("jitter too large", edit(BASE2D, "packing.jitter", 0.6), "packing.jitter"),
    ("zero steps", edit(BASE2D, "solver.steps", 0), "solver.steps"),
    ("unknown base region", edit(BASE2D, "restraint", {"base": {"region": "sides", "stiffness": 1.0, "strength": 1.0}}), "restraint.base.region"),
    ("notches without spacing", edit(BASE2D, "restraint", {"base": {"region": "notches", "stiffness": 1.0, "strength": 1.0, "notch_width": 0.001}}), "restraint.base.notch_spacing"),
    ("negative interface stiffness", edit(BASE2D, "restraint", {"base": {"region": "all", "stiffness": -1.0, "strength": 1.0}}), "restraint.base.stiffness"),
    ("3D formulation in 2D", edit(BASE2D, "material.formulation", "3d"), "material.formulation"),
    ("negative seed", edit(BASE2D, "seed", -3), "seed"),
    ("missing air entry stress", edit(BASE2D, "material.air_entry_stress", None, delete=True), "material.air_entry_stress"),
]


@pytest.mark.parametrize("name,scene,param", CASES, ids=[c[0] for c in CASES])
def test_invalid_scene_names_the_parameter(name, scene, param):
    with pytest.raises(ValueError) as err:
        dlsm.build(scene)
    msg = str(err.value)
    assert param in msg, msg
    assert "\n" not in msg


def test_error_message_gives_value_and_range():
    with pytest.raises(ValueError, match=r"heterogeneity.random_ratio = 1.5 is invalid: allowed \[0, 1\]"):
        dlsm.build(edit(BASE2D, "heterogeneity.random_ratio", 1.5))


def cli(*args, cwd):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, "-m", "dlsm.cli", *args], cwd=cwd, capture_output=True,
                          text=True, env=env, timeout=300)


@pytest.mark.parametrize("args,param", [
    (["--set", "heterogeneity.kappa=2"], "heterogeneity.kappa"),
    (["--set", "solver.steps"], "--set"),
    (["--threads", "0"], "--threads"),
    (["--set", "material.nu=0.45"], "material.nu"),
])
def test_cli_bad_input_exits_with_one_line_and_no_file(tmp_path, args, param):
    scene = tmp_path / "scene.yaml"
    scene.write_text(yaml.safe_dump(BASE2D))
    out = tmp_path / "out.nc"
    res = cli("run", str(scene), "-o", str(out), "--quiet", *args, cwd=tmp_path)
    assert res.returncode == 2
    assert "Traceback" not in res.stderr
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and param in lines[0], res.stderr
    assert list(tmp_path.iterdir()) == [scene]  # nothing written, not even a temporary file


def test_cli_missing_and_malformed_scene_files(tmp_path):
    res = cli("run", "nope.yaml", "-o", "x.nc", cwd=tmp_path)
    assert res.returncode == 2 and "does not exist" in res.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text("geometry: [unclosed\n")
    res = cli("run", str(bad), "-o", "x.nc", cwd=tmp_path)
    assert res.returncode == 2 and "not valid YAML" in res.stderr and "Traceback" not in res.stderr
    assert not (tmp_path / "x.nc").exists()


def test_a_scene_is_validated_once_per_run(monkeypatch):
    """run_scene of a file with overrides validates once; a Scene (validated when it was made) is
    built and run without validating again; the workflow's case scene likewise."""
    import dlsm.scene as scene_module

    calls = []
    real = scene_module.validate_scene
    monkeypatch.setattr(scene_module, "validate_scene", lambda *a, **k: calls.append(1) or real(*a, **k))
    scene = edit(BASE2D, "solver.steps", 20)
    scene = edit(scene, "solver.relax_steps", 0)
    dlsm.run_scene(scene, overrides={"heterogeneity.random_ratio": 0.2})
    assert len(calls) == 1
    validated = dlsm.load_scene(scene)
    assert len(calls) == 2 and isinstance(validated, dlsm.Scene)
    dlsm.run_scene(validated)
    dlsm.build(validated)
    assert len(calls) == 2  # taken as it is


def test_a_validated_scene_is_read_only_and_copies_are_plain():
    s = dlsm.load_scene(BASE2D)
    with pytest.raises(TypeError, match="read-only"):
        s["solver"]["steps"] = 5
    with pytest.raises(TypeError, match="read-only"):
        s.pop("drying")
    c = copy.deepcopy(s)
    c["solver"]["steps"] = 5  # a copy is a plain dict, validated again when it is used
    assert type(c) is dict and s["solver"]["steps"] != 5
    assert dlsm.load_scene(c)["solver"]["steps"] == 5
    assert yaml.safe_load(yaml.safe_dump(s.to_dict())) == s


def test_the_weak_bond_count_is_one_rule_and_refuses_a_ratio_outside_0_1():
    from dlsm import _core

    # round half away from zero (llround), for the white-noise draw and the random field alike
    assert _core.weak_bond_count(1000, 0.1) == 100 and _core.weak_bond_count(5, 0.5) == 3
    for bad_ratio in (-0.1, 1.5, float("nan")):
        with pytest.raises(ValueError, match="heterogeneity.random_ratio"):
            _core.weak_bond_count(10, bad_ratio)


def test_one_table_maps_every_engine_parameter_to_its_scene_keys():
    """build() sets the engine's parameters from ENGINE_FIELDS alone, and that table covers every
    ModelParameters field, each naming scene keys the schema knows; the engine's error for one of
    them then names the scene key."""
    from dlsm import _core, scene_schema
    from dlsm.simulation import ENGINE_FIELDS, scene_error

    fields = {name for name in dir(_core.ModelParameters()) if not name.startswith("_")}
    assert {f for f, _, _ in ENGINE_FIELDS} == fields
    for field, keys, _ in ENGINE_FIELDS:
        for key in keys.split(", "):
            assert scene_schema.lookup(key) is not None, (field, key)
    err = scene_error(ValueError("ModelParameters.dt_safety = 2 is invalid: allowed (0, 1]"))
    assert str(err).startswith("solver.dt_safety: ModelParameters.dt_safety")
