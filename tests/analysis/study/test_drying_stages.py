"""The stages of cracking over the drying (claims C10, C11): the crack history of a real run
against its final state, and the stage rules against curves whose answer is known."""
import numpy as np
import pytest

from dlsm.analysis.measure.crack_history import crack_history, frame_targets
from dlsm.analysis.measure.run_metrics import network_metrics
from dlsm.analysis.measure.crack_history import history_rows
from dlsm.analysis.study.drying_stages import (min_sign_runs, per_run, read_histories, stabilisation_steps,
                                               stage_bounds, stage_tests)
from dlsm.dataset import load_run

from ..runs import MOULD, run


@pytest.fixture(scope="module")
def plate_run(tmp_path_factory):
    path = tmp_path_factory.mktemp("stages") / "plate.nc"
    return load_run(run(path, **MOULD, **{"geometry.length": 0.05, "geometry.width": 0.05,
                                        "output.samples": 10, "output.frames": 11}))


def test_last_frame_is_the_final_network_and_no_crack_before_the_first_failure(plate_run):
    h = crack_history(plate_run)
    final = network_metrics(plate_run)
    assert h["n_broken"][-1] == int(plate_run.bond_broken.values.sum())
    for key in ("cif", "n_junctions", "total_length_m", "n_segments"):
        assert h[key][-1] == pytest.approx(final[f"net_{key}"], rel=1e-5)  # frames are float32
    assert np.all(np.diff(h["n_broken"]) >= 0)  # broken springs never heal
    before = h["w"] > h["w_first_crack"]
    assert before.any() and np.all(h["cif"][before] == 0) and np.all(h["n_broken"][before] == 0)
    # water content falls over the drying and stays at w_final in the relaxation
    assert np.all(np.diff(h["w"]) <= 0)
    assert h["w"][-1] == pytest.approx(plate_run.attrs["scene.drying.w_final"], abs=1e-12)
    assert not h["in_drying"][-1] and h["in_drying"][0]


FIELD = {"drying.field.diffusivity": 9.0e-8, "drying.field.evaporation_rate": 2.3e-8,
         "drying.field.duration": 126000.0}


def test_with_a_moisture_field_the_first_crack_is_on_the_frames_water_content_scale(tmp_path):
    """With a moisture field the drying clock's w is not the body's mean water content, which
    the frames hold; the first crack's w is the body's: it lies between the w of the last frame
    without a broken spring and the first with one (the clock's, event_w, lies outside)."""
    ds = load_run(run(tmp_path / "field.nc", **FIELD, **{"solver.steps": 3000, "output.samples": 30,
                                                         "output.frames": 31}))
    h = crack_history(ds)
    cracked = np.flatnonzero(h["n_broken"] > 0)
    assert 0 < cracked[0] < len(h["w"]) - 1
    assert h["w"][cracked[0]] <= h["w_first_crack"] <= h["w"][cracked[0] - 1]
    clock = ds.event_w.values[ds.event_kind.values == 2][0]
    assert not h["w"][cracked[0]] <= clock <= h["w"][cracked[0] - 1]


def test_a_run_without_frames_is_refused(plate_run):
    with pytest.raises(ValueError, match="output.frames"):
        crack_history(plate_run.drop_vars(["frame_displacement", "frame_step"]))


def _history(w, cif, w_first, in_drying=None, junctions=None, length=None):
    w, cif = np.asarray(w, float), np.asarray(cif, float)
    return {"w": w, "cif": cif, "in_drying": np.ones(w.size, bool) if in_drying is None else np.asarray(in_drying),
            "w_first_crack": w_first, "n_junctions": np.asarray(cif if junctions is None else junctions, float),
            "total_length_m": np.asarray(cif if length is None else length, float)}


def test_even_growth_gives_ratios_of_one():
    # CIF rising linearly from w = 0.30 to 0.20: every stage is as fast as the others.
    w = np.linspace(0.30, 0.20, 101)
    b = stage_bounds(_history(w, 0.30 - w, 0.30), fraction=0.1)
    assert b["w_lo"] == pytest.approx(0.29) and b["w_hi"] == pytest.approx(0.21)
    assert b["initial_ratio"] == pytest.approx(1.0) and b["final_ratio"] == pytest.approx(1.0)
    assert not b["after_drying"]


def test_a_sigmoid_has_three_stages():
    # A logistic rise centred at w = 0.25: slow start, fast middle, level end.
    w = np.linspace(0.30, 0.20, 201)
    cif = 1.0 / (1.0 + np.exp((w - 0.25) / 0.005))
    b = stage_bounds(_history(w, cif, 0.30), fraction=0.1)
    # exact bounds of the logistic: s = 0.1 at w = 0.25 + 0.005 ln 9, s = 0.9 at 0.25 - 0.005 ln 9
    assert b["w_lo"] == pytest.approx(0.25 + 0.005 * np.log(9) , abs=2e-4)
    assert b["w_hi"] == pytest.approx(0.25 - 0.005 * np.log(9), abs=2e-4)
    assert b["initial_ratio"] > 3 and b["final_ratio"] > 3


def test_growth_after_the_drying_has_no_final_stage():
    # The CIF still grows once w has reached w_final (relaxation frames, not in drying).
    w = np.r_[np.linspace(0.30, 0.22, 9), [0.22, 0.22, 0.22]]
    cif = np.r_[np.linspace(0, 0.5, 9), [0.7, 0.9, 1.0]]
    b = stage_bounds(_history(w, cif, 0.30, in_drying=np.r_[np.ones(9, bool), np.zeros(3, bool)]))
    assert b["after_drying"] and b["final_ratio"] == 0.0


def test_stage_bounds_refuse_a_fraction_out_of_range():
    with pytest.raises(ValueError, match="fraction = 0.5"):
        stage_bounds(_history([0.3, 0.2], [0, 1], 0.3), fraction=0.5)


def test_order_of_stabilisation():
    clock = np.arange(11.0)
    # junctions saturate at step 3, length keeps growing to step 10
    h = _history(np.linspace(0.3, 0.2, 11), np.ones(11), 0.3,
                 junctions=np.minimum(clock, 3.0), length=clock)
    s = stabilisation_steps(h, clock, level=0.9)
    assert s["junctions"] == pytest.approx(2.7) and s["length"] == pytest.approx(9.0)
    assert s["junctions_frame"] == 3 and s["length_frame"] == 9


def test_sign_tests_over_runs():
    sig = {"w_lo": 0.26, "initial_ratio": 3.0, "final_ratio": 2.0, "after_drying": False, "junctions": 2.0,
           "length": 5.0, "junctions_frame": 2, "length_frame": 5}
    runs = [dict(sig) for _ in range(6)]
    res = stage_tests(runs)
    assert res["initial"]["k"] == 6 and res["initial"]["p"] == pytest.approx(0.5 ** 6)
    assert res["holds_stages"] and res["holds_order"]
    # both levels reached between the same two frames: a tie, whatever the interpolation says
    flat = [dict(sig, final_ratio=0.0, after_drying=True, junctions=4.0, junctions_frame=5) for _ in range(6)]
    res = stage_tests(flat)
    assert res["final"]["k"] == 0 and res["holds_stages"] is False
    assert res["n_ties"] == 6 and res["holds_order"] is None  # every pair tied: nothing to test
    assert res["n_after_drying"] == 6


def test_too_few_runs_are_undecided_not_refuted():
    """With 4 runs the one-sided sign test cannot reach p < 0.05 (0.5^4 = 0.0625)."""
    assert min_sign_runs(0.05) == 5
    sig = {"w_lo": 0.26, "initial_ratio": 3.0, "final_ratio": 2.0, "after_drying": False, "junctions": 2.0,
           "length": 5.0, "junctions_frame": 2, "length_frame": 5}
    res = stage_tests([dict(sig) for _ in range(4)])
    assert res["holds_stages"] is None and res["holds_order"] is None
    assert stage_tests([dict(sig) for _ in range(5)])["holds_stages"] is True


def test_the_rise_starts_at_the_first_failure_not_at_the_frame_before():
    # frames at w = 0.28 (no crack) and 0.26 (half the final CIF); the first spring failed at
    # w = 0.262: the 10 % bound lies between 0.262 and 0.26, not before the first crack
    h = _history([0.30, 0.28, 0.26, 0.24, 0.22], [0, 0, 0.5, 0.95, 1.0], 0.262)
    b = stage_bounds(h, fraction=0.1)
    assert 0.26 < b["w_lo"] < 0.262 and b["w_lo"] == pytest.approx(0.262 - 0.1 / 0.5 * 0.002)
    assert b["initial_ratio"] > 0


def test_a_main_stage_wholly_after_the_drying_has_no_rates():
    w = np.r_[np.linspace(0.30, 0.22, 5), [0.22, 0.22]]
    b = stage_bounds(_history(w, [0, 0, 0, 0, 0, 0.5, 1.0], 0.22, in_drying=np.r_[np.ones(5, bool), [False, False]]))
    assert np.isnan(b["initial_ratio"]) and b["after_drying"] and b["final_ratio"] == 0.0
    res = stage_tests([{**b, "junctions": np.nan, "length": np.nan}] * 6)
    assert res["initial"]["k"] == 0  # NaN does not count as a faster main stage


def test_table_round_trip(plate_run):
    import pandas as pd

    h = crack_history(plate_run)
    table = pd.DataFrame(history_rows(3, h, frame_targets(plate_run)))
    back = read_histories(table)
    h2, clock = back[3]
    np.testing.assert_array_equal(h2["cif"], h["cif"])
    np.testing.assert_array_equal(clock, frame_targets(plate_run))
    assert per_run(back)[0]["seed"] == 3
