"""Speed-against-error table: errors against the finest setting of each knob."""
import numpy as np
import pytest
import xarray as xr

from dlsm.analysis.speed_error import knob_rows, plot, write_table


def knob_dataset():
    steps = [2500, 5000, 10000]
    seeds = [1, 2]
    cracks = np.array([[20.0, 22.0], [28.0, 30.0], [40.0, 40.0]])  # finest (max steps): 40
    w = np.array([[0.25, 0.25], [0.245, 0.245], [0.24, 0.24]])
    ds = xr.Dataset({"graph_n_cracks": (("steps", "seed"), cracks),
                     "first_crack_w": (("steps", "seed"), w),
                     "wall_time_s": (("steps", "seed"), np.array([[1.0, 1.0], [2.0, 2.0], [4.0, 4.0]]))},
                    coords={"steps": steps, "seed": seeds}, attrs={"swept": "solver.steps"})
    return ds


def test_errors_are_measured_against_the_finest_setting(tmp_path):
    rows = knob_rows(knob_dataset(), "max")
    by = {(r["metric"], r["value"]): r for r in rows}
    assert by[("graph_n_cracks", 2500.0)]["error"] == pytest.approx(19.0 / 40.0)  # relative
    assert by[("graph_n_cracks", 10000.0)]["error"] == 0.0 and by[("graph_n_cracks", 10000.0)]["is_reference"]
    assert by[("first_crack_w", 5000.0)]["error"] == pytest.approx(0.005)  # absolute for w
    assert by[("graph_n_cracks", 5000.0)]["wall_time_s"] == 2.0
    assert knob_rows(knob_dataset(), "min")[0]["reference_value"] == 2500.0
    table = write_table(rows, tmp_path / "se.csv")
    assert table.read_text().splitlines()[0].startswith("knob,value,wall_time_s,metric")
    pdf, png = plot(rows, tmp_path / "se")
    assert pdf.stat().st_size > 1000 and png.stat().st_size > 1000
