"""Speed-against-error table: errors against a reference setting (own or another study's),
accuracy probes against analytic truths, and the choice of defaults from the front."""
import json

import numpy as np
import pytest
import xarray as xr

from dlsm.analysis.study.speed_error import (
    choose_settings,
    knob_rows,
    load_probes,
    read_table,
    row_at,
    write_table,
)

from ..runs import knob_dataset


def test_errors_are_measured_against_the_finest_setting(tmp_path):
    rows = knob_rows(knob_dataset(), "max")
    by = {(r["metric"], r["value"]): r for r in rows}
    assert by[("graph_n_cracks", 2500.0)]["error"] == pytest.approx(19.0 / 40.0)  # relative
    assert by[("graph_n_cracks", 10000.0)]["error"] == 0.0 and by[("graph_n_cracks", 10000.0)]["is_reference"]
    assert by[("first_crack_w", 5000.0)]["error"] == pytest.approx(0.005)  # absolute for w
    assert by[("graph_n_cracks", 5000.0)]["wall_time_s"] == 2.0
    assert by[("graph_n_cracks", 5000.0)]["reference"] == "solver.steps=10000"
    # Two identical reference seeds: no seed noise.
    assert by[("graph_n_cracks", 5000.0)]["reference_sem"] == 0.0
    assert knob_rows(knob_dataset(), "min")[0]["reference_value"] == pytest.approx(21.0)
    table = write_table(rows, tmp_path / "se.csv")
    assert table.read_text().splitlines()[0].startswith("knob,value,wall_time_s,particle_steps,metric,reference")
    back = read_table(table)
    assert len(back) == len(rows) and not list(tmp_path.glob(".*tmp*"))
    for r in rows:
        got = row_at(back, r["knob"], r["value"], r["metric"])
        assert got["error"] == pytest.approx(r["error"]) and got["is_reference"] == r["is_reference"]


def test_reference_from_another_study_and_seed_noise():
    """Damping has no 'finest' end: its runs are measured against the slowest drying of the tau
    study; the reference's standard error over seeds is carried along."""
    tau = knob_dataset(cracks=np.array([[20.0, 22.0], [28.0, 30.0], [38.0, 42.0]]))
    damp = knob_dataset("damping_ratio", (0.25, 0.5, 1.0), np.array([[30.0, 30.0], [40.0, 40.0], [50.0, 50.0]]),
                        swept="solver.damping_ratio")
    rows = knob_rows(damp, {"study": "se_tau", "end": "max"}, {"se_tau": tau})
    by = {(r["metric"], r["value"]): r for r in rows}
    assert by[("graph_n_cracks", 0.5)]["error"] == 0.0 and not by[("graph_n_cracks", 0.5)]["is_reference"]
    assert by[("graph_n_cracks", 0.25)]["error"] == pytest.approx(0.25)
    assert by[("graph_n_cracks", 0.25)]["reference_sem"] == pytest.approx(2.0 / 40.0)  # std 2.83 / sqrt 2
    assert by[("graph_n_cracks", 0.25)]["reference"] == "se_tau solver.steps=10000"


def test_probes_enter_as_errors_against_analytic_truth(tmp_path):
    f = tmp_path / "p.json"
    f.write_text(json.dumps({"study": "se", "value": 5000, "probe": {"free_shrinkage_error": 0.03,
                                                                      "wave_speed_error": float("nan")}}))
    probes = load_probes([f])
    rows = knob_rows(knob_dataset(), "max", probes=probes["se"])
    fs = [r for r in rows if r["metric"] == "free_shrinkage_error"]
    assert len(fs) == 1 and fs[0]["value"] == 5000.0 and fs[0]["error"] == 0.03 and fs[0]["reference"] == "analytic"
    assert not [r for r in rows if r["metric"] == "wave_speed_error"]  # NaN probes are left out


def test_choose_settings_takes_the_cheapest_setting_within_tolerance():
    rows = knob_rows(knob_dataset(), "max")
    # first-crack w: 0.01, 0.005, 0 -> only 5000 and 10000 within 0.006; 5000 is cheaper.
    choice = choose_settings(rows, {"first_crack_w": 0.006})
    assert choice["solver.steps"]["value"] == 5000.0 and choice["solver.steps"]["wall_time_s"] == 2.0
    # Crack count errors 0.475, 0.275, 0: a 30 % tolerance admits 5000 as well.
    assert choose_settings(rows, {"graph_n_cracks": 0.3})["solver.steps"]["value"] == 5000.0
    assert choose_settings(rows, {"graph_n_cracks": 0.1})["solver.steps"]["value"] == 10000.0
    # Nothing but the reference itself meets a zero tolerance; a knob without that metric: none.
    assert choose_settings(rows, {"graph_n_cracks": 0.0})["solver.steps"]["value"] == 10000.0


def test_choice_uses_the_deterministic_work_count_over_noisy_wall_time():
    """Wall times on a shared machine are noisy; particle-steps (N x steps) decide the cost."""
    ds = knob_dataset()
    ds["wall_time_s"][:] = np.array([[9.0, 9.0], [1.0, 1.0], [5.0, 5.0]])  # noise: 2500 looks slow
    ds["total_steps"] = (("steps", "seed"), np.array([[2500.0] * 2, [5000.0] * 2, [10000.0] * 2]))
    ds["n_particles"] = (("steps", "seed"), np.full((3, 2), 100.0))
    rows = knob_rows(ds, "max")
    assert {r["particle_steps"] for r in rows} == {2.5e5, 5e5, 1e6}
    assert choose_settings(rows, {"graph_n_cracks": 0.5})["solver.steps"]["value"] == 2500.0
