"""One schema for every input: a typo at any depth of any input (scene file, --set, a study's
set:/sweep:/table:, numerics:, the workflow's own keys) is refused before anything runs, naming
the key, where it was written and the key meant; the key reference is generated from the schema."""
import copy
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from dlsm import scene_schema
from dlsm.errors import SceneError
from dlsm.scene import load_scene, validate_scene
from dlsm.workflow.config import check_config, resolved_config

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "config" / "scenes" / "demo.yaml"
FULL = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


def misspelt(path: str) -> str:
    """The key with its last letter doubled (jitter -> jitterr), as a hurried user types it."""
    return path + path[-1]


LEAF_KEYS = scene_schema.key_paths()


def test_the_key_reference_is_generated_from_the_schema():
    assert (ROOT / "docs" / "scene-keys.md").read_text() == scene_schema.markdown(), \
        "docs/scene-keys.md is stale: dlsm keys > docs/scene-keys.md"
    for path in LEAF_KEYS:
        assert f"`{path}`" in scene_schema.markdown() or "." not in path


@pytest.mark.parametrize("path", LEAF_KEYS)
def test_a_typo_of_any_key_is_refused_with_the_key_meant(path):
    msg = scene_schema.unknown_key_message(misspelt(path), "here")
    assert msg is not None and misspelt(path) in msg and f"did you mean {path!r}" in msg


@pytest.mark.parametrize("path", ["packing.jitter", "heterogeneity.random_ratio", "solver.steps",
                                  "output.samples", "restraint.base.notch_width", "geometry"])
def test_a_typo_in_a_scene_file_is_refused(tmp_path, path):
    raw = yaml.safe_load(DEMO.read_text())
    node = raw
    parts = path.split(".")
    for k in parts[:-1]:
        node = node.setdefault(k, {})
    node[misspelt(parts[-1])] = node.pop(parts[-1], 1)
    f = tmp_path / "scene.yaml"
    f.write_text(yaml.safe_dump(raw))
    with pytest.raises(SceneError, match=r"did you mean '" + path.replace(".", r"\.") + "'"):
        load_scene(f)


def test_a_key_in_the_wrong_section_gets_the_right_place():
    msg = scene_schema.unknown_key_message("solver.random_ratio", "--set")
    assert "heterogeneity.random_ratio" in msg


def test_parameters_are_not_sections_and_sections_are_not_parameters():
    assert "is a parameter, not a section" in scene_schema.unknown_key_message("solver.steps.x", "p")
    assert "is a section, not a parameter" in scene_schema.unknown_key_message("solver", "p")


def test_defaults_live_in_the_schema_and_fill_the_scene():
    raw = yaml.safe_load(DEMO.read_text())
    raw.pop("output")
    raw["solver"] = {}
    s = validate_scene(raw)
    for path, entry in scene_schema.walk():
        if isinstance(entry, scene_schema.Key) and path.split(".")[0] in ("solver", "output"):
            node = s
            for k in path.split("."):
                node = node[k]
            assert node == entry.default, path


@pytest.mark.parametrize("where", ["numerics", "set", "sweep", "table", "study", "top"])
def test_a_typo_in_the_workflow_config_is_refused(where):
    cfg = copy.deepcopy(FULL)
    bar = cfg["studies"]["bar"]
    if where == "numerics":
        cfg["numerics"]["solver.hold_period"] = 0.1
        meant = "solver.hold_periods"
    elif where == "set":
        bar.setdefault("set", {})["solver.dt_safty"] = 0.3
        meant = "solver.dt_safety"
    elif where == "sweep":
        bar["sweep"] = {"heterogeneity.random_ratioo": [0.1]}
        meant = "heterogeneity.random_ratio"
    elif where == "table":
        bar.pop("sweep")
        bar["table"] = [{"geometry.spacingg": 0.002}]
        meant = "geometry.spacing"
    elif where == "study":
        bar["seed"] = 3
        meant = "seeds"
    else:
        cfg["studes"] = {}
        meant = "studies"
    with pytest.raises(SceneError, match=f"did you mean '{meant}'"):
        check_config(cfg, ROOT)


def test_numerics_are_merged_into_every_study_and_a_study_set_wins():
    cfg = resolved_config(FULL)
    for name, spec in cfg["studies"].items():
        for key, value in FULL["numerics"].items():
            # a twin on fresh seeds (replication:) has its study's settings
            own = (FULL["studies"][name.removesuffix("_fresh")].get("set") or {})
            assert spec["set"][key] == own.get(key, value), (name, key)
    assert cfg["studies"]["free_bar"]["set"]["solver.tau_periods"] == 12  # its own, not numerics'
    assert cfg["studies"]["bar"]["set"]["solver.tau_periods"] == FULL["numerics"]["solver.tau_periods"]


def test_the_reduced_config_merges_over_the_full_one():
    from snakemake.utils import update_config

    cfg = copy.deepcopy(FULL)
    ci = yaml.safe_load((ROOT / "config" / "ci.yaml").read_text())
    update_config(cfg, ci)
    check_config(cfg, ROOT)
    res = resolved_config(cfg)
    # the studies it names, then the twins on fresh seeds of those ci.yaml replicates
    assert list(res["studies"]) == ci["only_studies"] + [f"{s}_fresh" for s in ci["replication"]["studies"]]
    assert res["studies"]["bar_fresh"]["seeds"] == [1001, 1002]  # ci.yaml's 2 seeds of bar, moved by 1000
    assert set(res["speed_error"]) <= set(ci["only_studies"])
    assert res["calibration"] == FULL["calibration"]  # not copied: taken from the full config
    assert res["studies"]["bar"]["set"]["solver.relax_periods"] == ci["numerics"]["solver.relax_periods"]
    assert res["studies"]["bar"]["sweep"] == FULL["studies"]["bar"]["sweep"]


def _dlsm(*args, cwd, umask=None):
    def pre():
        if umask is not None:
            os.umask(umask)
    return subprocess.run([sys.executable, "-m", "dlsm.cli", *args], cwd=cwd, capture_output=True,
                          text=True, preexec_fn=pre, timeout=300)


def test_cli_typo_exits_2_and_writes_nothing(tmp_path):
    out = tmp_path / "run.nc"
    res = _dlsm("run", str(DEMO), "-o", str(out), "--quiet", "--set", "solver.dt_safty=0.3", cwd=tmp_path)
    assert res.returncode == 2
    assert "did you mean 'solver.dt_safety'" in res.stderr and "Traceback" not in res.stderr
    assert list(tmp_path.iterdir()) == []
    check = _dlsm("check", str(DEMO), "--set", "output.sampless=3", cwd=tmp_path)
    assert check.returncode == 2 and "did you mean 'output.samples'" in check.stderr


def test_cli_bad_output_path_is_one_line(tmp_path):
    (tmp_path / "afile").write_text("x")
    res = _dlsm("run", str(DEMO), "-o", str(tmp_path / "afile" / "run.nc"), "--quiet", cwd=tmp_path)
    assert res.returncode == 2
    assert res.stderr.strip().count("\n") == 0 and "is a file, not a folder" in res.stderr


def test_dlsm_keys_prints_one_section_and_refuses_an_unknown_one(tmp_path):
    res = _dlsm("keys", "restraint", cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    heads = [line for line in res.stdout.splitlines() if line.startswith("## ")]
    assert heads[0] == "## `restraint`" and all("`restraint" in h for h in heads[:-1]) and len(heads) == 5
    assert heads[-1] == "## Rules between keys" and "required when restraint.base.region is notches" in res.stdout
    assert "| `restraint.base.stiffness` | Pa/m |" in res.stdout and "geometry" not in res.stdout
    bad = _dlsm("keys", "restrain", cwd=tmp_path)
    assert bad.returncode == 2 and "did you mean 'restraint'" in bad.stderr and "Traceback" not in bad.stderr


def test_dlsm_studies_checks_every_run_and_names_a_missing_file(tmp_path):
    """dlsm studies refuses what the workflow's start refuses (an out-of-range swept value), in one
    line; a config file that is not there, or a folder without config/config.yaml, too."""
    mine = tmp_path / "mine.yaml"
    mine.write_text(yaml.safe_dump({"only_studies": ["kap"], "studies": {"kap": {
        "scene": "config/scenes/restrained_bar.yaml", "seeds": 1, "sweep": {"heterogeneity.kappa": [0.7, 1.3]}}}}))
    res = _dlsm("studies", str(mine), cwd=ROOT)
    assert res.returncode == 2 and res.stderr.count("\n") == 1 and "Traceback" not in res.stderr
    assert "study 'kap', run kappa=1.3_seed=1: heterogeneity.kappa = 1.3 is invalid: allowed (0, 1]" in res.stderr
    assert str(mine) in res.stderr
    missing = _dlsm("studies", str(tmp_path / "nothere.yaml"), cwd=ROOT)
    assert missing.returncode == 2 and "nothere.yaml' does not exist" in missing.stderr
    elsewhere = _dlsm("studies", cwd=tmp_path)
    assert elsewhere.returncode == 2 and "run this from the repository's root" in elsewhere.stderr


def test_outputs_follow_the_umask(tmp_path):
    out = tmp_path / "run.nc"
    res = _dlsm("run", str(DEMO), "-o", str(out), "--quiet", "--set", "solver.steps=20",
                "--set", "solver.relax_steps=0", cwd=tmp_path, umask=0o027)
    assert res.returncode == 0, res.stderr
    assert stat.S_IMODE(out.stat().st_mode) == 0o640


def test_a_typo_in_the_crack_network_settings_is_refused():
    cfg = copy.deepcopy(FULL)
    cfg["crack_network"] = {"pixel": 1e-3}
    with pytest.raises(SceneError, match="did you mean 'pixel_m'"):
        check_config(cfg, ROOT)


def test_a_typo_or_a_bad_value_in_the_claim_rules_is_refused():
    cfg = copy.deepcopy(FULL)
    cfg["claims"] = {"c5_corner_distnce": 0.2}
    with pytest.raises(SceneError, match="did you mean 'c5_corner_distance'"):
        check_config(cfg, ROOT)
    cfg["claims"] = {"c5_corner_distance": 0.9}  # corner discs would overlap
    with pytest.raises(SceneError, match="c5_corner_distance = 0.9 is out of range"):
        check_config(cfg, ROOT)


def test_a_control_study_must_be_defined_and_what_only_studies_leaves_out_is_pruned():
    cfg = copy.deepcopy(FULL)
    cfg["controls"] = {"fig10": "plate_ro"}
    with pytest.raises(SceneError, match="did you mean 'plate_r0'"):
        check_config(cfg, ROOT)
    cfg["controls"] = {"fig10": "plate_r0"}
    cfg["only_studies"] = ["free_bar", "bar", "plate", "sizes", "sizes_r0"]
    check_config(cfg, ROOT)  # a study used by a block but not run: the block's part is left out
    res = resolved_config(cfg)
    assert res["controls"] == {} and set(res["paper"].values()) == {"free_bar", "bar", "plate", "sizes"}
    assert res["speed_error"] is None and res["convergence"] is None and res["quasi_static"] is None


def test_a_researchers_own_study_runs_alone():
    """only_studies with one study of one's own: every paper figure, control, section and knob
    study that needs another study is left out without being named."""
    cfg = copy.deepcopy(FULL)
    cfg["studies"]["tstrength"] = {"scene": "config/scenes/restrained_bar.yaml", "seeds": 2,
                                   "sweep": {"material.tensile_strength": [3000.0, 4500.0]}}
    cfg.update(only_studies=["tstrength"], extra=["tstrength"])
    check_config(cfg, ROOT)
    res = resolved_config(cfg)
    assert list(res["studies"]) == ["tstrength"] and res["extra"] == ["tstrength"] and res["paper"] == {}
    assert not any(res[k] for k in ("controls", "speed_error", "convergence", "orientation", "particle_size",
                                    "boundary_conditions", "thickness_series", "scene_controls", "experiments",
                                    "air_entry_margin", "quasi_static"))


def test_a_swept_number_that_yaml_reads_as_text_is_refused():
    """PyYAML (YAML 1.1) reads 1.0e6 as the string '1.0e6': the runs would be named and sorted by
    text, so the config is refused with the spelling that works."""
    cfg = copy.deepcopy(FULL)
    cfg["studies"]["plate_walls"]["sweep"] = {"restraint.walls.strength": [100.0, yaml.safe_load("1.0e6")]}
    with pytest.raises(SceneError, match=r"'1.0e6' is text, not a number; write it with a signed exponent"):
        check_config(cfg, ROOT)


def test_the_experiment_and_scene_control_studies_must_be_defined():
    for key, value, typo in (("experiments", {"stages": "process_pape"}, "process_paper"),
                             ("scene_controls", [{"study": "plate_12mm", "control": "plate_12mm_ro"}], "plate_12mm_r0")):
        cfg = copy.deepcopy(FULL)
        cfg[key] = value
        with pytest.raises(SceneError, match=f"did you mean '{typo}'"):
            check_config(cfg, ROOT)
    cfg = copy.deepcopy(FULL)
    cfg["experiments"] = {"stages": "process_paper", "junctions": "packing"}  # not a key of the section
    with pytest.raises(Exception, match="junctions"):
        check_config(cfg, ROOT)


def test_a_new_report_section_is_its_registration_and_its_config_block(monkeypatch):
    """A section registered with its block's schema needs nothing else: the config check accepts
    its block, refuses a value outside the schema and an undefined study in it, and only_studies
    leaves the block out once its study is not run."""
    import jsonschema

    from dlsm.analysis.present import sections

    monkeypatch.setattr(sections, "SECTIONS", dict(sections.SECTIONS))
    sections.generic_section("my_section", "Mine", schema={
        "type": "object", "additionalProperties": False, "required": ["study"],
        "properties": {"study": sections.STUDY, "level": {"type": "number", "minimum": 0}}})(lambda inputs: [])
    cfg = copy.deepcopy(FULL)
    cfg.update(my_section={"study": "bar", "level": 1.0}, report_sections=[*FULL["report_sections"], "my_section"])
    check_config(cfg, ROOT)
    with pytest.raises(jsonschema.ValidationError, match="-1.0 is less than the minimum of 0"):
        check_config({**cfg, "my_section": {"study": "bar", "level": -1.0}}, ROOT)
    with pytest.raises(SceneError, match=r"study 'baar' is not defined \(did you mean 'bar'\?\)"):
        check_config({**cfg, "my_section": {"study": "baar"}}, ROOT)
    assert resolved_config(cfg)["my_section"] == {"study": "bar", "level": 1.0}
    assert resolved_config({**cfg, "only_studies": ["plate"]})["my_section"] is None
    with pytest.raises(SceneError, match=r"unknown key 'my_sektion' \(did you mean 'my_section'\?\)"):
        check_config({**cfg, "my_sektion": {}}, ROOT)
    with pytest.raises(ValueError, match="its block 'my_section' is owned by section 'my_section' already"):
        sections.generic_section("another", "Another", schema={"type": "object"}, block="my_section")
    with pytest.raises(ValueError, match="studies = 'blok' is invalid: allowed block, all or none"):
        sections.generic_section("typo", "Typo", studies="blok")
    sections.generic_section("claims_again", "Claims again", schema={"type": "object"}, block="claims")(
        lambda inputs: [])  # a block the workflow config itself defines
    with pytest.raises(SceneError, match="the block.s. claims belong to the workflow config"):
        check_config(cfg, ROOT)


def test_a_replication_must_name_defined_studies_and_give_them_fresh_seeds():
    """The twins' seeds must be seeds the study never ran, and the replicated studies must exist."""
    cfg = copy.deepcopy(FULL)
    cfg["replication"] = {"seed_offset": 5, "studies": ["bar"]}  # bar runs seeds 1..10
    with pytest.raises(SceneError, match=r"replication.seed_offset = 5 gives study 'bar' twin seeds it already runs"):
        check_config(cfg, ROOT)
    cfg["replication"] = {"seed_offset": 1000, "studies": ["bar", "plat"]}
    with pytest.raises(SceneError, match=r"study 'plat' is not defined \(did you mean 'plate'\?\)"):
        check_config(cfg, ROOT)


def test_only_studies_keeps_a_thickness_series_without_its_control():
    """A thickness series whose optional r = 0 control is not among only_studies still runs and is
    still decided (C9); only the control goes."""
    cfg = copy.deepcopy(FULL)
    cfg["only_studies"] = ["thickness"]
    check_config(cfg, ROOT)
    assert resolved_config(cfg)["thickness_series"] == [
        {k: v for k, v in e.items() if k != "control"} for e in FULL["thickness_series"] if e["study"] == "thickness"]
