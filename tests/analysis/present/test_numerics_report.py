"""The report's sections on the numerics, worded from a speed-error table."""
import numpy as np
import xarray as xr

from dlsm.analysis.present.numerics_report import defaults_section, quasi_static_section
from dlsm.analysis.study.speed_error import knob_rows, write_table


def test_report_sections_state_the_front_choice_and_the_quasi_static_answer(tmp_path):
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


