"""Speed-against-error table: errors against a reference setting (own or another study's),
accuracy probes against analytic truths, and the choice of defaults from the front."""
import json

import numpy as np
import pytest
import xarray as xr

from dlsm.analysis.speed_error import choose_settings, knob_rows, load_probes, plot, write_table


def knob_dataset(dim="steps", values=(2500, 5000, 10000), cracks=None, swept="solver.steps"):
    seeds = [1, 2]
    cracks = np.array([[20.0, 22.0], [28.0, 30.0], [40.0, 40.0]]) if cracks is None else cracks
    w = np.array([[0.25, 0.25], [0.245, 0.245], [0.24, 0.24]])
    return xr.Dataset({"graph_n_cracks": ((dim, "seed"), cracks),
                       "first_crack_w": ((dim, "seed"), w),
                       "wall_time_s": ((dim, "seed"), np.array([[1.0, 1.0], [2.0, 2.0], [4.0, 4.0]]))},
                      coords={dim: list(values), "seed": seeds}, attrs={"swept": swept})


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
    pdf, png = plot(rows, tmp_path / "se")
    assert pdf.stat().st_size > 1000 and png.stat().st_size > 1000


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


def test_cost_exponent_recovers_a_known_power_law():
    from dlsm.analysis.cost_scaling import cost_exponent

    n = np.array([[1e3, 1e3], [4e3, 4e3], [1.6e4, 1.6e4]])
    steps = np.sqrt(n / 1e3) * 1000  # dt ~ d ~ N^-1/2 in 2D at fixed physical tau
    wall = 2e-8 * n * steps * np.array([[1.0, 1.02], [0.99, 1.0], [1.01, 1.0]])
    ds = xr.Dataset({"n_particles": (("spacing", "seed"), n), "total_steps": (("spacing", "seed"), steps),
                     "wall_time_s": (("spacing", "seed"), wall)})
    e = cost_exponent(ds)
    assert e["per_step"] == pytest.approx(1.0, abs=0.02)
    assert e["per_run"] == pytest.approx(1.5, abs=0.02)
    assert (e["n_min"], e["n_max"]) == (1e3, 1.6e4)


def test_choice_uses_the_deterministic_work_count_over_noisy_wall_time():
    """Wall times on a shared machine are noisy; particle-steps (N x steps) decide the cost."""
    ds = knob_dataset()
    ds["wall_time_s"][:] = np.array([[9.0, 9.0], [1.0, 1.0], [5.0, 5.0]])  # noise: 2500 looks slow
    ds["total_steps"] = (("steps", "seed"), np.array([[2500.0] * 2, [5000.0] * 2, [10000.0] * 2]))
    ds["n_particles"] = (("steps", "seed"), np.full((3, 2), 100.0))
    rows = knob_rows(ds, "max")
    assert {r["particle_steps"] for r in rows} == {2.5e5, 5e5, 1e6}
    assert choose_settings(rows, {"graph_n_cracks": 0.5})["solver.steps"]["value"] == 2500.0


def test_report_sections_state_the_front_choice_and_the_quasi_static_answer(tmp_path):
    from dlsm.analysis.numerics_report import defaults_section, quasi_static_section

    def study(dim, values, density, steps, swept):
        n = len(values)
        return xr.Dataset({"graph_crack_density_per_m": ((dim, "seed"), np.array(density)),
                           "graph_n_cracks": ((dim, "seed"), np.array(density) + 10.0),
                           "first_crack_w": ((dim, "seed"), np.full((n, 2), 0.245)),
                           "wall_time_s": ((dim, "seed"), np.array(steps, float)[:, None] / 1e3 * np.ones((n, 2))),
                           "total_steps": ((dim, "seed"), np.array(steps, float)[:, None] * np.ones((n, 2))),
                           "n_particles": ((dim, "seed"), np.full((n, 2), 1000.0))},
                          coords={dim: values, "seed": [1, 2]}, attrs={"swept": swept})

    tau = study("tau_periods", [3.0, 12.0, 48.0], [[40.0, 40.0], [31.0, 31.0], [30.0, 30.0]],
                [1000, 4000, 16000], "solver.tau_periods")
    hold = study("hold_periods", [0.0, 0.5], [[40.0, 40.0], [30.5, 30.5]], [1000, 1500], "solver.hold_periods")
    probes_tau = {3.0: {"free_shrinkage_error": 0.07}, 12.0: {"free_shrinkage_error": 0.015},
                  48.0: {"free_shrinkage_error": 0.003}}
    probes_hold = {0.0: {"free_shrinkage_error": 0.07}, 0.5: {"free_shrinkage_error": 0.07}}
    rows = knob_rows(tau, "max", probes=probes_tau) + knob_rows(
        hold, {"study": "se_tau", "end": "max"}, {"se_tau": tau}, probes_hold)
    table = write_table(rows, tmp_path / "se.csv")
    text = quasi_static_section(table)[0]
    assert "plain drying meets the tolerances from tau = 12 T1" in text
    # Density then count errors (relative: 10/30 and 10/40 at 3 T1), with the run's wall time.
    assert "by tau in T1: 3: 33.3 % / 25.0 % (1.0 s), 12: 3.3 % / 2.5 % (4.0 s)" in text
    assert "a hold of 0.5 T1" in text and "2.7 x less work, so the hold wins" in text  # 4000 vs 1500 steps
    assert "The drying curve" in text and "needs tau = 12 T1 (lag 1.5 %)" in text
    lines = defaults_section(table, {"solver.tau_periods": 12.0, "solver.hold_periods": 0.0})
    row = next(line for line in lines if line.startswith("| solver.tau_periods"))
    assert "| 12 | 12 |" in row and row.endswith("| yes |")
    row = next(line for line in lines if line.startswith("| solver.hold_periods"))
    assert "| 0 | none |" in row
